// test_schema.cpp — the config schema (schema/run-config.schema.json) against the shipped configs, against the
// loader (src/config.cpp) and against the config reference generated from it.
//
// The validator below implements the subset of JSON Schema draft 2020-12 that the schema uses (type, enum,
// minimum, maximum, exclusiveMinimum, exclusiveMaximum, pattern, items, minItems, maxItems, properties,
// required, additionalProperties: false, oneOf; annotations $schema, $id, title, description, default); a
// keyword outside that subset fails the test instead of being silently ignored.
//
// 1. The schema's form: only the supported keywords; every object closed (additionalProperties false); every
//    key typed and described; every numeric key bounded and its description ends with "Unit: ...".
// 2. Every shipped config (configs/*.json) and its resolved form (--print-config) is valid.
// 3. Keys: every key of a resolved config is in the schema, and every schema key is either in the resolved
//    config of a minimal one (only required keys: those with defaults get filled in) or one of the optional
//    keys without a default (igrf.coeffs_file, orbit.true_anomaly_deg as the alternative of mean_anomaly_deg),
//    which the loader accepts and echoes.
// 4. Defaults: the resolved minimal config holds the schema's default of every key that has one.
// 5. Ranges: at each bound of every numeric key the loader and the schema agree (an inclusive bound accepted and
//    a value 1e-9 beyond refused; an exclusive bound refused and a value just inside accepted), the refusal
//    naming the key. Wrong types, unknown keys and the anomaly alternatives (both, neither) are refused by both;
//    the choices the loader lists for an enumerated key are the schema's enum.
//    Not covered: wheels.initial_speed_rpm, whose loader bound is +-max_speed_rpm (the schema states the fixed
//    outer bound and says so), and the conditions between keys that a schema cannot state.
// 6. docs/config-reference.md is exactly `sunsim schema --markdown`, and so is the README between the markers
//    <!-- config-reference:begin --> and <!-- config-reference:end --> when they exist and are filled (empty:
//    a warning, not yet pasted); `sunsim schema` prints the schema file.
#include <catch2/catch.hpp>
#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/error.hpp"
#include "cli_util.hpp"
#include "source_dir.hpp"

using json = nlohmann::json;

namespace {
using testutil::src;

// --- the validator ------------------------------------------------------------------------------------------
const std::set<std::string> supported = {"$schema",  "$id",        "title",          "description",
                                         "default",  "type",       "enum",           "minimum",
                                         "maximum",  "exclusiveMinimum", "exclusiveMaximum", "pattern",
                                         "items",    "minItems",   "maxItems",       "properties",
                                         "required", "additionalProperties", "oneOf"};

bool type_ok(const std::string& t, const json& v) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "boolean") return v.is_boolean();
  if (t == "number") return v.is_number();
  if (t == "integer")  // draft 2020-12: any number with a zero fractional part
    return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
  throw std::logic_error("validator: unsupported type " + t);
}

void validate(const json& s, const json& v, const std::string& at, std::vector<std::string>& errors) {
  auto err = [&](const std::string& m) { errors.push_back((at.empty() ? std::string("(root)") : at) + ": " + m); };
  if (s.contains("type") && !type_ok(s["type"].get<std::string>(), v)) return err("not of type " + s["type"].dump());
  if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), v) == s["enum"].end())
    err(v.dump() + " not in " + s["enum"].dump());
  if (v.is_number()) {
    const double x = v.get<double>();
    if (s.contains("minimum") && !(x >= s["minimum"].get<double>())) err(v.dump() + " < minimum");
    if (s.contains("maximum") && !(x <= s["maximum"].get<double>())) err(v.dump() + " > maximum");
    if (s.contains("exclusiveMinimum") && !(x > s["exclusiveMinimum"].get<double>())) err(v.dump() + " <= exclusiveMinimum");
    if (s.contains("exclusiveMaximum") && !(x < s["exclusiveMaximum"].get<double>())) err(v.dump() + " >= exclusiveMaximum");
  }
  if (v.is_string() && s.contains("pattern") &&
      !std::regex_search(v.get<std::string>(), std::regex(s["pattern"].get<std::string>(), std::regex::ECMAScript)))
    err(v.dump() + " does not match " + s["pattern"].dump());
  if (v.is_array()) {
    if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>()) err("fewer items than minItems");
    if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) err("more items than maxItems");
    if (s.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i) validate(s["items"], v[i], at + "[" + std::to_string(i) + "]", errors);
  }
  if (v.is_object()) {
    const std::string dot = at.empty() ? "" : at + ".";
    for (const auto& r : s.value("required", json::array()))
      if (!v.contains(r.get<std::string>())) err("missing required key " + r.dump());
    const json props = s.value("properties", json::object());
    for (const auto& [k, x] : v.items()) {
      if (props.contains(k)) {
        validate(props[k], x, dot + k, errors);
      } else if (s.contains("additionalProperties")) {
        if (s["additionalProperties"] != false) throw std::logic_error("validator: additionalProperties must be false");
        err("unknown key \"" + k + "\"");
      }
    }
  }
  if (s.contains("oneOf")) {
    int matches = 0;
    for (const auto& alt : s["oneOf"]) {
      std::vector<std::string> e;
      validate(alt, v, at, e);
      matches += e.empty();
    }
    if (matches != 1) err("matches " + std::to_string(matches) + " of the oneOf alternatives, not exactly 1");
  }
}

std::vector<std::string> schema_errors(const json& schema, const json& v) {
  std::vector<std::string> e;
  validate(schema, v, "", e);
  return e;
}

// --- helpers ----------------------------------------------------------------------------------------------------
json read_json(const std::string& path) {
  const std::string text = testutil::slurp(path);
  REQUIRE(!text.empty());
  return json::parse(text);
}
const json& schema() {
  static const json s = read_json(src + "/schema/run-config.schema.json");
  return s;
}

std::vector<std::string> split_path(const std::string& p) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto dot = p.find('.', start);
    out.push_back(p.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}
json* find_path(json& j, const std::string& p) {
  json* node = &j;
  for (const auto& k : split_path(p)) {
    if (!node->is_object() || !node->contains(k)) return nullptr;
    node = &(*node)[k];
  }
  return node;
}
void set_path(json& j, const std::string& p, const json& v) {
  json* node = &j;
  for (const auto& k : split_path(p)) node = &(*node)[k];
  *node = v;
}
void erase_path(json& j, const std::string& p) {
  const auto keys = split_path(p);
  json* node = &j;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) node = &(*node)[keys[i]];
  node->erase(keys.back());
}

/// Every key path of a config (objects and leaves), e.g. "orbit", "orbit.eccentricity".
void config_paths(const json& j, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [k, v] : j.items()) {
    out.insert(prefix + k);
    if (v.is_object()) config_paths(v, prefix + k + ".", out);
  }
}
/// Every key path of the schema, with its subschema and its parent object schema.
struct SchemaKey {
  std::string path;
  json s, parent;
};
void schema_keys(const json& obj, const std::string& prefix, std::vector<SchemaKey>& out) {
  const json props = obj.value("properties", json::object());
  for (const auto& [k, s] : props.items()) {
    out.push_back({prefix + k, s, obj});
    if (s.value("type", "") == "object") schema_keys(s, prefix + k + ".", out);
  }
}
std::vector<SchemaKey> all_schema_keys() {
  std::vector<SchemaKey> keys;
  schema_keys(schema(), "", keys);
  return keys;
}
bool is_required(const SchemaKey& k) {
  const std::string leaf = split_path(k.path).back();
  for (const auto& r : k.parent.value("required", json::array()))
    if (r == leaf) return true;
  for (const auto& alt : k.parent.value("oneOf", json::array()))
    for (const auto& r : alt.value("required", json::array()))
      if (r == leaf) return true;
  return false;
}

/// The loader's verdict: empty when accepted, else the message.
std::string loader_error(const json& cfg, json* resolved = nullptr) {
  try {
    const adcs::RunConfig rc = adcs::parse_run_config(cfg.dump(), "probe.json", {}, src + "/data");
    if (resolved) *resolved = json::parse(rc.resolved_json);
    return "";
  } catch (const adcs::ConfigError& e) {
    return e.what();
  }
}

json shipped(const std::string& name) { return read_json(src + "/configs/" + name + ".json"); }

/// case4000 with only the required keys (and mean_anomaly_deg of the anomaly alternatives).
json minimal_config() {
  json cfg = shipped("case4000");
  for (const auto& k : all_schema_keys())
    if (!is_required(k) && find_path(cfg, k.path)) erase_path(cfg, k.path);
  return cfg;
}

std::vector<std::string> shipped_config_names() {
  std::vector<std::string> names;
  if (DIR* d = ::opendir((src + "/configs").c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string f = e->d_name;
      // run configs only: a campaign file (configs/campaign_*.json, sweep_*.json) has a "base" run config
      if (f.size() > 5 && f.compare(f.size() - 5, 5, ".json") == 0 && !read_json(src + "/configs/" + f).contains("base"))
        names.push_back(f.substr(0, f.size() - 5));
    }
    ::closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \n\r\t");
  const auto b = s.find_last_not_of(" \n\r\t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

void check_form(const json& s, const std::string& at) {
  for (const auto& [k, v] : s.items()) {
    INFO(at << ": keyword " << k);
    CHECK(supported.count(k) == 1);
    (void)v;
  }
  if (s.value("type", "") == "object" && s.contains("properties")) {
    INFO(at);
    CHECK(s.value("additionalProperties", json(true)) == false);
    for (const auto& [k, p] : s["properties"].items()) {
      const std::string path = at.empty() ? k : at + "." + k;
      INFO(path);
      REQUIRE(p.contains("type"));
      CHECK(!p.value("description", "").empty());
      const std::string t = p["type"];
      const bool numeric = t == "number" || t == "integer" || (t == "array" && p["items"].value("type", "") == "number");
      if (numeric) CHECK(p["description"].get<std::string>().find("Unit: ") != std::string::npos);
      if (t == "number" || t == "integer") {
        CHECK((p.contains("minimum") || p.contains("exclusiveMinimum")));
        CHECK((p.contains("maximum") || p.contains("exclusiveMaximum")));
      }
      if (p.contains("default")) {
        INFO("the default must itself be valid");
        CHECK(schema_errors(p, p["default"]).empty());
      }
      check_form(p, path);
    }
  }
  if (s.contains("items")) check_form(s["items"], at + "[]");
  for (const auto& alt : s.value("oneOf", json::array())) check_form(alt, at + " (oneOf)");
}

/// The echo expected of a key with a default: an optional section (an object default) reads as its children's
/// defaults, recursively (a nested optional section likewise).
json expected_default(const json& s) {
  const json& d = s["default"];
  if (!d.is_object()) return d;
  json e = json::object();
  for (const auto& [c, cs] : s["properties"].items())
    if (cs.contains("default")) e[c] = expected_default(cs);
  return e;
}
/// Equal as config values: numbers by value (1 == 1.0), arrays and objects element by element.
bool same_default(const json& got, const json& want) {
  if (got.is_number() && want.is_number()) return got.get<double>() == want.get<double>();
  if (got.is_array() && want.is_array()) {
    if (got.size() != want.size()) return false;
    for (std::size_t i = 0; i < got.size(); ++i)
      if (!same_default(got[i], want[i])) return false;
    return true;
  }
  if (got.is_object() && want.is_object()) {
    if (got.size() != want.size()) return false;
    for (const auto& [c, v] : want.items())
      if (!got.contains(c) || !same_default(got[c], v)) return false;
    return true;
  }
  return got == want;
}

}  // namespace

TEST_CASE("the schema uses only the validator's keywords, closes every object, types and bounds every key",
          "[schema]") {
  REQUIRE(schema().value("$schema", "") == "https://json-schema.org/draft/2020-12/schema");
  check_form(schema(), "");
}

TEST_CASE("every shipped config and its resolved form are valid against the schema", "[schema]") {
  const auto names = shipped_config_names();
  REQUIRE(names.size() >= 2);
  for (const auto& n : names) {
    INFO(n);
    const json cfg = shipped(n);
    const auto e = schema_errors(schema(), cfg);
    INFO((e.empty() ? std::string() : e.front()));
    CHECK(e.empty());
    json resolved;
    REQUIRE(loader_error(cfg, &resolved).empty());
    CHECK(schema_errors(schema(), resolved).empty());
  }
}

TEST_CASE("the schema's keys are the loader's keys", "[schema]") {
  const auto keys = all_schema_keys();
  std::set<std::string> in_schema;
  for (const auto& k : keys) in_schema.insert(k.path);

  // Every key the loader echoes is in the schema.
  for (const auto& n : shipped_config_names()) {
    json resolved;
    REQUIRE(loader_error(shipped(n), &resolved).empty());
    std::set<std::string> got;
    config_paths(resolved, "", got);
    for (const auto& p : got) {
      INFO(n << ": " << p);
      CHECK(in_schema.count(p) == 1);
    }
  }
  // Every schema key is echoed from a minimal config (filled in by default) or is optional without a default.
  json resolved;
  REQUIRE(loader_error(minimal_config(), &resolved).empty());
  std::set<std::string> got;
  config_paths(resolved, "", got);
  // The optional keys without a default, with a value the loader must accept, the keys to remove for it, the
  // keys to set with it, and the key under which the loader echoes it (orbit.tle_file is read into orbit.tle).
  struct Optional {
    json value;
    std::vector<std::string> remove;
    std::map<std::string, json> also;
    std::string echoed_as;
  };
  const std::vector<std::string> kepler = {"orbit.semi_major_axis_km", "orbit.eccentricity", "orbit.inclination_deg",
                                           "orbit.raan_deg", "orbit.arg_perigee_deg", "orbit.mean_anomaly_deg"};
  const json iss = json::array({"1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
                                "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537"});
  const std::map<std::string, Optional> optional_no_default = {
      {"igrf.coeffs_file", {json(src + "/data/igrf14coeffs.txt"), {}, {}, ""}},
      {"orbit.true_anomaly_deg", {json(10.0), {"orbit.mean_anomaly_deg"}, {}, ""}},
      {"orbit.tle", {iss, kepler, {{"orbit.model", json("sgp4")}}, ""}},
      {"orbit.tle_file", {json(src + "/tests/data/sgp4/iss_2008.tle"), kepler, {{"orbit.model", json("sgp4")}}, "orbit.tle"}},
  };
  std::set<std::string> missing;
  for (const auto& k : keys)
    if (!got.count(k.path)) missing.insert(k.path);
  std::set<std::string> expected;
  for (const auto& [p, v] : optional_no_default) expected.insert(p);
  CHECK(missing == expected);
  for (const auto& [p, v] : optional_no_default) {
    INFO(p);
    json cfg = minimal_config();
    for (const auto& k : v.remove) erase_path(cfg, k);
    for (const auto& [k, x] : v.also) set_path(cfg, k, x);
    set_path(cfg, p, v.value);
    CHECK(schema_errors(schema(), cfg).empty());
    json r;
    REQUIRE(loader_error(cfg, &r) == "");
    const json* echoed = find_path(r, v.echoed_as.empty() ? p : v.echoed_as);
    REQUIRE(echoed);
    if (v.echoed_as.empty()) CHECK(*echoed == v.value);
    else CHECK(*echoed == iss);  // the file's lines
  }
  // Without a name the run is named after its file; with an explicit one, that.
  CHECK(resolved["name"] == "probe");
}

TEST_CASE("the loader fills in the schema's defaults", "[schema]") {
  json resolved;
  REQUIRE(loader_error(minimal_config(), &resolved).empty());
  int checked = 0;
  for (const auto& k : all_schema_keys()) {
    if (!k.s.contains("default")) continue;
    INFO(k.path);
    const json* got = find_path(resolved, k.path);
    REQUIRE(got);
    CHECK(same_default(*got, expected_default(k.s)));
    ++checked;
  }
  CHECK(checked >= 15);
}

TEST_CASE("the loader and the schema agree at every bound of every numeric key", "[schema]") {
  // Base: the minimal config on a circular orbit (so that the semi-major axis may reach the Earth's radius),
  // one CSV row per 10 s (a whole number of control periods from 0.1 Hz to 1000 Hz).
  json base = minimal_config();
  set_path(base, "orbit.eccentricity", 0.0);
  set_path(base, "output_interval_s", 10.0);
  REQUIRE(loader_error(base).empty());
  // A value just inside a bound that meets a condition between keys the schema cannot state: (key, which bound)
  // -> an inside value that does not. duration_s and output_interval_s: a whole number of control periods;
  // eccentricity just below 1: the perigee would be inside the Earth.
  const std::map<std::pair<std::string, std::string>, double> inside_override = {
      {{"duration_s", "lo"}, 0.1},
      {{"output_interval_s", "lo"}, 0.1},
      {{"orbit.eccentricity", "hi"}, 0.1},
      // the rate hysteresis: the enter rate must exceed the exit rate (default 0.5 and 2 deg/s)
      {{"modes.detumble_enter_rate_deg_s", "lo"}, 1.0},
      {{"modes.detumble_exit_rate_deg_s", "hi"}, 1.0},
      // the search axis is a unit vector perpendicular to +X: its x component must be 0
      {{"modes.search_axis", "lo"}, 0.0},
      {{"modes.search_axis", "hi"}, 0.0},
      // a Stribeck torque needs its speed (default 0)
      {{"wheels.imperfections.stribeck_Nm", "hi"}, 0.0},
  };
  int bounds = 0;
  for (const auto& k : all_schema_keys()) {
    json s = k.s;
    std::string elem;  // "[0]" for an array of numbers: the first element is probed
    if (s.value("type", "") == "array" && s["items"].value("type", "") == "number") {
      if (k.path == "wheels.initial_speed_rpm") continue;  // loader bound +-max_speed_rpm (see the header)
      s = s["items"];
      elem = "[0]";
    }
    const std::string t = s.value("type", "");
    if (t != "number" && t != "integer") continue;
    for (const std::string side : {"lo", "hi"}) {
      const bool lo = side == "lo";
      const char* inc = lo ? "minimum" : "maximum";
      const char* exc = lo ? "exclusiveMinimum" : "exclusiveMaximum";
      const bool exclusive = s.contains(exc);
      REQUIRE((exclusive || s.contains(inc)));
      const double b = s[exclusive ? exc : inc].get<double>();
      const double step = b != 0 ? std::fabs(b) * 1e-9 : 1e-12;
      const double outward = lo ? -step : step;
      double inside = exclusive ? b - outward : b;
      if (auto o = inside_override.find({k.path, side}); o != inside_override.end()) inside = o->second;
      const double outside = exclusive ? b : b + outward;
      for (const bool in : {true, false}) {
        const double x = in ? inside : outside;
        json cfg = base;
        if (k.path == "orbit.true_anomaly_deg") erase_path(cfg, "orbit.mean_anomaly_deg");  // the alternative
        if (elem.empty()) {
          set_path(cfg, k.path, x);
        } else {
          json ref = shipped("case4000");
          const json* given = find_path(ref, k.path);  // else the schema's default (a key of an optional section)
          json arr = given ? *given : k.s.at("default");
          arr[0] = x;
          set_path(cfg, k.path, arr);
        }
        const std::string e = loader_error(cfg);
        const bool schema_ok = schema_errors(schema(), cfg).empty();
        INFO(k.path << elem << " = " << json(x).dump() << " (" << side << (in ? " inside" : " outside") << "): "
                    << (e.empty() ? "loader accepts" : e));
        if (in) {
          CHECK(e.empty());
          CHECK(schema_ok);
        } else {
          CHECK(e.find(k.path) != std::string::npos);
          CHECK(!schema_ok);
        }
      }
      ++bounds;
    }
  }
  CHECK(bounds >= 2 * 25);
}

TEST_CASE("wrong types, unknown keys and the anomaly alternatives are refused by both", "[schema]") {
  const json base = minimal_config();
  for (const auto& k : all_schema_keys()) {
    const std::string t = k.s.value("type", "");
    std::vector<json> wrong;
    if (t == "number") wrong = {json("1"), json(true)};
    if (t == "integer") wrong = {json("1"), json(100.5)};
    if (t == "string") wrong = {json(5), json(false)};
    if (t == "boolean") wrong = {json(1), json("true")};
    if (t == "array") wrong = {json(5), json::array({1, 2})};
    if (t == "object") wrong = {json(5), json::array()};
    for (const auto& w : wrong) {
      json cfg = base;
      if (k.path == "orbit.true_anomaly_deg") erase_path(cfg, "orbit.mean_anomaly_deg");  // the alternative
      set_path(cfg, k.path, w);
      INFO(k.path << " = " << w.dump());
      CHECK(loader_error(cfg).find(k.path) != std::string::npos);
      CHECK(!schema_errors(schema(), cfg).empty());
    }
    if (t == "object") {  // unknown keys (a typo must not pass silently)
      json cfg = base;
      if (!find_path(cfg, k.path)) set_path(cfg, k.path, json::object());
      set_path(cfg, k.path + ".zz_typo", 1);
      INFO(k.path << ".zz_typo");
      CHECK(loader_error(cfg).find("unknown key") != std::string::npos);
      CHECK(!schema_errors(schema(), cfg).empty());
    }
  }
  // Enumerations: the loader lists its choices when it refuses one; they are the schema's.
  for (const auto& k : all_schema_keys()) {
    if (!k.s.contains("enum")) continue;
    json cfg = base;
    set_path(cfg, k.path, "zz_not_a_choice");
    const std::string e = loader_error(cfg);
    INFO(k.path << ": " << e);
    std::set<std::string> listed, in_schema;
    const std::regex quoted("\"([^\"]*)\"");
    const auto from = e.find("one of ");
    REQUIRE(from != std::string::npos);
    const std::string tail = e.substr(from);
    for (auto it = std::sregex_iterator(tail.begin(), tail.end(), quoted); it != std::sregex_iterator(); ++it)
      listed.insert((*it)[1]);
    for (const auto& c : k.s["enum"]) in_schema.insert(c.get<std::string>());
    CHECK(listed == in_schema);
  }
  json top = base;
  top["zz_typo"] = 1;
  CHECK(loader_error(top).find("unknown key") != std::string::npos);
  CHECK(!schema_errors(schema(), top).empty());

  json both = base, neither = base;
  set_path(both, "orbit.true_anomaly_deg", 10.0);
  erase_path(neither, "orbit.mean_anomaly_deg");
  for (const json* c : {&both, &neither}) {
    CHECK(loader_error(*c).find("exactly one") != std::string::npos);
    CHECK(!schema_errors(schema(), *c).empty());
  }
  json bad_name = base;
  for (const char* n : {"a/b", ".hidden", "", "a\\b"}) {
    bad_name["name"] = n;
    INFO(n);
    CHECK(!loader_error(bad_name).empty());
    CHECK(!schema_errors(schema(), bad_name).empty());
  }
  json bad_epoch = base;
  for (const char* t : {"2022-06-04 11:00:00", "2022-6-04T11:00:00", "2022-06-04T11:00:00+01:00"}) {
    bad_epoch["epoch_utc"] = t;
    INFO(t);
    CHECK(!loader_error(bad_epoch).empty());
    CHECK(!schema_errors(schema(), bad_epoch).empty());
  }
}

TEST_CASE("the config reference is generated from the schema, and sunsim schema prints the schema", "[schema][cli]") {
  const testutil::CommandResult md = testutil::run_sunsim("schema --markdown");
  REQUIRE(md.status == 0);
  CHECK(md.out.find("| `orbit.semi_major_axis_km` | number | km | required (when `orbit.model` is `\"two_body\"`) | (6378.137, 1000000] |") !=
        std::string::npos);
  INFO("regenerate with: sunsim schema --markdown > docs/config-reference.md");
  CHECK(testutil::slurp(src + "/docs/config-reference.md") == md.out);
  const std::string readme = testutil::slurp(src + "/README.md");
  const std::string begin = "<!-- config-reference:begin -->", end = "<!-- config-reference:end -->";
  const auto b = readme.find(begin), e = readme.find(end);
  if (b != std::string::npos && e != std::string::npos && e > b) {
    const std::string pasted = trim(readme.substr(b + begin.size(), e - b - begin.size()));
    if (pasted.empty()) {
      WARN("README.md: the config-reference markers are empty (paste docs/config-reference.md between them)");
    } else {
      INFO("README.md between the config-reference markers must be `sunsim schema --markdown`");
      CHECK(pasted == trim(md.out));
    }
  }
  const testutil::CommandResult js = testutil::run_sunsim("schema");
  REQUIRE(js.status == 0);
  CHECK(js.out == testutil::slurp(src + "/schema/run-config.schema.json"));
}
