#include "ftsim/record/number_format.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace ftsim {

namespace {

// The eight decimal digits of v < 1e8 (leading zeros included) at p, most significant first,
// computed in one 64-bit word: 2 x 4 digits in 32-bit lanes, 4 x 2 in 16-bit lanes, 8 x 1 in
// bytes (the multiply-shift quotients are exact in these ranges: y / 100 = (y * 10486) >> 20
// for y < 10^4, z / 10 = (z * 103) >> 10 for z < 100). Little-endian: the first digit is the
// lowest byte.
inline void put8(char* p, std::uint32_t v) {
  const std::uint64_t x1 = (v / 10000) | (static_cast<std::uint64_t>(v % 10000) << 32);
  const std::uint64_t q1 = ((x1 * 10486) >> 20) & 0x0000007F0000007Full;
  const std::uint64_t x2 = q1 | ((x1 - 100 * q1) << 16);
  const std::uint64_t q2 = ((x2 * 103) >> 10) & 0x000F000F000F000Full;
  const std::uint64_t x3 = q2 | ((x2 - 10 * q2) << 8);
  const std::uint64_t text = x3 + 0x3030303030303030ull;
  std::memcpy(p, &text, 8);
}

int digit_count(std::uint64_t v) {
  static constexpr std::uint64_t kPow10[] = {1ull,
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
                                             1000000000000000000ull};
  // floor(log10) from the bit length (1233 / 4096 ~ log10(2)), then one correction
  const int n = (64 - __builtin_clzll(v | 1)) * 1233 >> 12;
  return n + (v >= kPow10[n] ? 1 : 0);
}

}  // namespace

char* write_shortest(char* p, double v) {
  constexpr double kTwo53 = 9007199254740992.0;
  if (v == 0.0) {  // "0" or "-0", as std::to_chars
    *p = '-';
    p += std::signbit(v) ? 1 : 0;
    *p = '0';
    return p + 1;
  }
  if (!(std::abs(v) < kTwo53)) return std::to_chars(p, p + kShortestMaxChars, v).ptr;
  // v = significand * 10^exponent with the fewest significand digits that read back to v
  // (at most 17).
  const auto dec = fmt::detail::dragonbox::to_decimal(v);
  const std::uint64_t s = dec.significand;
  const int e = dec.exponent;
  *p = '-';
  p += std::signbit(v) ? 1 : 0;
  const int n = digit_count(s);
  // All 17 digit places (leading zeros) in t[0, 17); the significant ones from t + 17 - n.
  char t[48] = {};
  const std::uint64_t hi = s / 100000000ull;    // < 10^9
  const std::uint64_t top = hi / 100000000ull;  // < 10
  t[0] = static_cast<char>('0' + top);
  put8(t + 1, static_cast<std::uint32_t>(hi - top * 100000000ull));
  put8(t + 9, static_cast<std::uint32_t>(s - hi * 100000000ull));
  const char* digits = t + 17 - n;
  const int exp10 = e + n - 1;  // of the first digit
  const int abs_exp = exp10 < 0 ? -exp10 : exp10;
  // Lengths of the two forms (sign aside): d[.ddd]e+XX and the fixed one; fixed on a tie.
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (abs_exp >= 100 ? 3 : 2);
  const int fixed_len = exp10 >= 0 ? (e >= 0 ? n + e : n + 1) : 1 - exp10 + n;
  // (the copies below move fixed blocks of 16 or 17 characters: kShortestRoom)
  if (fixed_len <= sci_len) {
    if (exp10 < 0) {  // 0.000ddd (at most 4 zeros after the point: a longer run is shorter as
      std::memcpy(p, "0.00000", 8);  // scientific)
      std::memcpy(p + 1 - exp10, digits, 17);
      return p + fixed_len;
    }
    if (e >= 0) {  // ddd000: an integer below 2^53, so these digits are its exact value
      std::memcpy(p, digits, 17);
      std::memcpy(p + n, "00000000", 8);  // (e <= 5 here)
      return p + fixed_len;
    }
    const int whole = n + e;  // ddd.ddd, whole <= 16 digits before the point
    std::memcpy(p, digits, 16);
    p[whole] = '.';
    std::memcpy(p + whole + 1, digits + whole, 16);
    return p + fixed_len;
  }
  p[0] = digits[0];
  p[1] = '.';
  std::memcpy(p + 2, digits + 1, 16);
  char* q = p + (n > 1 ? n + 1 : 1);
  q[0] = 'e';
  q[1] = exp10 < 0 ? '-' : '+';
  q += 2;
  int a = abs_exp;
  if (a >= 100) {
    *q++ = static_cast<char>('0' + a / 100);
    a %= 100;
  }
  q[0] = static_cast<char>('0' + a / 10);
  q[1] = static_cast<char>('0' + a % 10);
  return q + 2;
}

}  // namespace ftsim
