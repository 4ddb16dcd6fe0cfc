// text.cpp — see text.hpp.
#include "adcs/text.hpp"

#include <charconv>

namespace adcs {

std::vector<std::string_view> split_blanks(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && blank(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !blank(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parse_double(std::string_view tok, double& v) {
  const char* first = tok.data();
  const char* last = tok.data() + tok.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no leading '+'
  if (first == last) return false;
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  return ec == std::errc() && ptr == last;
}

}  // namespace adcs
