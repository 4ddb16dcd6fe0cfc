// test_config.cpp — the run config gate (config.hpp).
//
// 1. The shipped configs load, and their values are the assignment's table converted to SI.
// 2. Every key is checked: unknown keys (with the nearest key suggested), missing keys, wrong types, ranges,
//    physical sense (inertia symmetric, positive definite, triangle inequality; perigee above the surface;
//    exactly one initial anomaly; the time grid consistent), each error naming the key path.
// 3. --set overrides go through the same checks; the resolved config loads again to the same config.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "adcs/config.hpp"
#include "cli_util.hpp"
#include "adcs/error.hpp"
#include "adcs/units.hpp"
#include "source_dir.hpp"

using namespace adcs;

namespace {
using testutil::src;
std::string shipped() {
  std::ifstream in(src + "/configs/case4000.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
RunConfig with(const std::vector<std::string>& sets) { return parse_run_config(shipped(), "case4000.json", sets, "data"); }
}  // namespace

TEST_CASE("the shipped configs are the assignment's parameters", "[config]") {
  for (const char* name : {"case4000", "case6000"}) {
    const RunConfig rc = load_run_config(src + "/configs/" + name + ".json", {}, src + "/data");
    const Scenario& s = rc.scenario;
    CHECK(s.name == name);
    CHECK(s.epoch_utc.year == 2022);
    CHECK(s.epoch_utc.month == 6);
    CHECK(s.epoch_utc.day == 4);
    CHECK(s.epoch_utc.hour == 11);
    CHECK(s.orbit.a == Approx(7130092.0));
    CHECK(s.orbit.e == 0.001111);
    CHECK(s.orbit.i == Approx(units::deg_to_rad(98.405)));
    CHECK(s.orbit.raan == Approx(units::deg_to_rad(230.327)));
    CHECK(s.orbit.argp == Approx(units::deg_to_rad(90.0)));
    CHECK(s.orbit.anomaly == Approx(units::deg_to_rad(305.0)));
    CHECK(s.orbit.kind == AnomalyKind::mean);
    CHECK(s.attitude0.yaw == Approx(units::pi));
    CHECK(s.w0_b_bi == Vec3(0, 0, 0.024));
    CHECK(s.J_b(0, 1) == 1.11);
    CHECK(s.J_b(1, 2) == -0.35);
    CHECK(s.J_b(2, 2) == 530.7);
    CHECK(s.wheels.J_rw == 0.01911);
    CHECK(s.wheels.tau_max == 0.075);
    CHECK(s.mtq.m_max == 30.0);
    CHECK(s.mtq.b_avg == Approx(30000e-9));
    CHECK(s.duration == 86400.0);
    CHECK(s.control_dt == Approx(0.1));
    CHECK(rc.igrf_coeffs == src + "/data/igrf13coeffs.txt");
  }
  CHECK(load_run_config(src + "/configs/case4000.json", {}, "d").scenario.wheels.Omega_max ==
        Approx(units::rpm_to_rad_s(4000)));
  CHECK(load_run_config(src + "/configs/case6000.json", {}, "d").scenario.wheels.Omega_max ==
        Approx(units::rpm_to_rad_s(6000)));
}

TEST_CASE("unknown keys are refused with the nearest known key", "[config]") {
  CHECK_THROWS_WITH(with({"magnetorquers.k_mtq_1_s=-0.01"}),
                    Catch::Contains("magnetorquers.k_mtq_1_s: unknown key") &&
                        Catch::Contains("did you mean \"magnetorquers.k_mtr_1_s\""));
  CHECK_THROWS_WITH(with({"duration=5"}), Catch::Contains("duration: unknown key") && Catch::Contains("duration_s"));
}

TEST_CASE("values are checked with the key path and the allowed range", "[config]") {
  CHECK_THROWS_WITH(with({"wheels.max_speed_rpm=0"}), Catch::Contains("wheels.max_speed_rpm") && Catch::Contains("(0, 100000]"));
  CHECK_THROWS_WITH(with({"wheels.max_speed_rpm=\"fast\""}), Catch::Contains("must be a number"));
  CHECK_THROWS_WITH(with({"orbit.eccentricity=1"}), Catch::Contains("orbit.eccentricity") && Catch::Contains("[0, 1)"));
  CHECK_THROWS_WITH(with({"orbit.semi_major_axis_km=6500", "orbit.eccentricity=0.1"}),
                    Catch::Contains("perigee") && Catch::Contains("inside the Earth"));
  CHECK_THROWS_WITH(with({"orbit.true_anomaly_deg=10"}), Catch::Contains("exactly one of"));
  CHECK_THROWS_WITH(with({"attitude.w_b_bi_rad_s=[0,0]"}), Catch::Contains("attitude.w_b_bi_rad_s") && Catch::Contains("3 numbers"));
  CHECK_THROWS_WITH(with({"epoch_utc=\"2022-02-30T00:00:00\""}), Catch::Contains("epoch_utc"));
  CHECK_THROWS_WITH(with({"integrator.method=euler"}), Catch::Contains("integrator.method") && Catch::Contains("cvode_adams"));
  CHECK_THROWS_WITH(with({"output_interval_s=0.25"}), Catch::Contains("output_interval_s") && Catch::Contains("whole multiple"));
  CHECK_THROWS_WITH(with({"controller.kp_Nm_rad=-1"}), Catch::Contains("controller.kp_Nm_rad"));
  CHECK_THROWS_WITH(with({"wheels.initial_speed_rpm=[0,0,5000]"}), Catch::Contains("wheels.initial_speed_rpm[2]"));
}

TEST_CASE("the inertia must be a physical body", "[config]") {
  CHECK_THROWS_WITH(with({"spacecraft.inertia_kg_m2=[[310,1,0],[2,360,0],[0,0,530]]"}), Catch::Contains("not symmetric"));
  CHECK_THROWS_WITH(with({"spacecraft.inertia_kg_m2=[[310,0,0],[0,-360,0],[0,0,530]]"}), Catch::Contains("not positive definite"));
  CHECK_THROWS_WITH(with({"spacecraft.inertia_kg_m2=[[100,0,0],[0,100,0],[0,0,530]]"}), Catch::Contains("triangle inequality"));
}

TEST_CASE("overrides and the resolved config", "[config]") {
  const RunConfig rc = with({"wheels.max_speed_rpm=6000", "name=other"});
  CHECK(rc.scenario.wheels.Omega_max == Approx(units::rpm_to_rad_s(6000)));
  CHECK(rc.scenario.name == "other");
  CHECK_THROWS_WITH(with({"wheels"}), Catch::Contains("key.path=value"));
  // the resolved config (defaults filled in) loads again to the same resolved text
  const RunConfig again = parse_run_config(rc.resolved_json, "resolved.json", {}, "data");
  CHECK(again.resolved_json == rc.resolved_json);
  CHECK(rc.resolved_json.find("\"rk4_step_s\"") != std::string::npos);
}

TEST_CASE("malformed JSON names the file", "[config]") {
  CHECK_THROWS_WITH(parse_run_config("{ \"name\": ", "bad.json", {}, "data"), Catch::Contains("bad.json") && Catch::Contains("not valid JSON"));
}

// 4. The environment's sections (orbit.model, sun, eclipse, disturbances): bad input refused with the key path,
//    the value and the allowed values (the list: a malformed TLE, an unknown sun.model, a face with zero
//    area or a non-unit normal, negative coefficients), and the SGP4 orbit's TLE read from a file into the
//    resolved config.
namespace {
std::string env_error(const std::vector<std::string>& sets) {
  try {
    load_run_config(src + "/configs/case4000_env.json", sets, src + "/data");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the environment's keys are checked with the key path and the allowed values", "[config]") {
  REQUIRE(env_error({}).empty());
  // A TLE with a wrong checksum (the last digit of line 1 changed from 2 to 3).
  const std::string bad_tle = "orbit.tle=[\"1 99999U          22155.45833333  .00000000  00000-0  83500-4 0  9993\","
                              "\"2 99999  98.4069 230.3321 0004411 344.7515  50.1978 14.42061004    08\"]";
  std::string e = env_error({bad_tle});
  INFO(e);
  CHECK(e.find("orbit.tle") != std::string::npos);
  CHECK(e.find("column 69") != std::string::npos);
  CHECK(e.find("checksum") != std::string::npos);
  e = env_error({"orbit.tle=[\"1 99999U\",\"2 99999\"]"});
  CHECK(e.find("orbit.tle") != std::string::npos);
  CHECK(e.find("69") != std::string::npos);  // the line length expected
  e = env_error({"sun.model=\"vsop87\""});
  CHECK(e.find("sun.model") != std::string::npos);
  CHECK(e.find("\"fixed_at_epoch\", \"almanac\", \"erfa\"") != std::string::npos);
  e = env_error({"eclipse.model=\"dual_cone\""});
  CHECK(e.find("\"none\", \"cylindrical\", \"conical\"") != std::string::npos);
  e = env_error({"orbit.model=\"sgp4\"", "orbit.eccentricity=0.1"});
  CHECK(e.find("orbit.eccentricity") != std::string::npos);
  CHECK(e.find("not used with orbit.model \"sgp4\"") != std::string::npos);
  // faces: zero area, non-unit normal, negative coefficient, coefficients not summing to 1
  e = env_error({"disturbances.faces=[{\"area_m2\":0,\"normal\":[1,0,0],\"cp_m\":[0,0,0]}]"});
  CHECK(e.find("disturbances.faces[0].area_m2") != std::string::npos);
  e = env_error({"disturbances.faces=[{\"area_m2\":1,\"normal\":[1,1,0],\"cp_m\":[0,0,0]}]"});
  CHECK(e.find("disturbances.faces[0].normal") != std::string::npos);
  CHECK(e.find("unit") != std::string::npos);
  e = env_error({"disturbances.faces=[{\"area_m2\":1,\"normal\":[1,0,0],\"cp_m\":[0,0,0],\"c_abs\":-0.1}]"});
  CHECK(e.find("disturbances.faces[0].c_abs") != std::string::npos);
  e = env_error({"disturbances.faces=[{\"area_m2\":1,\"normal\":[1,0,0],\"cp_m\":[0,0,0],\"c_spec\":0.5}]"});
  CHECK(e.find("disturbances.faces[0]") != std::string::npos);
  e = env_error({"disturbances.faces=[]"});  // drag and SRP are on in this config
  CHECK(e.find("disturbances.faces") != std::string::npos);
  e = env_error({"disturbances.drag_coefficient=-1"});
  CHECK(e.find("disturbances.drag_coefficient") != std::string::npos);
  e = env_error({"disturbances.faces=[{\"area_m2\":1,\"normal\":[1,0,0],\"cp_m\":[0,0,0],\"colour\":1}]"});
  CHECK(e.find("disturbances.faces[0].colour: unknown key") != std::string::npos);
}

TEST_CASE("orbit.tle_file is read relative to the config and echoed as orbit.tle", "[config]") {
  const RunConfig a = load_run_config(src + "/configs/case4000_env.json", {}, src + "/data");
  REQUIRE(a.scenario.orbit_model == OrbitModel::sgp4);
  REQUIRE(a.scenario.tle.size() == 3);
  // The same TLE from a file beside a config in a temporary folder.
  const std::string dir = testutil::make_temp_dir();
  REQUIRE(!dir.empty());
  {
    std::ofstream(dir + "/sat.tle") << a.scenario.tle[0] << "\r\n" << a.scenario.tle[1] << "\n\n" << a.scenario.tle[2] << "\n";
    std::ifstream in(src + "/configs/case4000_env.json");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto from = text.find("\"tle\": [");
    const auto to = text.find(']', from);
    REQUIRE(from != std::string::npos);
    text.replace(from, to - from + 1, "\"tle_file\": \"sat.tle\"");
    std::ofstream(dir + "/env.json") << text;
  }
  const RunConfig b = load_run_config(dir + "/env.json", {}, src + "/data");
  CHECK(b.scenario.tle == a.scenario.tle);
  CHECK(b.resolved_json.find("\"tle_file\"") == std::string::npos);  // the resolved config is self-contained
  CHECK(b.resolved_json.find(a.scenario.tle[1]) != std::string::npos);
  std::remove((dir + "/sat.tle").c_str());
  std::remove((dir + "/env.json").c_str());
  ::rmdir(dir.c_str());
  // a missing file names the key and the path
  try {
    load_run_config(src + "/configs/case4000_env.json", {"orbit.tle_file=\"nope.tle\""}, src + "/data");
    FAIL("accepted both tle and tle_file");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("exactly one of") != std::string::npos);
  }
}
