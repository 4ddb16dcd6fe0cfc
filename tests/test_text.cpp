// test_text.cpp — the shared text helpers (text.hpp): splitting at blanks and whole-token numbers.
// Expected values are the literal tokens (closed form: the decimal text of each number).
#include <catch2/catch.hpp>
#include <cmath>

#include "adcs/text.hpp"

using namespace adcs;

TEST_CASE("lines split at blanks, tabs and carriage returns", "[text]") {
  const auto w = split_blanks("  g  1\t0 -29404.8 \r");
  REQUIRE(w.size() == 4);
  CHECK(w[0] == "g");
  CHECK(w[3] == "-29404.8");
  CHECK(split_blanks(" \t\r").empty());
}

TEST_CASE("a token parses only as a whole number", "[text]") {
  double v = 0;
  CHECK(parse_double("+5.7", v));
  CHECK(v == 5.7);
  CHECK(parse_double("-1e-3", v));
  CHECK(v == -1e-3);
  CHECK_FALSE(parse_double("5.7x", v));
  CHECK_FALSE(parse_double("", v));
  CHECK_FALSE(parse_double("+", v));
  CHECK_FALSE(parse_double("1e999", v));  // out of range
  CHECK(parse_double("nan", v));
  CHECK(std::isnan(v));
}
