// record/number_format: write_shortest() writes exactly what std::to_chars writes (the oracle:
// libstdc++'s Ryu-based shortest form) and the text reads back to the same double, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ftsim/record/number_format.hpp"

namespace {

std::string ours(double v) {
  char buf[ftsim::kShortestRoom];
  return std::string(buf, ftsim::write_shortest(buf, v));
}

std::string oracle(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// Same text as std::to_chars, and it reads back to v.
::testing::AssertionResult same(double v) {
  const std::string a = ours(v), b = oracle(v);
  if (a != b)
    return ::testing::AssertionFailure() << "write_shortest '" << a << "', to_chars '" << b << "'";
  if (a.size() > static_cast<std::size_t>(ftsim::kShortestMaxChars))
    return ::testing::AssertionFailure() << a << " is longer than kShortestMaxChars";
  double back = 0;
  const auto r = std::from_chars(a.data(), a.data() + a.size(), back);
  if (std::isnan(v)) return ::testing::AssertionSuccess();
  if (r.ec != std::errc() || std::bit_cast<std::uint64_t>(back) != std::bit_cast<std::uint64_t>(v))
    return ::testing::AssertionFailure() << a << " does not read back to the same double";
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(NumberFormat, SpecialAndBoundaryValuesAreWhatToCharsWrites) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double two53 = 9007199254740992.0;
  std::vector<double> v = {0.0,
                           -0.0,
                           inf,
                           -inf,
                           std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::epsilon(),
                           two53,
                           -two53,
                           std::nextafter(two53, 0.0),
                           std::nextafter(two53, inf),
                           1.0,
                           -1.0,
                           0.1,
                           0.2,
                           0.3,
                           1.0 / 3.0,
                           2.0 / 3.0,
                           123456789012345.6,
                           1e15,
                           1e16,
                           1e-5,
                           1e-4,
                           1e-3,
                           0.0001234,
                           0.00001234,
                           12300.0,
                           123000.0,
                           1230000.0,
                           5e-324,
                           1.7976931348623157e308,
                           2.2250738585072014e-308};
  for (int k = -330; k <= 310; ++k) {  // powers of ten and their neighbours, both signs
    const double p = std::pow(10.0, k);
    for (double x : {p, std::nextafter(p, 0.0), std::nextafter(p, inf), 1.5 * p, 9.999 * p})
      v.push_back(x), v.push_back(-x);
  }
  for (long k = 1; k < 100000; k += 7) v.push_back(static_cast<double>(k));  // integers
  for (double x : v) EXPECT_TRUE(same(x)) << x;
}

TEST(NumberFormat, MillionsOfRandomDoublesAreWhatToCharsWrites) {
  std::mt19937_64 rng(20261220);
  std::uniform_int_distribution<int> exponent(-70, 70);  // the values a trajectory holds
  std::uniform_int_distribution<int> digits(1, 17);
  int failures = 0;
  for (long i = 0; i < 3000000 && failures < 10; ++i) {
    double v = 0;
    switch (i % 3) {
      case 0:  // any bit pattern (NaN, inf, subnormals, huge and tiny)
        v = std::bit_cast<double>(rng());
        break;
      case 1:  // a random mantissa in the range of a trajectory's values
        v = std::ldexp(static_cast<double>(rng() >> 11), exponent(rng) - 53);
        if (rng() & 1) v = -v;
        break;
      default: {  // a short decimal (few digits): the fixed / scientific choice and its ties
        const int n = digits(rng);
        std::uint64_t m = rng() % 100000000000000000ull;
        for (int k = n; k < 17; ++k) m /= 10;
        v = static_cast<double>(m) * std::pow(10.0, exponent(rng) / 3);
        break;
      }
    }
    const auto r = same(v);
    if (!r) {
      ++failures;
      ADD_FAILURE() << std::bit_cast<std::uint64_t>(v) << ": " << r.message();
    }
  }
  EXPECT_EQ(failures, 0);
}
