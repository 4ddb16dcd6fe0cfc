// test_environment.cpp — the environment stage (environment.hpp): its sources and the stream computed ahead.
// Tag: [environment] (and [cli] for the decayed orbit).
//
// 1. The stream gives Environment::at(k dt) bit for bit at every sample of three blocks (its blocks are
//    computed by at_many, the field in SIMD batches), also across an IGRF epoch.
// 2. sun.model fixed_at_epoch: s_i is the Almanac vector at the epoch for every t (the assignment).
// 3. sun.model almanac: the Almanac formula at t seen from the satellite: the angle to the Earth-centred vector
//    is the parallax, at most |r| / d_sun = 4.8e-5 rad (closed form), and not zero.
// 4. sun.model erfa: tabulated every 600 s and linear in between: within 1e-8 rad of ERFA itself (sun_erfa.hpp)
//    evaluated at that instant (the chord error is (w h)^2 / 8 = 1.8e-9 rad, see environment.cpp).
// 5. orbit.model sgp4: the state is Sgp4(tle).at(tsince0 + t) exactly, tsince0 the run's epoch after the TLE's;
//    the shipped case4000_env TLE reproduces case4000's two-body state at the epoch within 10 m and 0.01 m/s
//    (the fit's 1 mm, then the TLE text's digits: 7.8 m, 0.008 m/s, see `sunsim tle`).
// 6. eclipse.model: sun_fraction is shadow_function(model, r_i, r_sun_i) with the Sun's position from the Earth.
// 7. An SGP4 error during a run stops it: a decaying debris TLE of the official verification set (28872, which
//    fails with error 6 at ~55 min, tests/data/sgp4/tcppver.out) run from its epoch: exit 5 naming the time and
//    the reason, and no output written.
// 8. environment_interval_s (the interpolated stream, a quintic through six knots): over a whole 24-h run, every
//    control sample against Environment::at at its instant; the knots exactly, the field within the issue's
//    1e-3 nT and in fact mostly at the exact samples' own rounding jitter: GMST's rounding (up to ~1.8e-11 rad)
//    turns the exact field by up to ~3e-7 nT, while the quintic's own remainder is ~2e-8 nT in the interior and
//    ~1e-7 nT in the end intervals at 5 s (a review measured it against a field with GMST in long double: the
//    sixth differences of the field, 4.7e-6 nT at 5 s, times the remainder's factor, ~1/205 centred and ~1/44
//    at the ends), so knots 1 s apart give nearly the same error; the others as stated beside each check; and
//    the run's summary of case4000 at the README's precision.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "adcs/config.hpp"
#include "sim_util.hpp"
#include "adcs/environment.hpp"
#include "adcs/igrf.hpp"
#include "adcs/sgp4.hpp"
#include "adcs/sun.hpp"
#include "adcs/sun_erfa.hpp"
#include "adcs/tle.hpp"
#include "cli_util.hpp"
#include "source_dir.hpp"

using namespace adcs;
using namespace simutil;

namespace {
using testutil::src;
double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }
// the stream's sample a (its pending anomalies completed as a run completes them for an output row) against b
bool same_bits(const Environment& env, EnvironmentSample a, const EnvironmentSample& b) {
  a.orbit = env.orbit_with_anomalies(a);
  return a.orbit.r_i == b.orbit.r_i && a.orbit.v_i == b.orbit.v_i && a.b_i == b.b_i && a.s_i == b.s_i &&
         a.sun_fraction == b.sun_fraction && a.sun_distance == b.sun_distance && a.density == b.density &&
         a.D_e_i == b.D_e_i &&
         a.orbit.nu == b.orbit.nu && a.orbit.E == b.orbit.E && a.orbit.M == b.orbit.M;
}
/// Every field's bits (NaN anomalies pending included; not the padding).
bool same_stored(const EnvironmentSample& a, const EnvironmentSample& b) {
  const auto eq = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return eq(a.orbit.r_i, b.orbit.r_i) && eq(a.orbit.v_i, b.orbit.v_i) && eq(a.orbit.nu, b.orbit.nu) &&
         eq(a.orbit.E, b.orbit.E) && eq(a.orbit.M, b.orbit.M) && eq(a.D_e_i, b.D_e_i) && eq(a.b_i, b.b_i) &&
         eq(a.s_i, b.s_i) && eq(a.sun_distance, b.sun_distance) && eq(a.sun_fraction, b.sun_fraction) &&
         eq(a.density, b.density) && a.anomalies_pending == b.anomalies_pending &&
         a.true_anomaly_pending == b.true_anomaly_pending;
}
}  // namespace

TEST_CASE("the stream is Environment::at bit for bit across its blocks", "[environment]") {
  // The stream computes its blocks with at_many (the field in SIMD batches), at() one sample with the scalar
  // field: every sample of six blocks, for both assignment runs and for a run across the IGRF epoch 2025.0
  // (its block holds groups of samples on both sides of the epoch).
  const std::vector<std::pair<const char*, std::vector<std::string>>> runs = {
      {"case4000", {"duration_s=1000"}},
      {"case4000_env", {"duration_s=1000"}},
      {"case4000", {"duration_s=1000", "epoch_utc=\"2024-12-31T23:58:00Z\""}}};
  for (const auto& [name, overrides] : runs) {
    const Scenario sc = scenario(name, overrides);
    const Environment env(environment_settings(sc), igrf());
    EnvironmentStream stream(env, sc.control_dt, 10000);
    long bad = 0, stale = 0, holds_wrong = 0;
    const EnvironmentSample* last = nullptr;
    EnvironmentSample last_copy;
    for (long k = 0; k <= 10000; ++k) {
      // holds(k): at(k) leaves the last reference valid (the run loop keeps it) exactly inside the block at hand
      const bool held = stream.holds(k);
      long b = 0;
      while (EnvironmentStream::block_start(b + 1) <= k) ++b;
      if (k > 0 && held != (EnvironmentStream::block_start(b) < k)) ++holds_wrong;
      const EnvironmentSample& s = stream.at(k);
      if (held && last && !same_stored(*last, last_copy)) ++stale;
      if (!same_bits(env, s, env.at(static_cast<double>(k) * sc.control_dt))) {
        if (bad++ < 3) UNSCOPED_INFO(name << " (" << overrides.back() << ") differs at k = " << k);
      }
      last = &s;
      last_copy = s;
    }
    CHECK(bad == 0);
    CHECK(stale == 0);
    CHECK(holds_wrong == 0);
  }
  // the blocks grow from 256 samples (a short start-up), doubling up to 4096: 10 000 samples span blocks 0..5
  CHECK(EnvironmentStream::block_start(0) == 0);
  CHECK(EnvironmentStream::block_start(1) == 256);
  CHECK(EnvironmentStream::block_start(4) == 256 + 512 + 1024 + 2048);
  CHECK(EnvironmentStream::block_start(5) == 3840 + 4096);
  CHECK(EnvironmentStream::block_start(7) == 3840 + 3 * 4096);
}

TEST_CASE("the stream prefetches only samples of the block at hand", "[environment]") {
  // prefetch(k) touches prefetch_target(k): &at(k) when the block at hand holds k, else nothing. Threaded and
  // inline, exact and interpolated (every 5 samples), over runs whose last block is short (n = 3000: blocks of
  // 256, 512, 1024, then 1208 of 2048).
  const Scenario sc = scenario("case4000", {"duration_s=300"});
  const Environment env(environment_settings(sc), igrf());
  const long n = 3000;
  for (const bool ahead : {true, false})
    for (const long every : {1L, 5L}) {
      EnvironmentStream stream(env, sc.control_dt, n, ahead, every);
      long wrong = 0, inside = 0, outside = 0;
      for (long k = 0; k <= n; ++k) {
        const EnvironmentSample* here = &stream.at(k);
        if (stream.prefetch_target(k) != here) ++wrong;
        long b = 0;  // the block at hand
        while (EnvironmentStream::block_start(b + 1) <= k) ++b;
        for (const long d : {-300L, -1L, 1L, 4L, 600L, 5000L}) {
          const long j = k + d;
          const EnvironmentSample* t = stream.prefetch_target(j);
          const bool held = j >= 0 && j <= n && EnvironmentStream::block_start(b) <= j &&
                            j < EnvironmentStream::block_start(b + 1);
          if (held) {
            ++inside;
            if (t != here + d) ++wrong;
          } else {
            ++outside;
            if (t != nullptr) ++wrong;
          }
          stream.prefetch(j);
        }
      }
      INFO("ahead " << ahead << ", every " << every);
      CHECK(wrong == 0);
      CHECK(inside > 0);
      CHECK(outside > 0);
    }
}

TEST_CASE("the Sun sources: fixed, Almanac from the satellite, ERFA tabulated", "[environment]") {
  const Scenario base = scenario("case4000_env", {"duration_s=86400"});
  const JulianDate jd0 = utc_to_jd(base.epoch_utc);
  Scenario fixed = base, alm = base, erfa = base;
  fixed.sun_model = SunModel::fixed_at_epoch;
  alm.sun_model = SunModel::almanac;
  erfa.sun_model = SunModel::erfa;
  const Environment ef(environment_settings(fixed), igrf()), ea(environment_settings(alm), igrf()),
      ee(environment_settings(erfa), igrf());
  for (double t : {0.0, 1234.5, 43210.0, 86400.0}) {
    INFO("t = " << t);
    const EnvironmentSample f = ef.at(t), a = ea.at(t), e = ee.at(t);
    CHECK(f.s_i == sun_vector(jd0).s_i);  // held at the epoch
    const SunVector geo = sun_vector_by_table(jd_add_seconds(jd0, t));  // the moving Sun's
    const double parallax = angle(a.s_i, geo.s_i);
    CHECK(parallax > 0);
    CHECK(parallax <= a.orbit.r_i.norm() / (geo.dist_au * 149597870700.0) * (1 + 1e-6));
    const SunVector direct = sun_vector_erfa(jd_add_seconds(jd0, t));
    const Vec3 r_sun = direct.s_i * (direct.dist_au * 149597870700.0);
    CHECK(angle(e.s_i, (r_sun - e.orbit.r_i).normalized()) < 1e-8);
    CHECK(e.sun_distance == Approx((r_sun - e.orbit.r_i).norm()).epsilon(1e-9));
  }
}

TEST_CASE("the SGP4 source is SGP4 at tsince0 + t, and the shipped TLE is the assignment's orbit", "[environment]") {
  const Scenario sc = scenario("case4000_env");
  const Environment env(environment_settings(sc), igrf());
  const Tle tle = parse_tle(sc.tle[1], sc.tle[2], sc.tle[0]);
  const Sgp4 sgp4(tle);
  for (double t : {0.0, 100.0, 5000.0, 86400.0}) {
    const Sgp4State s = sgp4.at(env.tle_offset() + t);
    const EnvironmentSample e = env.at(t);
    CHECK(e.orbit.r_i == s.r_i);
    CHECK(e.orbit.v_i == s.v_i);
  }
  CHECK(std::fabs(env.tle_offset()) < 0.001);  // the TLE epoch is the run's, on the format's 1e-8 day grid
  const Scenario tb = scenario("case4000");
  const Environment two_body(environment_settings(tb), igrf());
  const EnvironmentSample a = env.at(0), b = two_body.at(0);
  INFO("|dr| = " << (a.orbit.r_i - b.orbit.r_i).norm() << " m, |dv| = " << (a.orbit.v_i - b.orbit.v_i).norm());
  CHECK((a.orbit.r_i - b.orbit.r_i).norm() < 10);
  CHECK((a.orbit.v_i - b.orbit.v_i).norm() < 0.01);
}

TEST_CASE("the shadow function of the environment is the eclipse model's", "[environment]") {
  const Scenario sc = scenario("case4000_env", {"sun.model=\"almanac\""});
  const Environment env(environment_settings(sc), igrf());
  const JulianDate jd0 = utc_to_jd(sc.epoch_utc);
  int shadowed = 0, lit = 0;
  for (double t = 0; t <= 6000; t += 60) {
    const EnvironmentSample e = env.at(t);
    const SunVector geo = sun_vector_by_table(jd_add_seconds(jd0, t));  // the moving Sun's
    CHECK(e.sun_fraction == shadow_function(EclipseModel::conical, e.orbit.r_i, geo.s_i * (geo.dist_au * 149597870700.0)));
    shadowed += e.sun_fraction == 0;
    lit += e.sun_fraction == 1;
  }
  CHECK(shadowed > 10);  // one ~32-min eclipse per 100-min orbit
  CHECK(lit > 40);
}

TEST_CASE("an SGP4 error during a run stops it with exit 5, the time and the reason", "[environment][cli]") {
  const std::string d = testutil::make_temp_dir();
  const std::string cfg = d + "/decay.json";
  {
    std::ifstream in(src + "/configs/case4000_env.json");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto from = text.find("\"tle\": [");
    text.replace(from, text.find(']', from) - from + 1,
                 "\"tle\": [\"1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534\", "
                 "\"2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708\"]");
    const auto e = text.find("\"epoch_utc\"");
    text.replace(e, text.find(',', e) - e, "\"epoch_utc\": \"2005-11-29T00:30:00\"");
    std::ofstream(cfg) << text;
  }
  const testutil::CommandResult r =
      testutil::run_sunsim("run -q -c " + cfg + " --set duration_s=3600 --set disturbances.aero_drag=false -o " + d + "/out");
  INFO(r.err);
  CHECK(r.status == 5);
  CHECK(r.err.find("SGP4 error 6") != std::string::npos);
  CHECK(r.err.find("decayed") != std::string::npos);
  CHECK(r.err.find("t = ") != std::string::npos);
  CHECK(!testutil::file_exists(d + "/out/decay.csv"));
  std::remove(cfg.c_str());
  ::rmdir((d + "/out").c_str());
  ::rmdir(d.c_str());
}

// "(24 h)": like the other whole-day tests, left out of ./test.sh's sanitizer pass (the campaign tests run the
// interpolated stream there: the shipped campaign's "set").
constexpr long interp_steps = 864000;  // 24 h of 0.1-s control samples

TEST_CASE("the interpolated environment stream is within its stated error over a whole run (24 h)", "[environment]") {
  struct Err {
    double b = 0, r = 0, v = 0, s = 0, nu = 0, D = 0, rho = 0;
  };
  // the largest error of the interpolated samples of a 24-h run with knots `every` samples apart
  auto errors = [](const Scenario& sc, long every) {
    const Environment env(environment_settings(sc), igrf());
    const long n = std::lround(sc.duration / sc.control_dt);
    EnvironmentStream stream(env, sc.control_dt, n, true, every);
    Err e;
    long knots_exact = 0;
    for (long k = 0; k <= n; ++k) {
      const EnvironmentSample& a = stream.at(k);
      const EnvironmentSample x = env.at(static_cast<double>(k) * sc.control_dt);
      if (k % every == 0) {
        knots_exact += same_bits(env, a, x);
        continue;
      }
      e.b = std::max(e.b, (a.b_i - x.b_i).norm() / units::nT);
      e.r = std::max(e.r, (a.orbit.r_i - x.orbit.r_i).norm());
      e.v = std::max(e.v, (a.orbit.v_i - x.orbit.v_i).norm());
      e.s = std::max(e.s, angle(a.s_i, x.s_i));
      e.nu = std::max(e.nu, std::fabs(a.sun_fraction - x.sun_fraction));
      e.D = std::max(e.D, (a.D_e_i - x.D_e_i).cwiseAbs().maxCoeff());
      e.rho = std::max(e.rho, x.density > 0 ? std::fabs(a.density - x.density) / x.density : 0.0);
    }
    CHECK(knots_exact == n / every + 1);
    return e;
  };
  for (const char* name : {"case4000", "case4000_env"}) {
    const Scenario sc = scenario(name, {"duration_s=" + std::to_string(interp_steps / 10)});
    const Err e = errors(sc, 50), e1 = errors(sc, 10);  // knots 5 s (the shipped campaigns') and 1 s apart
    WARN(name << ", 24 h, knots 5 s apart: largest error of the interpolated samples: field " << e.b << " nT, position "
              << e.r << " m, velocity " << e.v << " m/s, Sun " << e.s << " rad, shadow " << e.nu << ", D_e_i " << e.D
              << ", density " << e.rho << " (relative); knots 1 s apart: field " << e1.b << " nT, position " << e1.r
              << " m");
    CHECK(e.b <= 1e-3);   // nT: the bound for an interpolated field
    // the README's numbers (3.2e-7 nT; 2.2e-7 m two-body, 7.1e-6 m SGP4; ...) with a factor of 2-30 for margin
    CHECK(e.b < 6e-7);    // nT: the jitter's ~3e-7 plus the quintic's <= 1e-7, with a factor of 1.5
    CHECK(e.r < 3e-5);    // m
    CHECK(e.v < 3e-8);    // m/s
    CHECK(e.s < 1e-12);   // rad
    CHECK(e.nu < 1e-7);   // the shadow function at the interpolated position (penumbra slope ~0.1/s)
    CHECK(e.D < 1e-10);   // GMST's own rounding (the ulp of its ~3e6-degree argument), which the quintic smooths
    CHECK(e.rho < 1e-11); // relative
    // the error is mostly the exact samples' own jitter, not the interpolation's: five times closer knots hardly
    // shrink it (measured 3.17e-7 against 3.05e-7 nT, a ratio of 1.04; a quintic's own error would shrink
    // 15 625-fold): the bound leaves room for that ratio, not for an interpolation several times worse
    CHECK(e.b < 1.2 * e1.b);
    CHECK(e.r < 2 * e1.r);
  }
  // a run shorter than five intervals is computed exactly
  {
    const Scenario sc = scenario("case4000_env", {"duration_s=60"});
    const Environment env(environment_settings(sc), igrf());
    for (const long n : {20L, 40L}) {  // 2 s and 4 s with knots 1 s apart: no quintic stencil
      EnvironmentStream short_run(env, sc.control_dt, n, true, 10);
      long same = 0;
      for (long k = 0; k <= n; ++k) same += same_bits(env, short_run.at(k), env.at(static_cast<double>(k) * sc.control_dt));
      CHECK(same == n + 1);
    }
  }
  // a run's summary: case4000's metrics at the precision the README prints them (0.1 s, 1e-4 deg, 0.1 RPM)
  NullSink sink;
  const std::string d = "duration_s=" + std::to_string(interp_steps / 10);
  const Summary exact = run_simulation(scenario("case4000", {d}), igrf(), sink);
  const Summary interp = run_simulation(scenario("case4000", {d, "environment_interval_s=5"}), igrf(), sink);
  CHECK(interp.t_acq_1deg == exact.t_acq_1deg);
  CHECK(interp.t_acq_0p1deg == exact.t_acq_0p1deg);
  CHECK(std::fabs(interp.max_point_err_after_acq - exact.max_point_err_after_acq) < units::deg_to_rad(1e-6));
  CHECK(std::fabs(interp.wheel_speed_norm_6h - exact.wheel_speed_norm_6h) < units::rpm_to_rad_s(1e-6));
  // a bad interval is refused with its key path
  CHECK_THROWS_WITH(scenario("case4000", {"environment_interval_s=0.15"}), Catch::Contains("environment_interval_s"));
  CHECK_THROWS_WITH(scenario("case4000", {"environment_interval_s=7"}), Catch::Contains("environment_interval_s"));
  CHECK_THROWS_WITH(scenario("case4000", {"environment_interval_s=3.7"}), Catch::Contains("divides duration_s"));
}

TEST_CASE("the interpolated stream interpolates only what a run reads and with the same bits", "[environment]") {
  // EnvironmentStream::Reads: the field, the Sun and the shadow at every sample; the orbit, D_e_i and the
  // density only where asked, at the complete samples (every full_every-th, the last) and at the knots; NaN
  // elsewhere. Against the stream that interpolates everything: the same bits wherever a value is given.
  // case4000: the fixed Sun, no eclipse; case4000_env: SGP4, the moving Sun, an eclipse model (the shadow
  // function needs the position, so the orbit is interpolated at every sample there), the drag's density.
  for (const char* name : {"case4000", "case4000_env"}) {
    const Scenario sc = scenario(name, {"duration_s=2000"});
    const Environment env(environment_settings(sc), igrf());
    const long n = 20000, every = 50;
    for (const long full_every : {10L, 0L}) {
      EnvironmentStream all(env, sc.control_dt, n, false, every);
      EnvironmentStream::Reads r;
      r.orbit = r.frame = r.density = false;
      r.full_every = full_every;
      EnvironmentStream some(env, sc.control_dt, n, true, every, r);
      const bool eclipse = sc.eclipse_model != EclipseModel::none;
      long bad = 0, nan_orbit = 0, nan_frame = 0, nan_density = 0, partial = 0;
      for (long k = 0; k <= n; ++k) {
        const EnvironmentSample& a = all.at(k);
        const EnvironmentSample& b = some.at(k);
        const bool complete = k % every == 0 || (full_every > 0 && (k % full_every == 0 || k == n));
        partial += !complete;
        bool ok = a.b_i == b.b_i && a.s_i == b.s_i && a.sun_distance == b.sun_distance &&
                  a.sun_fraction == b.sun_fraction && a.anomalies_pending == b.anomalies_pending;
        if (complete || eclipse) ok = ok && a.orbit.r_i == b.orbit.r_i && a.orbit.v_i == b.orbit.v_i;
        else nan_orbit += std::isnan(b.orbit.r_i.x()) && std::isnan(b.orbit.v_i.z());
        if (complete) ok = ok && a.D_e_i == b.D_e_i && a.density == b.density;
        else {
          nan_frame += std::isnan(b.D_e_i(1, 2));
          nan_density += std::isnan(b.density);
        }
        bad += !ok;
      }
      INFO(name << ", full_every " << full_every);
      CHECK(bad == 0);
      CHECK(partial == (full_every > 0 ? n - n / 10 : n - n / every));  // the samples not complete
      CHECK(nan_orbit == (eclipse ? 0 : partial));
      CHECK(nan_frame == partial);
      CHECK(nan_density == partial);
    }
  }
}

TEST_CASE("at_many reports the failure the samples in order meet first", "[environment]") {
  // Its steps run side by side for a chunk of samples, so a step may meet a later sample's failure before an
  // earlier sample's in a later step; the error reported is the one sample after sample (Environment::at) meets.
  // Two-body: 1e300 s at sample 2 (a finite orbit; GMST's step refuses its Julian date) before NaN at 5 (the
  // orbit's step refuses it: side by side, met first); SGP4: NaN at 3 (NaN states without an error; GMST's step
  // refuses it) before +inf at 9. Without the samples-in-order search the two-body case reports sample 5's.
  const auto message = [](const auto& f) -> std::string {
    try {
      f();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::vector<std::pair<const char*, std::pair<int, int>>> runs = {{"case4000", {2, 5}},
                                                                        {"case4000_env", {3, 9}}};
  for (const auto& [name, bad] : runs) {
    const Scenario sc = scenario(name, {"duration_s=100"});
    const Environment env(environment_settings(sc), igrf());
    std::vector<double> t(40);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.1 * static_cast<double>(i);
    const double first = name == std::string("case4000") ? 1e300 : std::numeric_limits<double>::quiet_NaN();
    const double second = name == std::string("case4000") ? std::numeric_limits<double>::quiet_NaN()
                                                          : std::numeric_limits<double>::infinity();
    t[static_cast<std::size_t>(bad.first)] = first;
    t[static_cast<std::size_t>(bad.second)] = second;
    std::vector<EnvironmentSample> out(t.size());
    const std::string batched = message([&] { env.at_many(t.data(), t.size(), out.data()); });
    const std::string alone = message([&] { (void)env.at(first); });
    INFO(name << ": at_many: " << batched << "; at(t[" << bad.first << "]): " << alone);
    CHECK(batched != "(no error)");
    CHECK(batched == alone);
  }
}
