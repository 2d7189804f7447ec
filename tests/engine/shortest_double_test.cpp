// Tests of aar/shortest_double.hpp: to_chars_shortest writes exactly the bytes of libstdc++'s
// std::to_chars(first, last, double) (the plain, shortest round-trip overload), for random bit
// patterns, the values simulations produce, and the cases where a shortest-digit algorithm goes
// wrong first: powers of 2 and 10, the asymmetric intervals at powers of 2, subnormals, the ends of
// the range, neighbours of round decimals (rounding ties and interval ends), integers near 2^53
// and the switch between fixed and scientific notation.
#include "aar/shortest_double.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace aar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string ours(double v) {
  char buf[kShortestDoubleMaxChars + 8];
  std::memset(buf, '#', sizeof buf);
  char* const end = to_chars_shortest(buf, v);
  EXPECT_LE(static_cast<std::size_t>(end - buf), kShortestDoubleMaxChars);
  EXPECT_EQ(buf[kShortestDoubleMaxChars], '#') << "wrote past the room it may use";
  return std::string(buf, end);
}

std::string reference(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double from_bits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Compares one value; records the first few mismatches and counts them all.
class Checker {
 public:
  void check(double v) {
    ++count_;
    std::string a = ours(v);
    std::string b = reference(v);
    if (a != b) {
      if (mismatches_ < 10) {
        char bits[32];
        std::uint64_t u;
        std::memcpy(&u, &v, sizeof u);
        std::snprintf(bits, sizeof bits, "%016llx", static_cast<unsigned long long>(u));
        ADD_FAILURE() << "bits " << bits << ": std::to_chars '" << b << "', ours '" << a << "'";
      }
      ++mismatches_;
    }
  }
  // Also the neighbours and the negated values.
  void check_around(double v, int steps = 2) {
    double up = v;
    double down = v;
    check(v);
    check(-v);
    for (int i = 0; i < steps; ++i) {
      up = std::nextafter(up, kInf);
      down = std::nextafter(down, -kInf);
      check(up);
      check(down);
      check(-up);
      check(-down);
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

TEST(ShortestDouble, WritesTheKnownTextsOfSpecialAndTypicalValues) {
  // Literal expectations, so that the behaviour is pinned even apart from the library's.
  EXPECT_EQ(ours(0.0), "0");
  EXPECT_EQ(ours(-0.0), "-0");
  EXPECT_EQ(ours(kInf), "inf");
  EXPECT_EQ(ours(-kInf), "-inf");
  EXPECT_EQ(ours(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(ours(-std::numeric_limits<double>::quiet_NaN()), "-nan");
  EXPECT_EQ(ours(0.1), "0.1");
  EXPECT_EQ(ours(0.3), "0.3");
  EXPECT_EQ(ours(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(ours(1e23), "1e+23");
  EXPECT_EQ(ours(5e-324), "5e-324");
  EXPECT_EQ(ours(1.5e-7), "1.5e-07");
  EXPECT_EQ(ours(1e20), "1e+20");
  EXPECT_EQ(ours(1.2345678901234568e+20), "123456789012345683968");
  EXPECT_EQ(ours(1e21), "1e+21");
  EXPECT_EQ(ours(std::ldexp(1.0, 70)), "1180591620717411303424");  // every digit of the integer
  EXPECT_EQ(ours(0.001), "0.001");   // a tie between 0.001 and 1e-03: fixed
  EXPECT_EQ(ours(0.0001), "1e-04");  // scientific is shorter
  EXPECT_EQ(ours(0.00015), "0.00015");
  EXPECT_EQ(ours(12345.0), "12345");
  EXPECT_EQ(ours(100000.0), "1e+05");
  EXPECT_EQ(ours(-123.456), "-123.456");
  EXPECT_EQ(ours(9007199254740993.0), "9007199254740992");
  EXPECT_EQ(ours(1.7976931348623157e308), "1.7976931348623157e+308");
  EXPECT_EQ(ours(-2.2250738585072014e-308), "-2.2250738585072014e-308");
}

TEST(ShortestDouble, MatchesToCharsForRandomBitPatterns) {
  Checker c;
  std::mt19937_64 rng(20261213);
  for (int i = 0; i < 3000000; ++i) {
    c.check(from_bits(rng()));
  }
}

TEST(ShortestDouble, MatchesToCharsForValuesSimulationsProduce) {
  // Log-uniform magnitudes from 1e-9 to 1e7, both signs; and the same rounded to a few decimals
  // (short digit strings, where the multiple-of-10 candidate is taken).
  Checker c;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> log10_magnitude(-9.0, 7.0);
  std::uniform_int_distribution<int> decimals(0, 8);
  for (int i = 0; i < 1000000; ++i) {
    const double v = std::pow(10.0, log10_magnitude(rng));
    const double sign = (rng() & 1) ? 1.0 : -1.0;
    c.check(sign * v);
    const double scale = std::pow(10.0, decimals(rng));
    c.check(sign * std::round(v * scale) / scale);
  }
}

TEST(ShortestDouble, MatchesToCharsAtPowersOfTwoAndTen) {
  Checker c;
  for (int e = -1074; e <= 1023; ++e) {
    c.check_around(std::ldexp(1.0, e));  // at 2^e the interval below is half as wide (e > -1022)
    c.check_around(std::ldexp(1.5, e));
  }
  for (int e = -324; e <= 308; ++e) {
    const std::string text = "1e" + std::to_string(e);
    c.check_around(std::strtod(text.c_str(), nullptr), 3);
  }
}

TEST(ShortestDouble, MatchesToCharsForSubnormalsAndTheEndsOfTheRange) {
  Checker c;
  for (std::uint64_t m = 1; m < 100000; ++m) {  // the smallest subnormals, few digits
    c.check(from_bits(m));
  }
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200000; ++i) {  // random subnormals
    c.check(from_bits(rng() & ((std::uint64_t{1} << 52) - 1)));
  }
  c.check_around(std::numeric_limits<double>::min(), 50);  // the smallest normal
  c.check_around(std::numeric_limits<double>::denorm_min(), 0);
  c.check(std::nextafter(std::numeric_limits<double>::denorm_min(), kInf));
  c.check_around(std::numeric_limits<double>::max(), 0);
  for (int i = 0; i < 50; ++i) {
    c.check(from_bits(0x7fefffffffffffffull - static_cast<std::uint64_t>(i)));
  }
}

TEST(ShortestDouble, MatchesToCharsNextToRoundDecimals) {
  // Neighbours of short decimals: where the shortest text switches between the round decimal and
  // 16-17 digits, and where a value lies on an interval's end or halfway between two candidates.
  Checker c;
  const char* const texts[] = {"0.1",     "0.2",    "0.3",    "0.7",        "1.1",  "2.675",
                               "1e23",    "9.5e-5", "5e-324", "1e-320",     "0.02", "1.005",
                               "8.41e21", "5e-310", "4.35",   "123456.789", "0.5",  "2.5"};
  for (const char* t : texts) {
    c.check_around(std::strtod(t, nullptr), 20);
  }
  // d * 10^e for every short digit string d (1 to 3 digits) and every exponent.
  for (int d = 1; d < 1000; ++d) {
    for (int e = -326; e <= 306; e += 1) {
      const std::string text = std::to_string(d) + "e" + std::to_string(e);
      c.check_around(std::strtod(text.c_str(), nullptr), 1);
    }
  }
}

TEST(ShortestDouble, MatchesToCharsForIntegersAndTheFixedScientificSwitch) {
  Checker c;
  for (int i = 0; i <= 100000; ++i) {
    c.check(static_cast<double>(i));
  }
  std::mt19937_64 rng(53);
  for (int i = 0; i < 300000; ++i) {  // random integers up to 2^53, and up to 2^75
    c.check(static_cast<double>(rng() >> (11 + rng() % 53)));
    c.check(std::ldexp(static_cast<double>(rng() >> 11), static_cast<int>(rng() % 23)));
  }
  const double two53 = 9007199254740992.0;
  c.check_around(two53, 20);  // 9007199254740993 is not a double: its neighbours are
  c.check_around(2 * two53, 20);
  for (int p = 0; p <= 22; ++p) {  // 10^p - 1, 10^p, 10^p + 1 and multiples: fixed vs scientific
    const double t = std::pow(10.0, p);
    for (double m : {1.0, 1.5, 2.0, 9.0, 12.0, 12.5, 99.0, 123.0}) {
      c.check_around(m * t, 3);
      c.check_around(m / t, 3);
    }
  }
}

}  // namespace
}  // namespace aar
