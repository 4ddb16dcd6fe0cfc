// shortest_double.hpp — the shortest decimal text that reads back as a given double, written fast.
//
// The same characters as std::to_chars(first, last, x) without format or precision (C++17 [charconv.to.chars]):
// the fewest significant digits that round-trip, the closest to x among them (ties to even), in fixed or
// scientific style, whichever is shorter (fixed on a tie). The digits come from the Schubfach algorithm
// (R. Giulietti, "The Schubfach way to render doubles", 2020-2022), written here from the paper: three 64x128-bit
// products with a 126-bit power of ten, no loop, no big numbers at run time. The table of powers of ten is
// computed exactly (integers) at first use. tests/test_shortest_double.cpp compares it with std::to_chars
// character for character over millions of doubles; bench_format measures both.
#pragma once

namespace adcs {

/// Maximum characters write_shortest writes ("-2.2250738585072014e-308" is 24).
constexpr int shortest_double_max_chars = 24;

/// Writes the shortest round-trip text of x at out and returns one past its last character. Not null-terminated.
/// out must have room for shortest_double_max_chars: all of them may be written (the text is built in a scratch
/// buffer and copied with one fixed-size copy), unlike std::to_chars's [first, last). Infinities and NaNs are
/// written as std::to_chars writes them. The table's first use allocates (std::bad_alloc is possible once).
char* write_shortest(char* out, double x);

}  // namespace adcs
