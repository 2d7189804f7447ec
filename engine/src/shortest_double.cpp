#include "aar/shortest_double.hpp"

#include <cstdint>
#include <cstring>

#include "decimal_digits.hpp"
#include "shortest_double_table.hpp"

namespace aar {
namespace {

using shortest_double_detail::kPow10Inv;
using shortest_double_detail::kPow10InvMinK;
using shortest_double_detail::U128Parts;

using namespace decimal_detail;  // NOLINT: the shared digit helpers

// Round to odd of (g * cp) / 2^128: the integer part, with its lowest bit set if the fraction is
// not zero. g is the 128-bit upper approximation of a power of ten (relative error < 2^-127) and
// cp < 2^59, so the product exceeds the exact one by less than 2^-69 units. The fraction is judged
// by its first 64 bits: an exact result keeps them zero, and Schubfach's analysis shows that the
// fraction of an inexact one is never as small as 2^-63 (nor within 2^-63 of the next integer)
// for any double, so the integer part and the odd bit are those of the exact value.
std::uint64_t round_to_odd(const U128Parts& g, std::uint64_t cp) {
  const u128 lo = static_cast<u128>(g.lo) * cp;
  const u128 hi = static_cast<u128>(g.hi) * cp;
  const u128 mid = static_cast<u128>(static_cast<std::uint64_t>(hi)) + (lo >> 64);
  const std::uint64_t integer =
      static_cast<std::uint64_t>(hi >> 64) + static_cast<std::uint64_t>(mid >> 64);
  const std::uint64_t fraction = static_cast<std::uint64_t>(mid);
  return integer | (fraction != 0 ? 1u : 0u);
}

// Writes the decimal digits of d (no leading zeros) so that the last one is at end[-1].
void write_digits_backward(char* end, std::uint64_t d) {
  do {
    *--end = static_cast<char>('0' + d % 10);
    d /= 10;
  } while (d != 0);
}

// Writes the exact integer c * 2^q (an integer below 10^22) in `length` characters at p. Only
// for integers above 2^53, whose shortest digits followed by zeros can differ from the value.
char* write_exact_integer(char* p, std::uint64_t c, int q, int length) {
  const u128 v = q >= 0 ? static_cast<u128>(c) << q : static_cast<u128>(c >> -q);
  char* const end = p + length;
  constexpr std::uint64_t k1e19 = 10000000000000000000ull;
  const auto high = static_cast<std::uint64_t>(v / k1e19);
  auto low = static_cast<std::uint64_t>(v % k1e19);
  if (high == 0) {
    write_digits_backward(end, low);
  } else {
    for (int i = 1; i <= 19; ++i) {
      end[-i] = static_cast<char>('0' + low % 10);
      low /= 10;
    }
    write_digits_backward(end - 19, high);
  }
  return end;
}

// The shortest decimal d * 10^exponent in the rounding interval of c * 2^q (c > 0), nearest to
// it among the shortest, ties to even; d has no trailing zeros.
struct Decimal {
  std::uint64_t d;
  int exponent;
};

Decimal shortest_decimal(std::uint64_t c, int q, bool irregular) {
  // Scale by 10^-k so that the rounding interval is between 1 and 10 units wide: it then holds at
  // most one multiple of 10 and at least one integer. Everything is in quarter units (4c).
  const int k = irregular ? floor_log10_three_quarters_pow2(q) : floor_log10_pow2(q);
  const int h = q + floor_log2_pow10(-k) + 1;  // in [1, 4]: the product's point is at bit 128
  const U128Parts& g = kPow10Inv[k - kPow10InvMinK];
  const std::uint64_t cb = c << 2;
  const std::uint64_t cbl = irregular ? cb - 1 : cb - 2;  // the lower neighbour is closer at 2^52
  const std::uint64_t cbr = cb + 2;
  const std::uint64_t vb = round_to_odd(g, cb << h);
  const std::uint64_t vbl = round_to_odd(g, cbl << h);
  const std::uint64_t vbr = round_to_odd(g, cbr << h);
  // Round-to-nearest-even reading: the interval's ends belong to it when c is even. With
  // round-to-odd values an end compares correctly against a multiple of 4 by adding 1 when
  // excluded.
  const std::uint64_t excluded = c & 1;
  const std::uint64_t s = vb >> 2;
  const std::uint64_t sp10 = s / 10 * 10;
  const std::uint64_t tp10 = sp10 + 10;
  const bool sp10_in = vbl + excluded <= sp10 << 2;
  const bool tp10_in = (tp10 << 2) + excluded <= vbr;
  Decimal r;
  if (sp10_in || tp10_in) {
    // The only multiple of 10 in the interval: no other decimal has as few digits.
    r = {(sp10_in ? sp10 : tp10) / 10, k + 1};
    strip_trailing_zeros(&r.d, &r.exponent);  // below 10^16: at most 15 zeros
  } else {
    const std::uint64_t t = s + 1;
    const bool s_in = vbl + excluded <= s << 2;
    const bool t_in = (t << 2) + excluded <= vbr;
    std::uint64_t d;
    if (s_in != t_in) {
      d = s_in ? s : t;
    } else {
      // Both in: the nearer to the value; 4s + 2 is the midpoint between s and t.
      const std::uint64_t mid = (s << 2) + 2;
      d = (vb < mid || (vb == mid && (s & 1) == 0)) ? s : t;
    }
    r = {d, k};  // not a multiple of 10: that would have been taken above
  }
  return r;
}

}  // namespace

char* to_chars_shortest(char* first, double v) noexcept {
  const DoubleBits b = double_bits(v);
  if (char* end = write_zero_or_non_finite(first, b)) {
    return end;
  }
  std::uint64_t c;
  int q;
  if (b.biased_exponent == 0) {
    c = b.fraction;
    q = -1074;
  } else {
    c = b.fraction | (std::uint64_t{1} << 52);
    q = b.biased_exponent - 1075;
  }

  Decimal dec;
  if (q <= 0 && q >= -52 && (c & ((std::uint64_t{1} << -q) - 1)) == 0) {
    // An integer below 2^53: its own digits, less trailing zeros, are the shortest (a decimal with
    // fewer digits is at least 1 away, and the interval reaches at most 1/2).
    dec = {c >> -q, 0};
    strip_trailing_zeros(&dec.d, &dec.exponent);  // below 2^53 < 10^16: at most 15 zeros
  } else {
    dec = shortest_decimal(c, q, b.fraction == 0 && b.biased_exponent > 1);
  }

  // The text is put together in a scratch buffer, where fixed-size writes may run past its end,
  // and then copied out whole.
  char buf[64];
  char* p = buf;
  *p = '-';
  p += b.negative ? 1 : 0;
  const int n = digit_count(dec.d);
  const int x = dec.exponent + n - 1;  // scientific exponent: d.ddd * 10^x
  const int exponent_digits = (x >= 100 || x <= -100) ? 3 : 2;
  const int scientific_length = n + (n > 1 ? 1 : 0) + 2 + exponent_digits;
  if (x >= 0 && x < n - 1) {
    // ddd.ddd with the point inside: always shorter than scientific.
    write_seventeen(p, dec.d, n);
    std::memmove(p + x + 2, p + x + 1, 16);
    p[x + 1] = '.';
    p += n + 1;
  } else if (x < 0 && n + 1 - x <= scientific_length) {
    // 0.ddd to 0.000ddd
    std::memcpy(p, "0.000", 5);
    write_seventeen(p + 1 - x, dec.d, n);
    p += 1 - x + n;
  } else if (x >= n - 1 && x + 1 <= scientific_length) {
    // An integer in fixed notation (at most 22 digits): every digit of the exact value.
    if (q <= 0) {
      // Below 2^53, where the value is its shortest digits followed by zeros.
      std::memset(p, '0', 24);
      write_seventeen(p, dec.d, n);
      p += x + 1;
    } else {
      p = write_exact_integer(p, c, q, x + 1);
    }
  } else {
    // Scientific: d[.ddd]e±XX[X]
    write_seventeen(p + 1, dec.d, n);
    p[0] = p[1];
    p[1] = '.';
    p += n > 1 ? n + 1 : 1;
    p = write_exponent(p, x);
  }
  std::memcpy(first, buf, kShortestDoubleMaxChars);
  return first + (p - buf);
}

}  // namespace aar
