#pragma once
// Doubles as text in the shortest form that reads back to the same double: exactly the
// characters std::to_chars(first, last, v) writes (fixed or scientific, whichever is shorter,
// fixed on a tie; "e-05" style exponents), but with the shortest digits found by the Dragonbox
// algorithm of {fmt} (fmt::detail::dragonbox::to_decimal, ~130 instructions fewer per value
// than libstdc++'s Ryu path) for the finite non-zero values below 2^53 in magnitude; every other
// value (0, -0, inf, nan, |v| >= 2^53, where the fixed form of an integer needs its exact digits)
// goes to std::to_chars itself. tests/unit/record/test_number_format.cpp compares the two on
// millions of values.
namespace ftsim {

/// The longest text write_shortest() writes ("-1.2345678901234567e-308").
inline constexpr int kShortestMaxChars = 24;
/// The room write_shortest() needs at `first`: it moves the digits in fixed blocks, so it may
/// write (and then leave as garbage) up to this many characters beyond `first`.
inline constexpr int kShortestRoom = 40;

/// Writes the shortest round-trip text of v at `first` (room for kShortestRoom characters) and
/// returns the end of the text (at most kShortestMaxChars after `first`).
char* write_shortest(char* first, double v);

}  // namespace ftsim
