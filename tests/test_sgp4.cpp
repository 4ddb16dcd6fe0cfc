// test_sgp4.cpp — SGP4/SDP4 against the official verification set, purity of the propagator, fit_tle, and the
// `sunsim sgp4` / `sunsim tle` calculators. Tags: [sgp4] (and [cli] for the command-line cases).
//
// Summary:
//   1. Every case of SGP4-VER.TLE [2] at every time of tcppver.out [2]: each position component within 2e-7 km
//      and each velocity component within 2e-7 km/s (the tolerance the reference Python package [P] applies to
//      this file). Measured with this port over the whole file (all 667 data lines but the 33334 artefact):
//      max |dr_component| = 1.15e-7 km (case 20413 at 1844335 min, 3.5 years from epoch; below 3e-8 km in every
//      other case), max |dv_component| = 5.0e-10 km/s; as vector norms, max |dr| = 1.17e-7 km, max |dv| = 8.5e-10
//      km/s (the test prints all four).
//   2. Errors: tcppver.out prints no error markers; a case whose propagation fails simply stops. The test runs
//      each case's schedule the way the reference driver does (start, stop, step of line 2 after column 69; t = 0
//      first; the stop time appended when the steps miss it), requires the file's times to be those, requires no
//      error at any printed time, and, where the file stops early, the SGP4 error at the next time of the
//      schedule. The codes in file order must be [1, 1, 6, 6, 4, 3, 6] (22312, 28350, 28872, 29141, 33333,
//      33334, 20413), the list [P] expects. Case 33334 fails at t = 0 (code 3, its initialisation): the file's
//      line for it is a copy of the previous case's last line with t set to 0, which [P] also skips.
//   3. The verification file matches operation mode 'i' ("improved"): [P]'s legacy test of this file builds its
//      satellites with io.twoline2rv(line1, line2, wgs72), whose default is opsmode='i', and its sgp4init test
//      passes 'i' explicitly. This port is 'i' only.
//   3b. The version before its sines were carried (a612fba's states at 5 times of every case, stored): within
//      1e-13 relative, the same errors; an FNV-1a anchor of 6 633 states' bits.
//   4. Purity: at_minutes gives bit-identical results whatever the order of calls (forward, backward, random,
//      repeated), for near-Earth, 12 h resonant and 24 h resonant cases, and from several threads at once.
//   5. fit_tle: the state of configs/case4000.json (two-body, WGS84 mu) fitted for bstar = 0 and 1e-4 to
//      |dr| < 1 mm, |dv| < 1e-6 m/s at the TLE epoch; a deep-space (GEO) and an eccentric (Molniya-like) state
//      too; the formatted-and-reparsed TLE lands 7.8 m / 0.008 m/s from the case4000 target (1.8 m LEO e = 0,
//      18.9 m GEO, 12.6 m Molniya): the digits of the text, measured and printed by the test.
//   6. CLI: `sunsim sgp4 --tle FILE` for a near-Earth (00005) and a deep-space (09880 Molniya) case against
//      tcppver.out, the ERROR line and exit 5 of a decaying case (28872 at 55 min), exit 3 with the column for a
//      bad checksum, exit 4 naming the line of a malformed stdin line; `sunsim tle --config`.
// Sources:
//   [2] Vallado, Crawford, Hujsak & Kelso (2006), AIAA 2006-6753: SGP4-VER.TLE, tcppver.out (tests/data/sgp4,
//       provenance in tests/data/README.md).
//   [P] python-sgp4 (B. Rhodes), sgp4/tests.py: `error = 2e-7`, `expected_errors = [1,1,6,6,4,3,6]`, the
//       "(Use previous data line)" handling of 33334, sgp4init(wgs72, 'i', ...); sgp4/io.py: twoline2rv(...,
//       opsmode='i').
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tle_util.hpp"
#include "adcs/config.hpp"
#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/sgp4.hpp"
#include "adcs/tle.hpp"
#include "adcs/units.hpp"
#include "cli_util.hpp"

using namespace adcs;

namespace {

const std::string data_dir = std::string(SUNSIM_SOURCE_DIR) + "/tests/data/sgp4/";

using tleutil::checksum_of;
using tleutil::fix_checksum;

struct VerCase {
  std::string l1, l2;
  double start = 0, stop = 0, step = 0;
};

std::vector<VerCase> read_cases() {
  std::ifstream in(data_dir + "SGP4-VER.TLE");
  REQUIRE(in);
  std::vector<VerCase> out;
  std::string line, l1;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("1 ", 0) == 0) l1 = line.substr(0, 69);
    if (line.rfind("2 ", 0) == 0) {
      VerCase c;
      c.l1 = fix_checksum(l1);
      c.l2 = fix_checksum(line.substr(0, 69));
      std::istringstream rest(line.substr(69));
      rest >> c.start >> c.stop >> c.step;
      REQUIRE(rest);
      out.push_back(c);
    }
  }
  return out;
}

struct RefLine {
  double t;
  double rv[6];
};
struct RefBlock {
  int catalog;
  std::vector<RefLine> lines;
};

std::vector<RefBlock> read_reference() {
  std::ifstream in(data_dir + "tcppver.out");
  REQUIRE(in);
  std::vector<RefBlock> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("xx") != std::string::npos) {
      out.push_back({std::stoi(line), {}});
      continue;
    }
    std::istringstream s(line);
    RefLine r{};
    if (!(s >> r.t)) continue;
    for (double& x : r.rv) s >> x;
    REQUIRE(s);
    REQUIRE(!out.empty());
    out.back().lines.push_back(r);
  }
  return out;
}

// The reference driver's schedule: 0 first, then start, start + step, ... <= stop (skipping a second 0), then
// stop itself if the steps missed it by more than 1e-6 min [P].
std::vector<double> schedule(const VerCase& c) {
  std::vector<double> ts{0.0};
  double t = c.start;
  while (t <= c.stop) {
    if (!(t == 0.0 && c.start == 0.0)) ts.push_back(t);
    t += c.step;
  }
  if (t - c.stop < c.step - 1e-6) ts.push_back(c.stop);
  return ts;
}

}  // namespace

TEST_CASE("SGP4/SDP4 reproduce tcppver.out within 2e-7 km and 2e-7 km/s", "[sgp4]") {
  const std::vector<VerCase> cases = read_cases();
  const std::vector<RefBlock> ref = read_reference();
  REQUIRE(cases.size() == 33);
  REQUIRE(ref.size() == cases.size());
  // Tolerance 2e-7 km, 2e-7 km/s per component: [P]'s `error = 2e-7` against this file (it prints 8 decimals
  // of km and 9 of km/s, so the printing alone accounts for 5e-9 and 5e-10).
  const double tol = 2e-7;
  double max_dr = 0.0, max_dv = 0.0, max_dr_norm = 0.0, max_dv_norm = 0.0;
  int lines = 0;
  std::vector<int> errors;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const VerCase& c = cases[k];
    const RefBlock& b = ref[k];
    const Tle tle = parse_tle(c.l1, c.l2);
    REQUIRE(b.catalog == tle.catalog_number);
    const Sgp4 sat(tle);
    const std::vector<double> ts = schedule(c);
    REQUIRE(b.lines.size() <= ts.size());
    INFO("case " << tle.catalog_number);
    if (sat.init_error() != 0) {
      // 33334: fails at t = 0; the file's line is the previous data line (summary 2).
      CHECK(tle.catalog_number == 33334);
      CHECK(sat.at_minutes(0.0).error == sat.init_error());
      CHECK(b.lines.size() == 1);
      errors.push_back(sat.init_error());
      continue;
    }
    for (std::size_t i = 0; i < b.lines.size(); ++i) {
      const RefLine& r = b.lines[i];
      CHECK(std::abs(r.t - ts[i]) <= 5e-9);  // the file prints 8 decimals of the driver's time
      const Sgp4State s = sat.at_minutes(ts[i]);
      INFO("tsince " << ts[i] << " min");
      REQUIRE(s.error == 0);
      const Vec3 dr_v = s.r_i / 1000.0 - Vec3(r.rv[0], r.rv[1], r.rv[2]);
      const Vec3 dv_v = s.v_i / 1000.0 - Vec3(r.rv[3], r.rv[4], r.rv[5]);
      max_dr_norm = std::max(max_dr_norm, dr_v.norm());
      max_dv_norm = std::max(max_dv_norm, dv_v.norm());
      for (int j = 0; j < 3; ++j) {
        const double dr = std::abs(s.r_i[j] / 1000.0 - r.rv[j]);
        const double dv = std::abs(s.v_i[j] / 1000.0 - r.rv[3 + j]);
        max_dr = std::max(max_dr, dr);
        max_dv = std::max(max_dv, dv);
        CHECK(dr <= tol);
        CHECK(dv <= tol);
      }
      ++lines;
    }
    if (b.lines.size() < ts.size()) {  // the file stops early: an error at the next time
      const Sgp4State s = sat.at_minutes(ts[b.lines.size()]);
      INFO("next time " << ts[b.lines.size()] << " min");
      CHECK(s.error != 0);
      errors.push_back(s.error);
    }
  }
  CHECK(lines == 667 - 1);  // every data line of the file but the 33334 artefact
  CHECK(errors == std::vector<int>{1, 1, 6, 6, 4, 3, 6});
  std::printf("sgp4 verification: %d lines, max |dr| component %.3g km, max |dv| component %.3g km/s; "
              "max |dr| %.3g km, max |dv| %.3g km/s\n", lines, max_dr, max_dv, max_dr_norm, max_dv_norm);
}

TEST_CASE("at_minutes is pure: the same bits whatever the order of calls, from several threads", "[sgp4]") {
  // 5 (near Earth), 8195 (Molniya, 12 h resonance), 24208 (GEO, 24 h resonance), 20413 (deep, not resonant).
  std::vector<VerCase> picked;
  for (const VerCase& c : read_cases()) {
    const int cat = std::stoi(c.l1.substr(2, 5));
    if (cat == 5 || cat == 8195 || cat == 24208 || cat == 20413) picked.push_back(c);
  }
  REQUIRE(picked.size() >= 4);
  std::vector<double> ts;
  for (int k = -20; k <= 40; ++k) ts.push_back(k * 97.3);
  for (const VerCase& c : picked) {
    const Sgp4 sat(parse_tle(c.l1, c.l2));
    std::vector<Sgp4State> fwd;
    for (double t : ts) fwd.push_back(sat.at_minutes(t));
    std::vector<std::size_t> order(ts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::mt19937 rng(42);
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t i : order) {
      const Sgp4State s = sat.at_minutes(ts[i]);
      CHECK(s.error == fwd[i].error);
      CHECK((s.r_i.array() == fwd[i].r_i.array()).all());
      CHECK((s.v_i.array() == fwd[i].v_i.array()).all());
    }
    // Several threads on one shared object and on copies.
    std::vector<std::thread> pool;
    std::vector<int> mismatches(4, 0);
    for (int w = 0; w < 4; ++w) {
      pool.emplace_back([&, w]() {
        const Sgp4 copy = sat;
        const Sgp4& use = (w % 2) ? copy : sat;
        for (std::size_t i = ts.size(); i-- > 0;) {
          const Sgp4State s = use.at_minutes(ts[i]);
          if (!((s.r_i.array() == fwd[i].r_i.array()).all() && (s.v_i.array() == fwd[i].v_i.array()).all()))
            ++mismatches[static_cast<std::size_t>(w)];
        }
      });
    }
    for (auto& th : pool) th.join();
    CHECK(mismatches == std::vector<int>(4, 0));
    // at(s) is at_minutes(s / 60).
    const Sgp4State a = sat.at(600.0), b = sat.at_minutes(10.0);
    CHECK((a.r_i.array() == b.r_i.array()).all());
  }
}

TEST_CASE("at_many_minutes gives the bits of at_minutes and its errors", "[sgp4]") {
  // The batched form (the environment's blocks: the instants' phases side by side) against one instant at a time:
  // every case of SGP4-VER.TLE (near Earth, deep space, resonant, decaying) at its verification times and past
  // them into its errors, in batches of 1 to 40 (above 16 they split), the error codes and every bit of r and v.
  long differ = 0, n = 0, errors = 0;
  for (const VerCase& c : read_cases()) {
    const Sgp4 sat(parse_tle(c.l1, c.l2));
    std::vector<double> ts = schedule(c);
    for (int k = 0; k < 40; ++k) ts.push_back(c.stop + (k + 1) * std::abs(c.step) * 3.7);  // on into failures
    for (const std::size_t batch : {std::size_t{1}, std::size_t{5}, std::size_t{16}, std::size_t{40}}) {
      std::vector<Sgp4State> out(ts.size());
      for (std::size_t i0 = 0; i0 < ts.size(); i0 += batch)
        sat.at_many_minutes(ts.data() + i0, std::min(batch, ts.size() - i0), out.data() + i0);
      for (std::size_t i = 0; i < ts.size(); ++i, ++n) {
        const Sgp4State one = sat.at_minutes(ts[i]);
        if (one.error) ++errors;
        if (one.error != out[i].error || std::memcmp(one.r_i.data(), out[i].r_i.data(), 3 * sizeof(double)) ||
            std::memcmp(one.v_i.data(), out[i].v_i.data(), 3 * sizeof(double)))
          ++differ;
      }
    }
  }
  INFO(differ << " of " << n << " instants differ; " << errors << " of them errors");
  CHECK(differ == 0);
  CHECK(errors > 0);  // the failures were exercised
}

TEST_CASE("at_many_minutes in SIMD lanes gives the bits of at_minutes", "[sgp4]") {
  // The lanes (AVX-512F: 8, AVX2 + FMA: 4, whichever this CPU runs) against one instant at a time, bit for bit:
  // every case of SGP4-VER.TLE, 0.1-s samples as a run's environment asks for them, in 400 windows of 32 (two
  // groups of 16) spread over the case's verification span and beyond (its failures), so that the groups that
  // stay on the lanes' common path are exercised (counted: most near-Earth ones) and those that leave it fall
  // back. Tolerance none: the lanes do each instant's operations.
  std::vector<int> lanes_here = {0};
  if (Sgp4::lanes_chosen() >= 4) lanes_here.push_back(4);
  if (Sgp4::lanes_chosen() == 8) lanes_here.push_back(8);
  if (lanes_here.size() == 1) WARN("this CPU has no AVX2 + FMA: the SGP4 lanes are not tested here");
  const std::vector<VerCase> cases = read_cases();
  for (const int lanes : lanes_here) {
    long differ = 0, n = 0, groups = 0, in_lanes = 0, near_earth_groups = 0;
    for (const VerCase& c : cases) {
      const Sgp4 sat(parse_tle(c.l1, c.l2));
      const double span = (c.stop - c.start) * 1.2;
      for (int w = 0; w < 400; ++w) {
        std::vector<double> ts(32);
        const double t0 = c.start + span * w / 400.0;
        for (int i = 0; i < 32; ++i) ts[i] = t0 + i / 600.0;
        std::vector<Sgp4State> out(ts.size());
        in_lanes += static_cast<long>(sat.at_many_minutes(ts.data(), ts.size(), out.data(), lanes));
        groups += 2;
        if (!sat.deep_space()) near_earth_groups += 2;
        for (std::size_t i = 0; i < ts.size(); ++i, ++n) {
          const Sgp4State one = sat.at_minutes(ts[i]);
          if (one.error != out[i].error || std::memcmp(one.r_i.data(), out[i].r_i.data(), 3 * sizeof(double)) ||
              std::memcmp(one.v_i.data(), out[i].v_i.data(), 3 * sizeof(double)))
            ++differ;
        }
      }
    }
    INFO("lanes " << lanes << ": " << differ << " of " << n << " instants differ; " << in_lanes << " of " << groups
                  << " groups in lanes (" << near_earth_groups << " near Earth)");
    CHECK(differ == 0);
    if (lanes == 0) CHECK(in_lanes == 0);
    if (lanes > 0) CHECK(in_lanes > near_earth_groups / 2);
  }
  const double t[16] = {};
  Sgp4State out[16];
  const Sgp4 sat(parse_tle(cases[0].l1, cases[0].l2));
  CHECK_THROWS_WITH(sat.at_many_minutes(t, 16, out, 3),
                    Catch::Matchers::Contains("lanes 3 is not allowed; allowed: -1 (automatic), 0, 4, 8"));
}

TEST_CASE("at_minutes keeps its bits (a regression anchor)", "[sgp4]") {
  // A regression anchor: the batched test above compares the code with itself, and the verification test's
  // 2e-7 km could not see a change in the last bits. FNV-1a 64 of the error code and every bit of r and v,
  // every case of SGP4-VER.TLE at -1490 to 5960 min in steps of 37.25 (6 633 states, 760 of them errors). The
  // value of the commit that took the angles' sines from a table and a turn (detail::sincos_by_table; xmdf's
  // near-Earth, argpp's, u's and xnode's for deep space too:
  // re-based then, by design; the test below holds it to a612fba's states); before it 0x01986f932dac410d (the
  // Kepler, short-period and secular sines carried), and until then fc2efc2's one-piece propagator's,
  // 0x4526322d78dec2c8, which the phases (propagate_many) kept.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto mix = [&h](const void* p, std::size_t k) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < k; ++i) {
      h ^= b[i];
      h *= 0x100000001b3ULL;
    }
  };
  long n = 0, errors = 0;
  for (const VerCase& c : read_cases()) {
    const Sgp4 sat(parse_tle(c.l1, c.l2));
    for (int k = -40; k <= 160; ++k) {
      const Sgp4State s = sat.at_minutes(k * 37.25);
      mix(&s.error, sizeof s.error);
      mix(s.r_i.data(), 3 * sizeof(double));
      mix(s.v_i.data(), 3 * sizeof(double));
      ++n;
      errors += s.error != 0;
    }
  }
  CHECK(n == 6633);
  CHECK(errors == 760);
  CHECK(h == 0x13fa69f19c65f7a4ULL);
}

TEST_CASE("SGP4 within 1e-13 of the version before its sines were carried", "[sgp4]") {
  // The Kepler iteration's sine and cosine turned by its steps, su's and the inclination's by their short-period
  // corrections, sin(mm) by the drag term, pow(am, 1.5) as am sqrt(am), and near-Earth the constant sin, cos of
  // inclo and pow(xke / no, 2/3) once; then the sines of xmdf, argpp, u and xnode by table and turn
  // (detail::sincos_by_table) (src/sgp4.cpp): against a612fba's states (tests/data/sgp4/before_a612fba.txt, 17
  // digits from its `sunsim sgp4`), every element set of SGP4-VER.TLE at 5 of its times, deep space and
  // resonances included. Bound 1e-13 of |r| and of |v| per state (measured 3.5e-14 and 1.8e-14 over 2 231
  // states of the verification set when written, the table's step against the version before it 4.0e-14 and
  // 1.9e-14; here 1.1e-14 and 7.3e-15; 17 digits read back carry 1e-16); the same errors.
  const std::vector<VerCase> cases = read_cases();
  std::ifstream in(data_dir + "before_a612fba.txt");
  REQUIRE(in);
  std::string line;
  double worst_r = 0, worst_v = 0;
  long states = 0, errors = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::size_t k;
    double t;
    std::string x;
    row >> k >> t >> x;
    REQUIRE(k < cases.size());
    const Sgp4State s = Sgp4(parse_tle(cases[k].l1, cases[k].l2)).at_minutes(t);
    if (x == "ERROR") {
      int code;
      row >> code;
      CHECK(s.error == code);
      ++errors;
      continue;
    }
    double r[3], v[3];
    r[0] = std::stod(x);
    row >> r[1] >> r[2] >> v[0] >> v[1] >> v[2];
    REQUIRE(row);
    REQUIRE(s.error == 0);
    const Vec3 rb(r[0], r[1], r[2]), vb(v[0], v[1], v[2]);
    worst_r = std::max(worst_r, (s.r_i / units::km - rb).norm() / rb.norm());
    worst_v = std::max(worst_v, (s.v_i / units::km - vb).norm() / vb.norm());
    ++states;
  }
  INFO(states << " states, " << errors << " errors; r " << worst_r << ", v " << worst_v << " relative");
  CHECK(states + errors == 165);
  CHECK(errors == 14);
  CHECK(worst_r <= 1e-13);
  CHECK(worst_v <= 1e-13);
}

TEST_CASE("error messages, one line each", "[sgp4]") {
  CHECK(std::string(sgp4_error_message(6)) == "satellite has decayed (radius below 1 Earth radius)");
  for (int k = 0; k <= 6; ++k) {
    const std::string m = sgp4_error_message(k);
    CHECK(!m.empty());
    CHECK(m.find('\n') == std::string::npos);
  }
}

namespace {

struct FitReport {
  double dr0, dv0;      // fitted TLE (unrounded doubles) at its epoch vs the target carried to it, m, m/s
  double dr_at, dv_at;  // the same TLE at the target's own instant vs the target itself
  double dr_fmt, dv_fmt;  // formatted and re-parsed TLE, at the target's instant
  std::array<std::string, 2> lines;
};

FitReport check_fit(const Vec3& r, const Vec3& v, const JulianDate& epoch, double bstar) {
  const Tle t = fit_tle(r, v, epoch, bstar, 99001, "FIT TEST", "22001A");
  FitReport f{};
  // The TLE epoch is on the 1e-8 day grid, at most 0.432 ms from the target's.
  const double shift_s = ((epoch.day - t.epoch_utc.day) + (epoch.frac - t.epoch_utc.frac)) * 86400.0;
  CHECK(std::abs(shift_s) <= 0.000432 + 1e-9);
  const Sgp4 sat(t);
  const Sgp4State s = sat.at(shift_s);
  REQUIRE(s.error == 0);
  f.dr_at = (s.r_i - r).norm();
  f.dv_at = (s.v_i - v).norm();
  // At the epoch itself, against the two-body carry (what the fit iterates on).
  // The carry fit_tle uses, written out again: two-body + J2 (WGS-72: mu 3.986008e14, R 6378135 m, J2 0.001082616).
  const double rn = r.norm(), z2 = (r.z() / rn) * (r.z() / rn), k2 = 1.5 * 0.001082616 * std::pow(6378135.0 / rn, 2);
  const Vec3 a = -3.986008e14 / std::pow(rn, 3) *
                 Vec3(r.x() * (1 + k2 * (1 - 5 * z2)), r.y() * (1 + k2 * (1 - 5 * z2)), r.z() * (1 + k2 * (3 - 5 * z2)));
  const double dt = -shift_s;
  const Sgp4State s0 = sat.at(0.0);
  f.dr0 = (s0.r_i - (r + v * dt + 0.5 * a * dt * dt)).norm();
  f.dv0 = (s0.v_i - (v + a * dt)).norm();
  f.lines = format_tle(t);
  const Tle u = parse_tle(f.lines[0], f.lines[1]);
  CHECK(u.epoch_utc.day == t.epoch_utc.day);
  CHECK(u.epoch_utc.frac == t.epoch_utc.frac);
  CHECK(u.bstar == Approx(bstar).margin(1e-12));
  const Sgp4State sf = Sgp4(u).at(shift_s);
  REQUIRE(sf.error == 0);
  f.dr_fmt = (sf.r_i - r).norm();
  f.dv_fmt = (sf.v_i - v).norm();
  return f;
}

}  // namespace

TEST_CASE("fit_tle reproduces an osculating state: case4000, GEO, Molniya", "[sgp4]") {
  // Tolerances: the fit's own criterion (|dr| < 1 mm, |dv| < 1e-6 m/s at the TLE epoch); at the target's
  // instant (up to 0.432 ms away) the carry adds < 1e-6 m and 1e-6 m/s. The formatted TLE: its text keeps 4
  // decimals of degree (1.7e-6 rad, 12 m at 7000 km), 7 of eccentricity, 8 of rev/day: bounds 30 m, 0.05 m/s
  // near Earth and 100 m, 0.02 m/s at GEO radius (measured values printed below).
  const RunConfig cfg = load_run_config(std::string(SUNSIM_SOURCE_DIR) + "/configs/case4000.json", {},
                                        std::string(SUNSIM_SOURCE_DIR) + "/data");
  const Scenario& sc = cfg.scenario;
  const OrbitState o = TwoBodyOrbit(sc.orbit).at(0.0);
  const JulianDate epoch = utc_to_jd(sc.epoch_utc);
  for (double bstar : {0.0, 1e-4}) {
    const FitReport f = check_fit(o.r_i, o.v_i, epoch, bstar);
    CHECK(f.dr0 < 1e-3);
    CHECK(f.dv0 < 1e-6);
    CHECK(f.dr_at < 1e-3 + 1e-6);
    CHECK(f.dv_at < 1e-6 + 1e-6);
    CHECK(f.dr_fmt < 30.0);
    CHECK(f.dv_fmt < 0.05);
    std::printf("fit_tle case4000 bstar %g: |dr| %.3g m |dv| %.3g m/s at epoch; formatted TLE |dr| %.3g m "
                "|dv| %.3g m/s\n%s\n%s\n",
                bstar, f.dr0, f.dv0, f.dr_fmt, f.dv_fmt, f.lines[0].c_str(), f.lines[1].c_str());
  }
  // GEO (deep space, 24 h resonance, i = 0.05 deg) and a Molniya-like 12 h orbit (deep space, resonant).
  struct Other {
    const char* what;
    KeplerElements el;
    double dr_fmt, dv_fmt;
  };
  const double deg = units::deg;
  const std::vector<Other> others = {
      {"GEO", KeplerElements{42164e3, 0.0002, 0.05 * deg, 80 * deg, 30 * deg, 200 * deg, AnomalyKind::mean}, 100.0, 0.02},
      {"Molniya", KeplerElements{26560e3, 0.72, 63.4 * deg, 280 * deg, 270 * deg, 20 * deg, AnomalyKind::mean}, 200.0, 0.1},
      {"LEO e=0", KeplerElements{6900e3, 0.0, 51.6 * deg, 10 * deg, 0.0, 45 * deg, AnomalyKind::mean}, 30.0, 0.05},
  };
  for (const Other& c : others) {
    const OrbitState s = TwoBodyOrbit(c.el).at(0.0);
    const FitReport f = check_fit(s.r_i, s.v_i, epoch, 1e-4);
    INFO(c.what);
    CHECK(f.dr0 < 1e-3);
    CHECK(f.dv0 < 1e-6);
    CHECK(f.dr_fmt < c.dr_fmt);
    CHECK(f.dv_fmt < c.dv_fmt);
    std::printf("fit_tle %s: |dr| %.3g m |dv| %.3g m/s at epoch; formatted TLE |dr| %.3g m |dv| %.3g m/s\n",
                c.what, f.dr0, f.dv0, f.dr_fmt, f.dv_fmt);
  }
  CHECK_THROWS_AS(fit_tle(Vec3(7e6, 0, 0), Vec3(0, 20e3, 0), epoch, 0.0, 1), ConfigError);  // hyperbolic
  CHECK_THROWS_AS(fit_tle(o.r_i, o.v_i, epoch, 0.0, 100000), ConfigError);
}

#ifdef SUNSIM_BINARY
TEST_CASE("sunsim sgp4 matches tcppver.out and handles errors, a bad TLE and bad stdin", "[sgp4][cli]") {
  using testutil::run_sunsim;
  const std::vector<VerCase> cases = read_cases();
  const std::vector<RefBlock> ref = read_reference();
  const std::string dir = testutil::make_temp_dir();
  REQUIRE(!dir.empty());
  auto write_tle = [&](const VerCase& c, const std::string& file) {
    std::ofstream(dir + "/" + file) << "TEST " << file << "\n" << c.l1 << "\n" << c.l2 << "\n";
    return dir + "/" + file;
  };
  // Near Earth (00005) and deep space (09880, 12 h resonant Molniya): every time of the file.
  for (int cat : {5, 9880}) {
    std::size_t k = 0;
    while (std::stoi(cases[k].l1.substr(2, 5)) != cat) ++k;
    const std::string path = write_tle(cases[k], std::to_string(cat) + ".tle");
    std::string in = "# times of tcppver.out\n\n";
    for (const RefLine& r : ref[k].lines) in += std::to_string(r.t) + "\n";
    const testutil::CommandResult res = run_sunsim("sgp4 --tle " + path, in);
    INFO("case " << cat << "\n" << res.err);
    REQUIRE(res.status == 0);
    std::istringstream out(res.out);
    std::size_t n = 0;
    std::string line;
    while (std::getline(out, line)) {
      REQUIRE(n < ref[k].lines.size());
      std::istringstream ls(line);
      double t = 0, v[6] = {};
      ls >> t;
      for (double& x : v) ls >> x;
      REQUIRE(ls);
      std::string extra;
      CHECK(!(ls >> extra));  // exactly 7 columns
      CHECK(std::abs(t - ref[k].lines[n].t) <= 5e-7);  // std::to_string's 6 decimals
      for (int j = 0; j < 6; ++j) CHECK(std::abs(v[j] - ref[k].lines[n].rv[j]) <= 2e-7);  // as summary 1
      ++n;
    }
    CHECK(n == ref[k].lines.size());
  }
  // 28872 decays at 55 min: the ERROR line, the later times still processed, exit 5 at the end.
  std::size_t k = 0;
  while (std::stoi(cases[k].l1.substr(2, 5)) != 28872) ++k;
  const std::string decay = write_tle(cases[k], "28872.tle");
  testutil::CommandResult res = run_sunsim("sgp4 --tle " + decay, "50\n55\n60\n");
  CHECK(res.status == 5);
  CHECK(res.out.find("\n55 ERROR 6 satellite has decayed (radius below 1 Earth radius)\n60 ERROR 6 ") !=
        std::string::npos);
  CHECK(res.out.rfind("50 ", 0) == 0);
  CHECK(res.err.find("2 of 3 times") != std::string::npos);
  // A malformed stdin line: exit 4 naming the line.
  res = run_sunsim("sgp4 --tle " + decay, "0\n\n1 2\n");
  CHECK(res.status == 4);
  CHECK(res.err.find("stdin line 3") != std::string::npos);
  // A bad checksum: exit 3 with the file, line and column.
  VerCase bad = cases[0];
  bad.l1[68] = bad.l1[68] == '9' ? '0' : static_cast<char>(bad.l1[68] + 1);
  const std::string badpath = write_tle(bad, "bad.tle");
  res = run_sunsim("sgp4 --tle " + badpath, "0\n");
  CHECK(res.status == 3);
  CHECK(res.err.find("TLE line 1, column 69 (checksum)") != std::string::npos);
  CHECK(res.err.find(badpath) != std::string::npos);
  CHECK(res.out.empty());
  for (const char* f : {"5.tle", "9880.tle", "28872.tle", "bad.tle"}) std::remove((dir + "/" + f).c_str());
  ::rmdir(dir.c_str());
}

TEST_CASE("sunsim tle fits the run config's orbit", "[sgp4][cli]") {
  using testutil::run_sunsim;
  const std::string cfg = std::string(SUNSIM_SOURCE_DIR) + "/configs/case4000.json";
  testutil::CommandResult res = run_sunsim("tle --config " + cfg + " --bstar 1e-4 --catalog 4000 --name SAT-4000");
  REQUIRE(res.status == 0);
  std::istringstream out(res.out);
  std::string name, l1, l2;
  std::getline(out, name);
  std::getline(out, l1);
  std::getline(out, l2);
  CHECK(name == "SAT-4000");
  const Tle t = parse_tle(l1, l2, name);
  CHECK(t.catalog_number == 4000);
  CHECK(t.bstar == Approx(1e-4).epsilon(1e-12));
  CHECK(res.err.find("|dr| = ") != std::string::npos);
  // The same state as the library's fit (the command is argument handling only).
  const RunConfig rc = load_run_config(cfg, {}, std::string(SUNSIM_SOURCE_DIR) + "/data");
  const OrbitState o = TwoBodyOrbit(rc.scenario.orbit).at(0.0);
  const auto lib = format_tle(fit_tle(o.r_i, o.v_i, utc_to_jd(rc.scenario.epoch_utc), 1e-4, 4000, "SAT-4000"));
  CHECK(l1 == lib[0]);
  CHECK(l2 == lib[1]);
  res = run_sunsim("tle -q --config " + cfg);
  CHECK(res.status == 0);
  CHECK(res.err.empty());
  CHECK(res.out.rfind("case4000\n1 99999U", 0) == 0);
  CHECK(run_sunsim("tle --config " + cfg + " --bstar x").status == 3);
  CHECK(run_sunsim("tle --config " + cfg + " --catalog 100000").status == 3);
}
#endif
