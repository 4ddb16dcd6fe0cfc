// test_modes.cpp — the flight software's mode manager (modes.hpp). Tag: [modes].
//
// Scripted inputs (the readings' summary) drive the state machine; the expected modes and times follow from
// the rules of modes.hpp by hand:
// 1. DETUMBLE ends when |w| stays below the exit rate for `dwell`, not before, and not on a dip shorter than it.
// 2. Hysteresis: between the exit and the enter rates nothing changes; above the enter rate for `dwell`, back to
//    DETUMBLE.
// 3. The Sun: a valid Sun vector for `confirm` -> SUN_POINTING; no light for `confirm` -> ECLIPSE; light without a
//    Sun vector for 10 confirm -> SUN_SEARCH; and the least time in a mode (min_dwell) is kept.
// 4. Every transition is recorded with its time, the modes and a reason; bad parameters are refused by key path.
#include <catch2/catch.hpp>

#include "adcs/error.hpp"
#include "adcs/modes.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
using units::deg;
ModeParams params() {
  ModeParams p;
  p.enabled = true;
  p.initial = Mode::detumble;
  p.detumble_exit_rate = 0.5 * deg;
  p.detumble_enter_rate = 2 * deg;
  p.dwell = 60;
  p.confirm = 1;
  p.min_dwell = 10;
  return p;
}
/// Runs the manager at 10 Hz from t0 to t1 with constant inputs; returns the mode at t1.
Mode drive(ModeManager& m, double t0, double t1, double rate, bool valid, bool light) {
  Mode out = m.mode();
  for (long k = std::lround(t0 * 10); k <= std::lround(t1 * 10); ++k) out = m.update({k / 10.0, rate, valid, light});
  return out;
}
}  // namespace

TEST_CASE("DETUMBLE ends after |w| stays below the exit rate for the dwell time", "[modes]") {
  ModeManager m(params());
  CHECK(drive(m, 0, 100, 3 * deg, false, true) == Mode::detumble);
  CHECK(drive(m, 100.1, 130, 0.4 * deg, false, true) == Mode::detumble);  // 30 s below: not yet
  CHECK(drive(m, 130.1, 131, 0.6 * deg, false, true) == Mode::detumble);  // a blip above: the count restarts
  CHECK(drive(m, 131.1, 191.0, 0.4 * deg, false, true) == Mode::detumble);  // 59.9 s below
  CHECK(drive(m, 191.1, 191.2, 0.4 * deg, false, true) == Mode::sun_search);  // 60 s: light, no Sun vector
  REQUIRE(m.transitions().size() == 1);
  CHECK(m.transitions()[0].t == Approx(191.1));
  CHECK(m.transitions()[0].from == Mode::detumble);
  CHECK(m.transitions()[0].to == Mode::sun_search);
  CHECK(m.transitions()[0].why.find("for 60 s") != std::string::npos);
}

TEST_CASE("the rate thresholds have hysteresis and the Sun conditions their persistence", "[modes]") {
  ModeParams p = params();
  p.initial = Mode::sun_pointing;
  ModeManager m(p);
  CHECK(drive(m, 0, 300, 1.5 * deg, true, true) == Mode::sun_pointing);  // between the thresholds: stays
  // no light: ECLIPSE after confirm (1 s)
  CHECK(drive(m, 300.1, 300.9, 0.01 * deg, false, false) == Mode::sun_pointing);
  CHECK(drive(m, 301.0, 301.2, 0.01 * deg, false, false) == Mode::eclipse);
  const double t_ecl = m.transitions().back().t;
  CHECK(t_ecl == Approx(301.1));
  // the Sun back at once: the least time in ECLIPSE (10 s) is kept, then SUN_POINTING
  CHECK(drive(m, 301.3, 311.0, 0.01 * deg, true, true) == Mode::eclipse);
  CHECK(drive(m, 311.1, 311.2, 0.01 * deg, true, true) == Mode::sun_pointing);
  // light without a Sun vector for 10 s: SUN_SEARCH
  CHECK(drive(m, 330, 339.9, 0.01 * deg, false, true) == Mode::sun_pointing);
  CHECK(drive(m, 340.0, 340.1, 0.01 * deg, false, true) == Mode::sun_search);
  // a fast tumble for the dwell time: DETUMBLE
  CHECK(drive(m, 400, 459.9, 3 * deg, true, true) == Mode::sun_pointing);  // (the Sun came back first)
  CHECK(drive(m, 460, 520, 3 * deg, true, true) == Mode::detumble);
  for (const auto& tr : m.transitions()) CHECK(!tr.why.empty());
}

TEST_CASE("bad mode parameters are refused with the key path", "[modes]") {
  ModeParams p = params();
  p.detumble_enter_rate = 0.4 * deg;
  CHECK_THROWS_WITH(ModeManager(p), Catch::Contains("modes.detumble_enter_rate_deg_s"));
  p = params();
  p.search_axis = Vec3(1, 0, 0);
  CHECK_THROWS_WITH(ModeManager(p), Catch::Contains("modes.search_axis"));
  CHECK_THROWS_WITH(mode_from_string("safe"), Catch::Contains("\"detumble\", \"sun_search\", \"sun_pointing\", \"eclipse\""));
  CHECK(std::string(to_string(Mode::eclipse)) == "ECLIPSE");
}
