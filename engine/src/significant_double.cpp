#include "aar/significant_double.hpp"

#include <bit>
#include <cassert>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "decimal_digits.hpp"
#include "shortest_double_table.hpp"

namespace aar {
namespace {

using decimal_detail::double_bits;
using decimal_detail::DoubleBits;
using decimal_detail::eight_digit_values;
using decimal_detail::floor_log10_pow2;
using decimal_detail::floor_log2_pow10;
using decimal_detail::kPow10;
using decimal_detail::store_eight;
using decimal_detail::u128;
using decimal_detail::write_exponent;
using decimal_detail::write_pair;
using decimal_detail::write_zero_or_non_finite;
using shortest_double_detail::kPow10Inv;
using shortest_double_detail::kPow10InvMaxK;
using shortest_double_detail::kPow10InvMinK;

constexpr std::uint64_t kPow5[] = {1ull,
                                   5ull,
                                   25ull,
                                   125ull,
                                   625ull,
                                   3125ull,
                                   15625ull,
                                   78125ull,
                                   390625ull,
                                   1953125ull,
                                   9765625ull,
                                   48828125ull,
                                   244140625ull,
                                   1220703125ull,
                                   6103515625ull,
                                   30517578125ull,
                                   152587890625ull,
                                   762939453125ull,
                                   3814697265625ull,
                                   19073486328125ull,
                                   95367431640625ull,
                                   476837158203125ull,
                                   2384185791015625ull};  // 5^22, the largest below 2^53

// The number of bits below the point of the product c * g(k) / 2^64 (c * 2^q * 10^-k scaled by
// the table's g(k) ~ 10^-k * 2^(127 - e(k))).
int point_bits(int q, int k) {
  return 63 - q - floor_log2_pow10(-k);
}

// Whether c * 2^q * 10^-k is exactly an integer plus one half.
bool is_midpoint(std::uint64_t c, int q, int k) {
  const int zeros = __builtin_ctzll(c);
  if (k <= 0) {
    // c * 5^-k * 2^(q - k), with 5^-k odd: a half exactly when its power of two is -1.
    return zeros + q - k == -1;
  }
  // c * 2^(q - k) / 5^k: twice it is an odd integer only if 5^k divides c (so k <= 22).
  return zeros + q - k + 1 == 0 && k <= 22 && c % kPow5[k] == 0;
}

// Whether round_exact is proven right for every c at (q, k): no value that is not a midpoint lies
// within 2^-66 units of one. For k <= 0, c * 2^q * 10^-k is an integer times 2^(q - k), so a value
// off a midpoint is at least 2^(q - k) units from it. For k > 0 it is c * 2^(q - k) / 5^k: with
// q - k >= -1 its distance from a midpoint is a whole number over 2 * 5^k (at least 1/(2 * 5^k),
// above 2^-66 for k <= 27); with q - k < -1 it is at least 2^(q - k) / 5^k, which is above 2^-66
// for every c in [2^52, 2^53) because then the result has fewer than 2^61 units. With 10 digits,
// every binary exponent from about 2.3e-10 to 1.3e36 qualifies; outside, snprintf is asked.
bool exact_is_proven(int q, int k) {
  return k <= 0 ? q - k >= -66 : (q - k < -1 || k <= 27);
}

// c * 2^q * 10^-k rounded to an integer, to nearest, ties to even, with the full 128-bit power
// of ten: the 192-bit product exceeds the exact value by less than 2^-66 units, so a product at
// the half with all lower bits zero is below it, one above it is above it unless the value is an
// exact midpoint, which is recognised exactly. Returns the integer part before rounding too.
std::uint64_t round_exact(std::uint64_t c, int q, int k, std::uint64_t* integer_part) {
  const auto& g = kPow10Inv[k - kPow10InvMinK];
  const u128 lo = static_cast<u128>(c) * g.lo;
  const u128 hi = static_cast<u128>(c) * g.hi;
  const auto word0 = static_cast<std::uint64_t>(lo);
  const u128 top = hi + (lo >> 64);    // the product's upper 128 bits (no carry out: c * g < 2^181)
  const int shift = point_bits(q, k);  // in (55, 117]
  const auto integer = static_cast<std::uint64_t>(top >> shift);
  const u128 fraction = top & ((static_cast<u128>(1) << shift) - 1);
  const u128 half = static_cast<u128>(1) << (shift - 1);
  *integer_part = integer;
  if (is_midpoint(c, q, k)) {
    return integer + (integer & 1);
  }
  return integer + (fraction > half || (fraction == half && word0 != 0) ? 1 : 0);
}

// The same for results below 10^11 from the upper 64 bits of the power of ten only (relative
// error below 2^-63, so below 2^-26 units): false, and nothing rounded, when the fraction is
// within 2^-24 of a half, where only round_exact can tell.
bool round_fast(std::uint64_t c, int q, int k, std::uint64_t* rounded,
                std::uint64_t* integer_part) {
  const u128 product = static_cast<u128>(c) * kPow10Inv[k - kPow10InvMinK].hi;
  const int shift = point_bits(q, k) - 64;  // the point is in the upper word: result < 2^37
  const auto upper = static_cast<std::uint64_t>(product >> 64);
  const auto lower = static_cast<std::uint64_t>(product);
  const std::uint64_t integer = upper >> shift;
  // The fraction as a 64-bit fixed-point number (its first 64 bits).
  const std::uint64_t fraction = (upper << (64 - shift)) | (lower >> shift);
  constexpr std::uint64_t kHalf = std::uint64_t{1} << 63;
  constexpr std::uint64_t kDoubt = std::uint64_t{1} << 40;  // 2^-24 units
  if (fraction - (kHalf - kDoubt) < 2 * kDoubt) {
    return false;
  }
  *integer_part = integer;
  *rounded = integer + (fraction >= kHalf ? 1 : 0);
  return true;
}

char* write_with_snprintf(char* first, double v, int digits) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::memcpy(first, buf, kSignificantDoubleMaxChars);
  return first + n;
}

// A text of up to 16 characters as two words, the first character in the lowest byte of `lo`:
// the layouts of up to ten digits are put together in registers and stored once. Put together in
// memory from smaller stores and copied out, a text is a load that spans several stores still in
// the store buffer, and waits for all of them (a store-forwarding stall: a third of this
// function's profile samples fell on that copy, and a loop over a run's values is 7 % faster
// without it, docs/performance.md). Two 64-bit words, not one 128-bit integer: a shift of a
// 128-bit integer by a variable count is a dozen instructions.
struct Text16 {
  std::uint64_t lo;
  std::uint64_t hi;
};

// The text `t` with '.' inserted before its character `at` (1 to 15); its last character is lost.
Text16 insert_point(Text16 t, int at) {
  if (at < 8) {
    const std::uint64_t below = (std::uint64_t{1} << (8 * at)) - 1;
    return {(t.lo & below) | std::uint64_t{'.'} << (8 * at) | (t.lo & ~below) << 8,
            t.hi << 8 | t.lo >> 56};
  }
  const std::uint64_t below = (std::uint64_t{1} << (8 * (at - 8))) - 1;
  return {t.lo, (t.hi & below) | std::uint64_t{'.'} << (8 * (at - 8)) | (t.hi & ~below) << 8};
}

// The text `t` after `count` (1 to 7) characters, given as the low bytes of `prefix`.
Text16 after_prefix(Text16 t, int count, std::uint64_t prefix) {
  const int bits = 8 * count;
  return {t.lo << bits | prefix, t.hi << bits | t.lo >> (64 - bits)};
}

void store(char* p, Text16 t) {
  if constexpr (std::endian::native == std::endian::big) {
    t = {__builtin_bswap64(t.lo), __builtin_bswap64(t.hi)};
  }
  std::memcpy(p, &t.lo, 8);
  std::memcpy(p + 8, &t.hi, 8);
}

// Writes d (10^(digits-1) <= d < 10^digits, digits at most 10), the rounded value d.ddd * 10^x10,
// in printf's %g layout for `digits` significant digits. Returns one past the end; at most 17
// characters are written (a sign, ten digits, a point and a five-character exponent).
[[gnu::always_inline]] inline char* write_ten(char* first, bool negative, std::uint64_t d, int x10,
                                              int digits) {
  const std::uint64_t d10 = d * kPow10[10 - digits];  // in [10^9, 10^10)
  const auto head = static_cast<std::uint32_t>(d10 / 100000000);
  const auto tail = static_cast<std::uint32_t>(d10 - std::uint64_t{head} * 100000000);
  const std::uint64_t tail_digits = eight_digit_values(tail);
  // The significant digits: ten less the trailing zeros.
  const int n = 10 - (tail != 0 ? __builtin_clzll(tail_digits) / 8 : 8 + (head % 10 == 0 ? 1 : 0));
  constexpr std::uint64_t kZeros = 0x3030303030303030ull;  // "00000000"
  std::uint16_t pair;
  std::memcpy(&pair, decimal_detail::kDigitPairs + 2 * head, 2);
  if constexpr (std::endian::native == std::endian::big) {
    pair = static_cast<std::uint16_t>(pair >> 8 | pair << 8);  // the first digit in the low byte
  }
  // The ten digits, then six '0' (the digits past n are '0' too).
  const std::uint64_t eight = tail_digits | kZeros;
  const Text16 ten = {pair | eight << 16, eight >> 48 | kZeros << 16};
  Text16 t;
  int length;
  const bool scientific = x10 < -4 || x10 >= digits;
  if (scientific) {  // d[.ddd], the exponent after it
    t = n > 1 ? insert_point(ten, 1) : ten;
    length = n > 1 ? n + 1 : 1;
  } else if (x10 >= 0) {
    if (n <= x10 + 1) {
      t = ten;  // an integer: its digits, then zeros up to the point
      length = x10 + 1;
    } else {
      t = insert_point(ten, x10 + 1);  // ddd.ddd with the point inside
      length = n + 1;
    }
  } else {                     // 0.ddd to 0.0000ddd
    const int lead = 1 - x10;  // "0." and -x10 - 1 zeros: 2 to 5 characters
    t = after_prefix(ten, lead, 0x303030302e30ull & ((std::uint64_t{1} << (8 * lead)) - 1));
    length = lead + n;  // at most 15
  }
  if (negative) {
    t = after_prefix(t, 1, '-');
    ++length;
  }
  store(first, t);
  char* const end = first + length;
  return scientific ? write_exponent(end, x10) : end;
}

// to_chars_significant for every value and digit count: the exact rounding where the fast one
// cannot tell, and snprintf where neither is proven.
[[gnu::noinline]] char* to_chars_general(char* first, double v, int digits) {
  const DoubleBits b = double_bits(v);
  if (char* end = write_zero_or_non_finite(first, b)) {
    return end;
  }
  // v = c * 2^q with c in [2^52, 2^53) (subnormals shifted up).
  std::uint64_t c;
  int q;
  if (b.biased_exponent == 0) {
    const int shift = __builtin_clzll(b.fraction) - 11;
    c = b.fraction << shift;
    q = -1074 - shift;
  } else {
    c = b.fraction | (std::uint64_t{1} << 52);
    q = b.biased_exponent - 1075;
  }

  // 10^e10 <= v < 10^(e10 + 2): scaled by 10^-k, `digits` or one more integer digits.
  const int e10 = floor_log10_pow2(q + 52);
  int k = e10 - (digits - 1);
  if (k < kPow10InvMinK || k + 1 > kPow10InvMaxK) {
    return write_with_snprintf(first, v, digits);
  }
  const std::uint64_t limit = kPow10[digits];
  std::uint64_t d;
  std::uint64_t integer;
  const bool fast = digits <= 10;
  // d and integer at k; false where neither way is known to round as printf does.
  auto round_at = [&](int kk) {
    if (fast && round_fast(c, q, kk, &d, &integer)) {
      return true;
    }
    if (!exact_is_proven(q, kk)) {
      return false;
    }
    d = round_exact(c, q, kk, &integer);
    return true;
  };
  if (!round_at(k)) {
    return write_with_snprintf(first, v, digits);
  }
  if (integer >= limit) {  // v >= 10^(e10 + 1): one digit too many
    ++k;
    if (!round_at(k)) {
      return write_with_snprintf(first, v, digits);
    }
  }
  if (d == limit) {  // rounded up to the next power of ten: 9.99.. -> 10.0
    d = kPow10[digits - 1];
    ++k;
  }
  const int x10 = k + digits - 1;  // the rounded value is d.ddd * 10^x10

  if (fast) {
    return write_ten(first, b.negative, d, x10, digits);
  }

  // The digits, left-aligned and padded with zeros to 17 (at least 24 characters readable), and
  // how many are significant.
  char s[32];
  int n;
  {
    const std::uint64_t d17 = d * kPow10[17 - digits];  // in [10^16, 10^17)
    const std::uint64_t head = d17 / 10000000000000000ull;
    const std::uint64_t rest = d17 - head * 10000000000000000ull;
    const auto middle = static_cast<std::uint32_t>(rest / 100000000);
    const auto tail = static_cast<std::uint32_t>(rest % 100000000);
    const std::uint64_t middle_digits = eight_digit_values(middle);
    const std::uint64_t tail_digits = eight_digit_values(tail);
    s[0] = static_cast<char>('0' + head);
    store_eight(s + 1, middle_digits);
    store_eight(s + 9, tail_digits);
    std::memcpy(s + 17, "00000000", 8);
    int zeros;
    if (tail != 0) {
      zeros = __builtin_clzll(tail_digits) / 8;
    } else if (middle != 0) {
      zeros = 8 + __builtin_clzll(middle_digits) / 8;
    } else {
      zeros = 16;
    }
    n = 17 - zeros;
  }

  // printf's %g layout, put together in a scratch buffer where fixed-size copies may run past
  // the end, then copied out whole.
  char buf[64];
  char* p = buf;
  *p = '-';
  p += b.negative ? 1 : 0;
  if (x10 < -4 || x10 >= digits) {
    // Scientific: d[.ddd]e±XX[X]
    p[0] = s[0];
    p[1] = '.';
    std::memcpy(p + 2, s + 1, 16);
    p += n > 1 ? n + 1 : 1;
    p = write_exponent(p, x10);
  } else if (x10 >= 0) {
    std::memcpy(p, s, 17);
    if (n <= x10 + 1) {
      p += x10 + 1;  // an integer: its digits, then zeros up to the point
    } else {
      std::memcpy(p + x10 + 2, s + x10 + 1, 16);  // ddd.ddd with the point inside
      p[x10 + 1] = '.';
      p += n + 1;
    }
  } else {
    std::memcpy(p, "0.0000", 6);  // 0.ddd to 0.0000ddd
    std::memcpy(p + 1 - x10, s, 17);
    p += 1 - x10 + n;
  }
  std::memcpy(first, buf, kSignificantDoubleMaxChars);
  return first + (p - buf);
}

// The common case on its own, with few registers to save: up to ten digits of a normal double
// that the upper 64 bits of the power of ten round (to_chars_general does the same steps, and the
// rest).
[[gnu::always_inline]] inline char* to_chars_fast(char* first, double v, int digits) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const int biased_exponent = static_cast<int>((bits >> 52) & 0x7ff);
  if (digits <= 10 && biased_exponent != 0 && biased_exponent != 0x7ff) {
    const std::uint64_t c = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
    const int q = biased_exponent - 1075;
    int k = floor_log10_pow2(q + 52) - (digits - 1);
    std::uint64_t d;
    std::uint64_t integer;
    if (k >= kPow10InvMinK && k + 1 <= kPow10InvMaxK && round_fast(c, q, k, &d, &integer)) {
      const std::uint64_t limit = kPow10[digits];
      if (integer < limit || round_fast(c, q, ++k, &d, &integer)) {
        if (d == limit) {
          d = kPow10[digits - 1];
          ++k;
        }
        return write_ten(first, (bits >> 63) != 0, d, k + digits - 1, digits);
      }
    }
  }
  return to_chars_general(first, v, digits);
}

}  // namespace

char* to_chars_significant(char* first, double v, int digits) noexcept {
  assert(digits >= 1 && digits <= 17);
  // The time history's default, with its digit count a constant the compiler folds in.
  if (digits == kSignificantDoubleFoldedDigits) {
    return to_chars_fast(first, v, kSignificantDoubleFoldedDigits);
  }
  return to_chars_fast(first, v, digits);
}

}  // namespace aar
