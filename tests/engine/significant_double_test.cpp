// Tests of aar/significant_double.hpp: to_chars_significant(p, v, n) writes exactly the bytes of
// snprintf("%.*g", n, v), for every n from 1 to 17, on random bit patterns, on the values
// simulations produce, and where a rounding shortcut goes wrong first: exact decimal midpoints
// (0.125 to two digits: ties to even), their neighbours one ulp away (no longer ties), decimal
// midpoints that are not doubles (0.15 is 0.1499999..., so it rounds down), values that round up
// to the next power of ten (9.95 -> 10), the switch between fixed and scientific notation, and
// the ends of the range (subnormals, the largest double) where snprintf itself is asked.
#include "aar/significant_double.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace aar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string ours(double v, int digits) {
  char buf[kSignificantDoubleMaxChars + 8];
  std::memset(buf, '#', sizeof buf);
  char* const end = to_chars_significant(buf, v, digits);
  EXPECT_LE(static_cast<std::size_t>(end - buf), kSignificantDoubleMaxChars);
  EXPECT_EQ(buf[kSignificantDoubleMaxChars], '#') << "wrote past the room it may use";
  return std::string(buf, end);
}

std::string reference(double v, int digits) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::string(buf, static_cast<std::size_t>(n));
}

double from_bits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Compares values at every digit count (or one); records the first few mismatches, counts all.
class Checker {
 public:
  void check(double v, int digits) {
    ++count_;
    const std::string a = ours(v, digits);
    const std::string b = reference(v, digits);
    if (a != b) {
      if (mismatches_ < 10) {
        std::uint64_t u;
        std::memcpy(&u, &v, sizeof u);
        char bits[32];
        std::snprintf(bits, sizeof bits, "%016llx", static_cast<unsigned long long>(u));
        ADD_FAILURE() << "bits " << bits << ", " << digits << " digits: snprintf '" << b
                      << "', ours '" << a << "'";
      }
      ++mismatches_;
    }
  }
  void check_all_digits(double v) {
    for (int n = 1; n <= 17; ++n) {
      check(v, n);
    }
  }
  // v, -v and their neighbours one and two ulps away.
  void check_around(double v, int digits) {
    double up = v;
    double down = v;
    check(v, digits);
    check(-v, digits);
    for (int i = 0; i < 2; ++i) {
      up = std::nextafter(up, kInf);
      down = std::nextafter(down, -kInf);
      check(up, digits);
      check(down, digits);
    }
  }
  ~Checker() {
    EXPECT_EQ(mismatches_, 0) << "of " << count_ << " values";
    EXPECT_GT(count_, 0);
  }

 private:
  long count_ = 0;
  long mismatches_ = 0;
};

TEST(SignificantDouble, WritesTheKnownTextsOfSpecialAndTypicalValues) {
  // Literal expectations, so that the behaviour is pinned apart from the C library's.
  EXPECT_EQ(ours(0.0, 10), "0");
  EXPECT_EQ(ours(-0.0, 10), "-0");
  EXPECT_EQ(ours(kInf, 3), "inf");
  EXPECT_EQ(ours(-kInf, 3), "-inf");
  EXPECT_EQ(ours(std::numeric_limits<double>::quiet_NaN(), 5), "nan");
  EXPECT_EQ(ours(-std::numeric_limits<double>::quiet_NaN(), 5), "-nan");
  EXPECT_EQ(ours(0.1 + 0.2, 10), "0.3");
  EXPECT_EQ(ours(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_EQ(ours(0.125, 2), "0.12");     // an exact tie: to even
  EXPECT_EQ(ours(0.375, 2), "0.38");     // an exact tie: to even, upwards
  EXPECT_EQ(ours(2.5, 1), "2");          // ties to even in the integer part too
  EXPECT_EQ(ours(0.15, 1), "0.1");       // 0.15 is 0.1499999999999999944...: not a tie
  EXPECT_EQ(ours(9.95, 2), "9.9");       // 9.949999999999999289...
  EXPECT_EQ(ours(9.96, 2), "10");        // rounds up to the next power of ten
  EXPECT_EQ(ours(99999.5, 5), "1e+05");  // ... and then needs the scientific form
  EXPECT_EQ(ours(123456.0, 6), "123456");
  EXPECT_EQ(ours(1234567.0, 6), "1.23457e+06");
  EXPECT_EQ(ours(0.0001, 10), "0.0001");  // exponent -4: still fixed
  EXPECT_EQ(ours(0.00001234, 3), "1.23e-05");
  EXPECT_EQ(ours(-273.15, 10), "-273.15");
  EXPECT_EQ(ours(600.0, 10), "600");
  EXPECT_EQ(ours(1e10, 10), "1e+10");
  EXPECT_EQ(ours(5e-324, 10), "4.940656458e-324");
  // The longest texts of up to ten digits: a sign, four zeros after the point and ten digits
  // (16 characters), and a sign, ten digits and a three-digit exponent (17).
  EXPECT_EQ(ours(-0.0001234567891, 10), "-0.0001234567891");
  EXPECT_EQ(ours(-1.234567891e-100, 10), "-1.234567891e-100");
  EXPECT_EQ(ours(-9876543210.0, 10), "-9876543210");
  EXPECT_EQ(ours(1.7976931348623157e308, 17), "1.7976931348623157e+308");
  EXPECT_EQ(ours(-1.2345678901234567e-300, 17), "-1.2345678901234568e-300");  // its 17 digits
}

TEST(SignificantDouble, MatchesSnprintfForRandomBitPatterns) {
  Checker c;
  std::mt19937_64 rng(20261218);
  for (int i = 0; i < 60000; ++i) {
    c.check_all_digits(from_bits(rng()));
  }
}

TEST(SignificantDouble, MatchesSnprintfForValuesSimulationsProduce) {
  // Log-uniform magnitudes from 1e-12 to 1e8, both signs, and the same rounded to a few decimals
  // (values close to short decimals, where ties and near-ties are).
  Checker c;
  std::mt19937_64 rng(50);
  std::uniform_real_distribution<double> log10_magnitude(-12.0, 8.0);
  std::uniform_int_distribution<int> decimals(0, 8);
  std::uniform_int_distribution<int> digits(1, 17);
  for (int i = 0; i < 400000; ++i) {
    const double v = ((rng() & 1) ? 1.0 : -1.0) * std::pow(10.0, log10_magnitude(rng));
    const double scale = std::pow(10.0, decimals(rng));
    c.check(v, digits(rng));
    c.check(std::round(v * scale) / scale, digits(rng));
    c.check(v, 10);  // the time history's default
  }
}

TEST(SignificantDouble, RoundsExactTiesToEvenAndTheirNeighboursAway) {
  // Dyadic values m / 2^j are exact ties at some digit counts: (2i + 1) / 2^j has j digits after
  // the point ending in 5. One ulp either side is no longer a tie, and must round away from it.
  Checker c;
  for (int j = 1; j <= 24; ++j) {
    for (std::uint64_t odd = 1; odd < 1000; odd += 2) {
      const double v = std::ldexp(static_cast<double>(odd), -j);
      for (int n = 1; n <= 17; ++n) {
        c.check_around(v, n);
      }
    }
  }
  // Integers ending in 5 (ties below the integer's own digit count) and halves of large odd
  // integers (ties at the point), up to 2^53.
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t m = rng() >> (11 + rng() % 40);
    c.check_around(static_cast<double>(m * 10 + 5), 1 + static_cast<int>(rng() % 17));
    c.check_around(static_cast<double>(m | 1) + 0.5, 1 + static_cast<int>(rng() % 17));
  }
}

TEST(SignificantDouble, MatchesSnprintfNearDecimalTiesThatAreNotDoubles) {
  // d.ddd5 * 10^e for random digits: the nearest double is a hair above or below the tie, the
  // case a product with too few bits would round the wrong way.
  Checker c;
  std::mt19937_64 rng(15);
  for (int i = 0; i < 40000; ++i) {
    const int n = 1 + static_cast<int>(rng() % 16);
    const std::uint64_t d = static_cast<std::uint64_t>(std::pow(10.0, n - 1)) +
                            rng() % static_cast<std::uint64_t>(9 * std::pow(10.0, n - 1));
    const int e = static_cast<int>(rng() % 60) - 30;
    char text[64];
    std::snprintf(text, sizeof text, "%llu5e%d", static_cast<unsigned long long>(d), e - n);
    c.check_around(std::strtod(text, nullptr), n);
  }
}

TEST(SignificantDouble, MatchesSnprintfAtPowersOfTwoAndTenAndTheRangeEnds) {
  Checker c;
  for (int e = -1074; e <= 1023; ++e) {
    const double v = std::ldexp(1.0, e);
    for (int n = 1; n <= 17; ++n) {
      c.check_around(v, n);
    }
  }
  for (int e = -323; e <= 308; ++e) {
    char text[16];
    std::snprintf(text, sizeof text, "1e%d", e);
    const double v = std::strtod(text, nullptr);
    for (int n = 1; n <= 17; ++n) {
      c.check_around(v, n);
    }
  }
  c.check_all_digits(std::numeric_limits<double>::max());
  c.check_all_digits(std::numeric_limits<double>::min());
  c.check_all_digits(std::numeric_limits<double>::denorm_min());
}

}  // namespace
}  // namespace aar
