#pragma once
/// @file decimal_digits.hpp
/// Internal to the engine's number formatters (shortest_double.cpp, significant_double.cpp): exact
/// integer logarithms, powers of ten and the digit writers they share. Not installed.

#include <cstdint>
#include <cstring>

namespace aar {
namespace decimal_detail {

__extension__ typedef unsigned __int128 u128;  // GCC/Clang; __extension__ keeps -Wpedantic quiet

// The integer logarithms below are exact over the whole double range: the table generator
// checks each against exact rational arithmetic.
// floor(log10(2^q)) for q in [-1074, 971].
inline int floor_log10_pow2(int q) {
  return (q * 315653) >> 20;
}
// floor(log10(3/4 * 2^q)) for q in [-1074, 971].
inline int floor_log10_three_quarters_pow2(int q) {
  return (q * 1262611 - 524031) >> 22;
}
// floor(log2(10^k)) for k in [-292, 324].
inline int floor_log2_pow10(int k) {
  return (k * 1741647) >> 19;
}

// A double's bits: sign, the 52 fraction bits and the biased exponent (0 for zero and
// subnormals, 0x7ff for infinities and NaN).
struct DoubleBits {
  bool negative = false;
  std::uint64_t fraction = 0;
  int biased_exponent = 0;
};
inline DoubleBits double_bits(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return {(bits >> 63) != 0, bits & ((std::uint64_t{1} << 52) - 1),
          static_cast<int>((bits >> 52) & 0x7ff)};
}
// Zero, infinity or NaN as both formatters write them ("0", "-0", "inf", "-inf", "nan", "-nan")
// at first; returns one past the end, or nullptr (nothing written) for any other value.
inline char* write_zero_or_non_finite(char* first, const DoubleBits& b) {
  if (b.biased_exponent != 0x7ff && (b.biased_exponent != 0 || b.fraction != 0)) {
    return nullptr;
  }
  char* p = first;
  if (b.negative) {
    *p++ = '-';
  }
  if (b.biased_exponent == 0) {
    *p = '0';
    return p + 1;
  }
  std::memcpy(p, b.fraction != 0 ? "nan" : "inf", 3);
  return p + 3;
}

constexpr std::uint64_t kPow10[] = {1ull,
                                    10ull,
                                    100ull,
                                    1000ull,
                                    10000ull,
                                    100000ull,
                                    1000000ull,
                                    10000000ull,
                                    100000000ull,
                                    1000000000ull,
                                    10000000000ull,
                                    100000000000ull,
                                    1000000000000ull,
                                    10000000000000ull,
                                    100000000000000ull,
                                    1000000000000000ull,
                                    10000000000000000ull,
                                    100000000000000000ull,
                                    1000000000000000000ull,
                                    10000000000000000000ull};

// Number of decimal digits of d >= 1.
inline int digit_count(std::uint64_t d) {
  const int bits = 64 - __builtin_clzll(d);
  const int t = (bits * 1233) >> 12;  // floor(log10(2^bits)), or one less
  return t + (d >= kPow10[t] ? 1 : 0);
}

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

inline void write_pair(char* p, std::uint32_t two_digits) {
  std::memcpy(p, kDigitPairs + 2 * two_digits, 2);
}

// The exponent of scientific notation as printf's %e and std::to_chars write it: 'e', its sign
// and at least two digits (e-07, e+23, e-308). Returns one past the end.
inline char* write_exponent(char* p, int x) {
  *p++ = 'e';
  *p++ = x < 0 ? '-' : '+';
  auto ax = static_cast<unsigned>(x < 0 ? -x : x);
  if (ax >= 100) {
    *p++ = static_cast<char>('0' + ax / 100);
    ax %= 100;
  }
  write_pair(p, ax);
  return p + 2;
}

// The eight decimal digits of x < 10^8 (leading zeros included) as the values 0-9 in the bytes of
// a word, the first digit in the lowest byte, all at once: the two halves of four digits in 32-bit
// lanes, split into pairs in 16-bit lanes, then into digits in bytes. No lane overflows: 9999 *
// 5243 < 2^26, 99 * 103 < 2^14. The number of trailing zero digits of a non-zero x is the count of
// zero bytes at the top, __builtin_clzll(word) / 8.
inline std::uint64_t eight_digit_values(std::uint32_t x) {
  const std::uint64_t y = (x / 10000) | (static_cast<std::uint64_t>(x % 10000) << 32);
  const std::uint64_t hundreds = ((y * 5243) >> 19) & 0x0000007f0000007full;  // lane / 100
  const std::uint64_t pairs = hundreds | ((y - hundreds * 100) << 16);
  const std::uint64_t tens = ((pairs * 103) >> 10) & 0x000f000f000f000full;  // lane / 10
  return tens | ((pairs - tens * 10) << 8);
}

// Stores the digit word of eight_digit_values as eight characters at p.
inline void store_eight(char* p, std::uint64_t digit_values) {
  std::uint64_t bytes = digit_values | 0x3030303030303030ull;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  bytes = __builtin_bswap64(bytes);
#endif
  std::memcpy(p, &bytes, 8);
}

// Writes exactly eight digits of x < 10^8 (leading zeros included) at p.
inline void write_eight(char* p, std::uint32_t x) {
  store_eight(p, eight_digit_values(x));
}

// Writes the n digits of d (10^(n-1) <= d < 10^n, n <= 17) at p followed by 17 - n zeros: always
// 17 characters, so that no length decides a branch.
inline void write_seventeen(char* p, std::uint64_t d, int n) {
  const std::uint64_t d17 = d * kPow10[17 - n];
  const std::uint64_t first = d17 / 10000000000000000ull;
  const std::uint64_t rest = d17 - first * 10000000000000000ull;
  p[0] = static_cast<char>('0' + first);
  write_eight(p + 1, static_cast<std::uint32_t>(rest / 100000000));
  write_eight(p + 9, static_cast<std::uint32_t>(rest % 100000000));
}

// Removes the trailing zeros of d (at most 15 of them) into the exponent.
inline void strip_trailing_zeros(std::uint64_t* d, int* exponent) {
  if (*d % 100000000 == 0) {
    *d /= 100000000;
    *exponent += 8;
  }
  if (*d % 10000 == 0) {
    *d /= 10000;
    *exponent += 4;
  }
  if (*d % 100 == 0) {
    *d /= 100;
    *exponent += 2;
  }
  if (*d % 10 == 0) {
    *d /= 10;
    *exponent += 1;
  }
}

}  // namespace decimal_detail
}  // namespace aar
