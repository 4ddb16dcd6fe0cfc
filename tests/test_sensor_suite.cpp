// test_sensor_suite.cpp — the sensor suite's parameters (sensor_suite.hpp) and its config reader
// (src/config/sensors.cpp: read_sensors). Tag: [sensor_suite]. The "sensors" keys against the schema (types,
// units, defaults, every bound, wrong types, unknown keys) are checked with the whole config by test_schema.cpp.
//
// 1. realistic_sensor_suite() holds the datasheet numbers of sensor_suite.hpp's references, in SI (conversions
//    checked against hand values: 0.42 deg/sqrt(h) = 0.42 pi/180/60 rad/sqrt(s) = 1.2217e-4; 7 nT = 7e-9 T;
//    70 deg; 12 detectors at 80 deg), and validates.
// 2. The reader: an empty section is the ideal model with the realistic parameters as defaults (so that
//    "model": "realistic" alone flies the datasheet suite); keys override; a custom detector layout.
// 3. (the schema's agreement: test_schema.cpp)
// 4. Bad input named with the key path, the value and the range: a negative noise density, a detector normal
//    that is not a unit vector, a field of view outside (0, 90] deg, an unknown model.
// 5. Reproducibility: the four models on their own streams give the same bits for the same seed, and adding a
//    source (the tachometers) leaves the others' bits unchanged; another seed gives other values.
// The reader shows a refused number as JSON (-1.0 for -1): the messages are matched on their prefix.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "adcs/sensor_suite.hpp"
#include "adcs/units.hpp"
#include "config/sections.hpp"
#include "source_dir.hpp"

using namespace adcs;
using nlohmann::json;

namespace {
using testutil::src;

/// read_sensors on `section` (the value of "sensors"); the resolved echo in `resolved`.
SensorSuiteParams read(const json& section, json* resolved = nullptr) {
  json out;
  config_detail::ObjectReader o(section, "sensors", out);
  SensorSuiteParams p;
  config_detail::read_sensors(o, p);
  if (resolved) *resolved = out;
  return p;
}
std::string error_of(const json& section) {
  try {
    (void)read(section);
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}
}  // namespace

TEST_CASE("the realistic suite holds the datasheet numbers in SI", "[sensor_suite]") {
  const SensorSuiteParams s = realistic_sensor_suite();
  s.validate();
  CHECK(s.model == SensorModel::realistic);
  CHECK(s.gyro.arw == Approx(0.42 * units::pi / 180 / 60).epsilon(1e-15));  // 1.2217e-4 rad/sqrt(s)
  CHECK(s.gyro.rrw == Approx(32.9 * units::pi / 180 / 3600 / 60).epsilon(1e-15));
  CHECK(s.gyro.bias0.x() == Approx(10 * units::pi / 180 / 3600).epsilon(1e-15));
  CHECK(s.magnetometer.noise_sigma == Approx(7e-9).epsilon(1e-15));
  CHECK(s.magnetometer.coupling(1, 1) == Approx(2e-7 / (0.4 * 0.4 * 0.4)).epsilon(1e-12));  // 3125 nT/(A m^2): mu0/(4 pi) 2/r^3
  CHECK(s.magnetometer.duty_off_fraction == 0.1);
  CHECK(s.sun.css.size() == 12);
  CHECK(s.sun.css[0].fov_half_angle == Approx(80 * units::pi / 180).epsilon(1e-15));
  CHECK(s.sun.fine);
  CHECK(s.sun.fine_fov_half_angle == Approx(70 * units::pi / 180).epsilon(1e-15));
  CHECK(s.tachometer.quantum == Approx(0.1 * 2 * units::pi / 60).epsilon(1e-15));
}

TEST_CASE("the reader: ideal by default with the realistic parameters, keys override", "[sensor_suite]") {
  json resolved;
  const SensorSuiteParams p = read(json::object(), &resolved);
  const SensorSuiteParams r = realistic_sensor_suite();
  CHECK(p.model == SensorModel::ideal);
  CHECK(resolved["model"] == "ideal");
  CHECK(p.gyro.arw == r.gyro.arw);
  CHECK(p.gyro.rrw == r.gyro.rrw);
  CHECK(p.gyro.bias0 == r.gyro.bias0);
  CHECK(p.magnetometer.coupling == r.magnetometer.coupling);
  CHECK(p.magnetometer.misalignment == r.magnetometer.misalignment);
  REQUIRE(p.sun.css.size() == r.sun.css.size());
  for (std::size_t k = 0; k < p.sun.css.size(); ++k) CHECK(p.sun.css[k].normal_b == r.sun.css[k].normal_b);
  CHECK(p.sun.fine_noise_sigma == r.sun.fine_noise_sigma);
  CHECK(p.tachometer.noise_sigma == r.tachometer.noise_sigma);
  const SensorSuiteParams q = read(json::parse(R"({"model": "realistic", "gyro": {"arw_deg_rt_h": 0.15},
      "magnetometer": {"coupling_nT_per_Am2": [[1, 2, 3], [4, 5, 6], [7, 8, 9]]},
      "sun": {"css_layout": "custom", "fine": false, "min_lit": 3,
              "css": [{"normal": [1, 0, 0], "fov_deg": 60}, {"normal": [0, 1, 0], "fov_deg": 60, "noise": 0.02},
                      {"normal": [0, 0, 1], "fov_deg": 60, "scale": 0.9}]}})"));
  CHECK(q.model == SensorModel::realistic);
  CHECK(q.gyro.arw == Approx(0.15 * units::deg_rt_h).epsilon(1e-15));
  CHECK(q.magnetometer.coupling(1, 2) == Approx(6e-9).epsilon(1e-15));
  REQUIRE(q.sun.css.size() == 3);
  CHECK(q.sun.css[1].noise_sigma == 0.02);
  CHECK(q.sun.css[2].scale == 0.9);
  CHECK(q.sun.css[0].fov_half_angle == Approx(units::deg_to_rad(60)).epsilon(1e-15));
}

TEST_CASE("bad sensor input is refused with the key path, the value and the range", "[sensor_suite]") {
  // (the reader shows the number as JSON: -1.0)
  CHECK_THAT(error_of(json::parse(R"({"gyro": {"arw_deg_rt_h": -1}})")),
             Catch::StartsWith("sensors.gyro.arw_deg_rt_h: -1") && Catch::EndsWith("is not allowed; must be in [0, 100] (deg/sqrt(h))"));
  CHECK_THAT(error_of(json::parse(R"({"sun": {"css_layout": "custom", "css": [{"normal": [1, 1, 0], "fov_deg": 60}]}})")),
             Catch::Contains("sensors.sun.css[0].normal") && Catch::Contains("unit vector"));
  CHECK_THAT(error_of(json::parse(R"({"sun": {"css_layout": "custom", "css": [{"normal": [1, 0, 0], "fov_deg": 95}]}})")),
             Catch::Contains("sensors.sun.css[0].fov_deg: 95") && Catch::Contains("(0, 90]"));
  CHECK_THAT(error_of(json::parse(R"({"sun": {"fine_fov_deg": 0}})")), Catch::Contains("sensors.sun.fine_fov_deg: 0"));
  CHECK_THAT(error_of(json::parse(R"({"sun": {"css": [{"normal": [1, 0, 0], "fov_deg": 60}]}})")),
             Catch::Contains("sensors.sun.css") && Catch::Contains("css_layout \"custom\""));
  CHECK_THAT(error_of(json::parse(R"({"magnetometer": {"noise_nT": -3}})")),
             Catch::Contains("sensors.magnetometer.noise_nT: -3"));
}

TEST_CASE("the realistic sensors are bit-reproducible per seed, one stream per source", "[sensor_suite][random]") {
  // Each source draws from RandomStream(seed, its name): the same seed gives the same bits, another seed other
  // values, and a source added (here the tachometers, or not) leaves the others' bits unchanged.
  const SensorSuiteParams p = realistic_sensor_suite();
  auto run = [&p](std::uint64_t seed, bool with_tach) {
    RandomStream sun(seed, "sun_sensor"), gyro_rng(seed, "gyro"), mag(seed, "magnetometer"), tach(seed, "tachometer");
    Gyro gyro(p.gyro);
    std::vector<double> v;
    for (int k = 0; k < 200; ++k) {
      const Vec3 s = Vec3(1, 0.01 * k, 0.3).normalized();
      const SunSensorOutput o = measure_sun(p.sun, s, 1.0, sun);
      v.insert(v.end(), {o.s_b.x(), o.s_b.y(), o.s_b.z()});
      const Vec3 w = gyro.measure(Vec3(0.01, -0.02, 0.003), 0.1, gyro_rng);
      const Vec3 b = measure_field(p.magnetometer, Vec3(2e-5, -1e-5, 3e-5), Vec3(0.1, 0, 0), mag);
      v.insert(v.end(), {w.x(), w.y(), w.z(), b.x(), b.y(), b.z()});
      if (with_tach) (void)measure_wheel_speeds(p.tachometer, Vec3(100, 0, -50), tach);
    }
    return v;
  };
  const std::vector<double> a = run(42, false), b = run(42, false), c = run(42, true), d = run(43, false);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)) == 0);
  int same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a[k] == d[k];
  CHECK(same < static_cast<int>(a.size()) / 100);  // another seed: (almost) every value differs
}
