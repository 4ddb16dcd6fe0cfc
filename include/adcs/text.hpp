// text.hpp — the two text helpers the data readers share (the coefficient table, the calculators' stdin).
// Locale-independent (std::from_chars); no allocation beyond the returned vector.
#pragma once
#include <string_view>
#include <vector>

namespace adcs {

/// The words of a line: split at blanks, tabs and carriage returns.
std::vector<std::string_view> split_blanks(std::string_view s);
/// The whole token as a decimal number (a leading '+' allowed; "nan" and "inf" parse: check finiteness
/// where it matters). False for an empty token, trailing junk or an out-of-range value.
bool parse_double(std::string_view tok, double& v);

}  // namespace adcs
