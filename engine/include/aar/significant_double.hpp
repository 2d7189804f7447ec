#pragma once
/// @file significant_double.hpp
/// A double as text with a given number of significant digits, written as
/// `printf("%.*g", digits, v)` writes it, byte for byte:
///  - the value rounded to `digits` significant digits, to nearest, ties to even;
///  - fixed notation if the decimal exponent x of the rounded value is in [-4, digits), otherwise
///    scientific; trailing zeros of the fraction and a point left without digits are removed;
///  - scientific as printf's %e writes the exponent: a sign and at least two digits (1.5e-07);
///  - "0", "-0", "inf", "-inf", "nan", "-nan" (a NaN with its sign bit set).
/// The time history's default form (docs/outputs.md): about three times cheaper than the shortest
/// round-trip form (shortest_double.hpp), because no search for the shortest digits is needed.
///
/// Method: v = c * 2^q is scaled by 10^-k with the 128-bit powers of ten of the shortest
/// formatter, so that the integer part has `digits` digits, and rounded on the product. Up to 10
/// digits the upper 64 bits of the power of ten decide, unless the fraction is within 2^-24 units
/// of a half; then, and above 10 digits, the full 128 bits do: that product exceeds the exact
/// scaled value by less than 2^-66 units. Exact midpoints (a rest of exactly one half, like 0.125
/// to two digits) are recognised exactly, from the powers of 2 and 5 in c, and rounded to even;
/// every other value is rounded right wherever it is proven that no double lies within 2^-66
/// units of a midpoint without being one (with 10 digits, magnitudes from about 2.3e-10 to 1e36;
/// the argument is in the source). Where it is not proven, or the decimal exponent is outside the
/// table, snprintf itself writes the number. tests/engine/significant_double_test.cpp compares
/// with snprintf.

#include <cstddef>

namespace aar {

/// Enough room for any text to_chars_significant writes ("-1.2345678901234567e-308" is 24).
constexpr std::size_t kSignificantDoubleMaxChars = 24;

/// The digit count with its own copy of the fast path, its limits folded into constants: the time
/// history's default (SimulationSpec::kDefaultOutputDigits, which simulation.cpp checks is this).
constexpr int kSignificantDoubleFoldedDigits = 10;

/// Writes `v` with `digits` significant digits (1 to 17) at `first` and returns one past its last
/// character (no terminating NUL). `first` must have room for kSignificantDoubleMaxChars
/// characters: all of them may be written, and those after the returned end are unspecified.
char* to_chars_significant(char* first, double v, int digits) noexcept;

}  // namespace aar
