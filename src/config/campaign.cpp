// config/campaign.cpp — the campaign file's reader (campaign.hpp) and the campaign.json writer: every key
// checked, errors naming the key path, the value and what is allowed; distributions checked before any case runs.
#include "adcs/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "adcs/campaign_run.hpp"
#include "adcs/error.hpp"
#include "adcs/statistics.hpp"
#include "config/reader.hpp"
#include "config/sections.hpp"

namespace adcs {
using nlohmann::json;
using namespace config_detail;

namespace {

const char* const known_distributions =
    "normal(mean, sigma), truncnormal(mean, sigma, lo, hi), uniform(lo, hi), scale_normal(sigma), "
    "scale_uniform(lo, hi), choice([v, ...]), random_attitude(), random_direction(), random_vector(<magnitude "
    "distribution>), inertia(lo, hi, axis_sigma_deg), epoch_uniform(\"start\", \"end\")";

[[noreturn]] void bad(const std::string& key, const std::string& text, const std::string& why) {
  throw ConfigError(key + ": " + text + ": " + why);
}

/// A distribution from {"name": [args]} or "name(args)".
Distribution parse_distribution(const json& v, const std::string& key) {
  std::string name;
  json args;
  Distribution d;
  d.text = show(v);
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    const auto open = s.find('(');
    if (open == std::string::npos || s.empty() || s.back() != ')')
      bad(key, d.text, std::string("not a distribution; allowed: ") + known_distributions);
    name = s.substr(0, open);
    name.erase(std::remove(name.begin(), name.end(), ' '), name.end());
    const std::string inner = s.substr(open + 1, s.size() - open - 2);
    if (name == "random_vector") {
      args = json(inner);
    } else {
      try {
        args = json::parse("[" + inner + "]");
      } catch (const json::exception&) {
        bad(key, d.text, "the arguments are not a JSON list of values");
      }
    }
  } else if (v.is_object() && v.size() == 1) {
    name = v.begin().key();
    args = v.begin().value();
  } else {
    bad(key, d.text, std::string("not a distribution; allowed: ") + known_distributions +
                         ", written \"normal(0, 0.1)\" or {\"normal\": [0, 0.1]}");
  }
  d.text = name + "(" + (args.is_array() ? show(args).substr(1, show(args).size() - 2) : show(args)) + ")";
  const auto nums = [&](std::size_t n, const char* names) {
    if (!args.is_array() || args.size() != n)
      bad(key, d.text, std::string("takes ") + std::to_string(n) + " numbers (" + names + ")");
    for (const auto& a : args) {
      if (!a.is_number() || !std::isfinite(a.get<double>()))
        bad(key, d.text, std::string("takes ") + std::to_string(n) + " finite numbers (" + names + ")");
      d.p.push_back(a.get<double>());
    }
  };
  if (name == "normal") {
    d.kind = DistKind::normal;
    nums(2, "mean, sigma");
    if (d.p[1] < 0) bad(key, d.text, "sigma " + show_num(d.p[1]) + " is not allowed; must be >= 0");
  } else if (name == "truncnormal") {
    d.kind = DistKind::truncnormal;
    nums(4, "mean, sigma, lo, hi");
    if (!(d.p[1] > 0)) bad(key, d.text, "sigma " + show_num(d.p[1]) + " is not allowed; must be > 0");
    if (!(d.p[2] < d.p[3]))
      bad(key, d.text, "lo " + show_num(d.p[2]) + " >= hi " + show_num(d.p[3]) + " is not allowed; must be lo < hi");
    const double mass = 0.5 * (std::erfc((d.p[2] - d.p[0]) / (d.p[1] * std::sqrt(2.0))) -
                               std::erfc((d.p[3] - d.p[0]) / (d.p[1] * std::sqrt(2.0))));
    if (!(mass >= 1e-3))
      bad(key, d.text, "[lo, hi] holds " + show_num(mass) + " of the normal's probability; must hold at least 1e-3");
  } else if (name == "uniform" || name == "scale_uniform") {
    d.kind = name == "uniform" ? DistKind::uniform : DistKind::scale_uniform;
    nums(2, "lo, hi");
    if (!(d.p[0] < d.p[1]))
      bad(key, d.text, "lo " + show_num(d.p[0]) + " >= hi " + show_num(d.p[1]) + " is not allowed; must be lo < hi");
  } else if (name == "scale_normal") {
    d.kind = DistKind::scale_normal;
    nums(1, "sigma");
    if (d.p[0] < 0) bad(key, d.text, "sigma " + show_num(d.p[0]) + " is not allowed; must be >= 0");
  } else if (name == "choice") {
    d.kind = DistKind::choice;
    json list = args;
    if (list.is_array() && list.size() == 1 && list[0].is_array()) list = list[0];  // choice([a, b])
    if (!list.is_array() || list.empty()) bad(key, d.text, "takes a non-empty list of values");
    for (const auto& c : list) d.choices.push_back(c.dump());
  } else if (name == "random_attitude" || name == "random_direction") {
    d.kind = name == "random_attitude" ? DistKind::random_attitude : DistKind::random_direction;
    if (!(args.is_array() && args.empty()) && !args.is_null()) bad(key, d.text, "takes no arguments");
  } else if (name == "random_vector") {
    d.kind = DistKind::random_vector;
    json inner = args;
    if (inner.is_array() && inner.size() == 1) inner = inner[0];
    d.magnitude = std::make_shared<Distribution>(parse_distribution(inner, key + " (magnitude)"));
    const DistKind m = d.magnitude->kind;
    if (m != DistKind::normal && m != DistKind::truncnormal && m != DistKind::uniform)
      bad(key, d.text, "the magnitude must be normal, truncnormal or uniform");
  } else if (name == "inertia") {
    d.kind = DistKind::inertia;
    nums(3, "lo, hi, axis_sigma_deg");
    if (!(d.p[0] > 0 && d.p[0] < d.p[1]))
      bad(key, d.text, "the factors [" + show_num(d.p[0]) + ", " + show_num(d.p[1]) +
                           "] are not allowed; must be 0 < lo < hi");
    if (!(d.p[2] >= 0 && d.p[2] <= 180))
      bad(key, d.text, "axis_sigma_deg " + show_num(d.p[2]) + " is not allowed; must be in [0, 180]");
  } else if (name == "epoch_uniform") {
    d.kind = DistKind::epoch_uniform;
    if (!args.is_array() || args.size() != 2 || !args[0].is_string() || !args[1].is_string())
      bad(key, d.text, "takes two UTC instants (\"start\", \"end\")");
    JulianDate a, b;
    try {
      a = utc_to_jd(parse_utc(args[0].get<std::string>()));
      b = utc_to_jd(parse_utc(args[1].get<std::string>()));
    } catch (const ConfigError& e) {
      bad(key, d.text, e.what());
    }
    d.epoch_lo = a;
    d.epoch_span = ((b.day - a.day) + (b.frac - a.frac)) * 86400.0;
    if (!(d.epoch_span >= 1)) bad(key, d.text, "start must be at least 1 s before end");
  } else {
    bad(key, d.text, "unknown distribution \"" + printable(name) + "\"; allowed: " + known_distributions);
  }
  return d;
}

/// The value at a key path of the resolved base, or null with `why` set.
const json* lookup(const json& root, const std::string& path, std::string& why) {
  const json* node = &root;
  std::size_t start = 0;
  std::string walked;
  for (;;) {
    const auto dot = path.find('.', start);
    const std::string k = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || k.empty() || !node->contains(k)) {
      std::string keys;
      if (node->is_object())
        for (const auto& [name, v] : node->items()) keys += (keys.empty() ? "" : ", ") + name;
      why = "\"" + printable(path) + "\" does not exist in the base config (resolved with its defaults)" +
            (node->is_object() ? "; keys " + (walked.empty() ? std::string("at the top") : "under " + walked) +
                                     ": " + keys
                               : "; " + walked + " is not an object");
      return nullptr;
    }
    node = &(*node)[k];
    walked += (walked.empty() ? "" : ".") + k;
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

/// The numbers and shape of a base value; false when it is not a number, an array of numbers or a matrix.
bool numeric_shape(const json& v, std::vector<double>& out, int& rows, int& cols) {
  out.clear();
  rows = cols = 0;
  if (v.is_number()) {
    out.push_back(v.get<double>());
    return true;
  }
  if (!v.is_array() || v.empty()) return false;
  rows = static_cast<int>(v.size());
  if (v[0].is_array()) {
    cols = static_cast<int>(v[0].size());
    if (cols == 0) return false;
    for (const auto& r : v) {
      if (!r.is_array() || static_cast<int>(r.size()) != cols) return false;
      for (const auto& x : r) {
        if (!x.is_number()) return false;
        out.push_back(x.get<double>());
      }
    }
    return true;
  }
  for (const auto& x : v) {
    if (!x.is_number()) return false;
    out.push_back(x.get<double>());
  }
  return true;
}

long integer(ObjectReader& o, const std::string& k, double lo, double hi, const double* dflt) {
  const std::string allowed = "an integer in [" + show_num(lo) + ", " + show_num(hi) + "]";
  const double v = o.number(k, lo, hi, allowed, dflt);
  if (v != std::floor(v)) ObjectReader::fail(o.key_path(k), json(v), allowed);
  return static_cast<long>(v);
}

/// Keys a campaign cannot vary: the case's name and folder are the campaign's, and one duration for the envelope.
bool fixed_key(const std::string& k, std::string& why) {
  if (k == "name" || k == "output_dir") why = "set by the campaign for each case";
  else if (k == "duration_s" || k == "control_rate_hz" || k == "output_interval_s")
    why = "the envelope's time bins need one time grid for every case; change it in the base";
  else return false;
  return true;
}

}  // namespace

Campaign parse_campaign(const std::string& text, const std::string& origin, const std::string& data_dir) {
  Campaign c;
  c.origin = origin;
  c.text = text;
  c.data_dir = data_dir;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    std::string w = e.what();
    if (const auto p = w.find("] "); p != std::string::npos) w = w.substr(p + 2);
    throw ConfigError(origin + ": not valid JSON: " + w);
  }
  std::string dir;
  if (const auto slash = origin.find_last_of('/'); slash != std::string::npos) dir = origin.substr(0, slash + 1);
  json resolved;
  const json empty = json::object();
  try {
    ObjectReader top(root, "", resolved);
    c.name = top.string("name", nullptr);
    if (c.name.empty() || c.name.size() > 80 || c.name[0] == '.' || c.name[0] == '-' ||
        c.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") !=
            std::string::npos)
      ObjectReader::fail("name", json(c.name), "must be 1 to 80 of A-Z a-z 0-9 . _ - (a portable file name), not "
                                               "starting with '.' or '-'");
    (void)top.string("description", std::string());
    c.output_dir = top.string("output_dir", std::string("out"));
    const double max_seed = 9007199254740992.0;  // 2^53: every integer up to it is exact in JSON's doubles
    c.seed = static_cast<std::uint64_t>(integer(top, "seed", 0, max_seed, nullptr));
    // base: a path relative to the campaign file, or inline
    top.resolve("base", json());
    if (!top.has("base")) top.missing("base", "a run config: a path relative to the campaign file, or an object");
    const json& base = top.given("base");
    if (base.is_string()) {
      const std::string p = base.get<std::string>();
      c.base_origin = !p.empty() && p[0] == '/' ? p : dir + p;
      std::ifstream in(c.base_origin);
      if (!in) ObjectReader::fail("base", base, "cannot open \"" + c.base_origin + "\"; must be a run config file "
                                                "(a path relative to the campaign file) or an inline object");
      std::stringstream ss;
      ss << in.rdbuf();
      c.base_text = ss.str();
    } else if (base.is_object()) {
      c.base_text = base.dump(2);
      c.base_origin = origin;  // relative keys of an inline base are read from the campaign file's folder
    } else {
      ObjectReader::fail("base", base, "must be a run config: a path relative to the campaign file, or an object");
    }
    // set: fixed overrides of the base for every case (as --set), e.g. environment_interval_s
    std::vector<std::string> set_keys;
    {
      ObjectReader st = top.object("set", true);
      for (const auto& [key, v] : (top.has("set") ? top.given("set") : empty).items()) {
        st.resolve(key, v);
        if (key == "name" || key == "output_dir")
          ObjectReader::fail("set." + key, v, "\"" + key + "\" cannot be set: set by the campaign for each case");
        if (v.is_object())
          ObjectReader::fail("set." + key, v, "must be one key's value (a number, string, boolean or array), not an "
                                              "object: set each key path inside it");
        set_keys.push_back(key);
        c.set.push_back(key + "=" + v.dump());
      }
      st.finish();
    }
    try {
      c.base = parse_run_config(c.base_text, c.base_origin, {}, data_dir);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("base: ") + e.what());
    }
    if (!c.set.empty()) {  // the base is fine: an error now is the set's
      try {
        c.base = parse_run_config(c.base_text, c.base_origin, c.set, data_dir);
      } catch (const ConfigError& e) {
        throw ConfigError(std::string("set: ") + e.what());
      }
    }
    const json base_resolved = json::parse(c.base.resolved_json);
    for (const auto& m : summary_metrics(Summary{}, c.base.scenario)) c.metric_names.push_back(m.name);

    // dispersions
    ObjectReader disp = top.object("dispersions", true);
    for (const auto& [key, v] : (top.has("dispersions") ? top.given("dispersions") : empty).items()) {
      disp.resolve(key, v);
      const std::string kp = "dispersions." + key;
      std::string why;
      if (fixed_key(key, why)) ObjectReader::fail(kp, v, "\"" + key + "\" cannot be dispersed: " + why);
      Dispersion d;
      d.key = key;
      d.dist = parse_distribution(v, kp);
      const json* bv = lookup(base_resolved, key, why);
      if (!bv) throw ConfigError(kp + ": " + why);
      const DistKind k = d.dist.kind;
      const bool numeric = numeric_shape(*bv, d.base, d.rows, d.cols);
      auto shape_fail = [&](const std::string& need) {
        throw ConfigError(kp + ": " + d.dist.text + " needs " + need + "; the base's value is " + show(*bv));
      };
      if (k == DistKind::random_attitude) {
        if (!bv->is_object() || !bv->contains("yaw_deg") || !bv->contains("pitch_deg") || !bv->contains("roll_deg"))
          shape_fail("an object with yaw_deg, pitch_deg and roll_deg (e.g. \"attitude\")");
      } else if (k == DistKind::random_direction || k == DistKind::random_vector) {
        if (!numeric || d.rows != 3 || d.cols != 0) shape_fail("an array of 3 numbers");
      } else if (k == DistKind::inertia) {
        if (!numeric || d.rows != 3 || d.cols != 3) shape_fail("a 3 x 3 matrix");
      } else if (k == DistKind::epoch_uniform) {
        if (!bv->is_string()) shape_fail("a UTC instant (a string)");
      } else if (k != DistKind::choice) {
        if (!numeric) shape_fail("a number, an array of numbers or a matrix of numbers");
      }
      c.dispersions.push_back(std::move(d));
    }
    std::sort(c.dispersions.begin(), c.dispersions.end(),
              [](const Dispersion& a, const Dispersion& b) { return a.key < b.key; });
    {  // two dispersions must not write the same key (or one inside the other)
      std::vector<std::pair<std::string, std::string>> written;  // key written, dispersion
      for (const auto& d : c.dispersions) {
        if (d.dist.kind == DistKind::random_attitude) {
          for (const char* sub : {".yaw_deg", ".pitch_deg", ".roll_deg"}) written.push_back({d.key + sub, d.key});
        } else {
          written.push_back({d.key, d.key});
        }
      }
      for (const auto& [a, da] : written)
        for (const auto& [b, db] : written)
          if (da != db && (a == b || b.rfind(a + ".", 0) == 0))
            throw ConfigError("dispersions." + db + ": overlaps dispersions." + da + " (both set " + b +
                              "); disperse a key once");
      for (const auto& k : set_keys)  // a set key is not dispersed (the keys a dispersion writes)
        for (const auto& [a, da] : written)
          if (a == k || a.rfind(k + ".", 0) == 0 || k.rfind(a + ".", 0) == 0)
            throw ConfigError("dispersions." + da + ": also set (set." + k + "); set or disperse a key, not both");
    }
    // sweep
    ObjectReader sw = top.object("sweep", true);
    long grid = 1;
    for (const auto& [key, v] : (top.has("sweep") ? top.given("sweep") : empty).items()) {
      sw.resolve(key, v);
      const std::string kp = "sweep." + key;
      std::string why;
      if (fixed_key(key, why)) ObjectReader::fail(kp, v, "\"" + key + "\" cannot be swept: " + why);
      if (!v.is_array() || v.empty()) ObjectReader::fail(kp, v, "must be a non-empty list of values");
      if (!lookup(base_resolved, key, why)) throw ConfigError(kp + ": " + why);
      for (const auto& d : c.dispersions)
        if (d.key == key || d.key.rfind(key + ".", 0) == 0 || key.rfind(d.key + ".", 0) == 0)
          throw ConfigError(kp + ": also dispersed (dispersions." + d.key + "); sweep or disperse a key, not both");
      for (const auto& k : set_keys)
        if (k == key || k.rfind(key + ".", 0) == 0 || key.rfind(k + ".", 0) == 0)
          throw ConfigError(kp + ": also set (set." + k + "); set or sweep a key, not both");
      SweepAxis a;
      a.key = key;
      for (const auto& x : v) a.values.push_back(x.dump());
      grid *= static_cast<long>(v.size());
      if (grid > 10000000L) ObjectReader::fail(kp, v, "the grid would exceed 1e7 points");
      c.sweep.push_back(std::move(a));
    }
    sw.finish();
    std::sort(c.sweep.begin(), c.sweep.end(), [](const SweepAxis& a, const SweepAxis& b) { return a.key < b.key; });
    const double one = 1;
    if (!c.sweep.empty()) {
      c.repeat = integer(top, "repeat", 1, 1e6, &one);
      if (top.has("cases"))
        ObjectReader::fail("cases", top.given("cases"),
                           "not allowed with a sweep (the cases are the grid's points times repeat)");
      c.cases = grid * c.repeat;
      if (c.cases > 10000000L) ObjectReader::fail("repeat", json(c.repeat), "the campaign would exceed 1e7 cases");
    } else {
      if (top.has("repeat")) ObjectReader::fail("repeat", top.given("repeat"), "only with a sweep");
      c.cases = integer(top, "cases", 1, 1e7, nullptr);
    }

    // criteria
    ObjectReader cr = top.object("criteria", true);
    for (const auto& [name, v] : (top.has("criteria") ? top.given("criteria") : empty).items()) {
      cr.resolve(name, v);
      const std::string kp = "criteria." + name;
      if (!v.is_object() || v.empty())
        ObjectReader::fail(kp, v, "must be an object of conditions, e.g. {\"t_acq_1deg_s\": [\"<\", 3600]}");
      Criterion crit;
      crit.name = name;
      for (const auto& [metric, cond] : v.items()) {
        const std::string mk = kp + "." + metric;
        if (std::find(c.metric_names.begin(), c.metric_names.end(), metric) == c.metric_names.end()) {
          std::string list;
          for (const auto& m : c.metric_names) list += (list.empty() ? "" : ", ") + m;
          throw ConfigError(mk + ": unknown metric; allowed: the summary's numbers: " + list);
        }
        const bool ok_form = cond.is_array() && cond.size() == 2 && cond[0].is_string() && cond[1].is_number();
        const std::string op = ok_form ? cond[0].get<std::string>() : "";
        if (!ok_form || (op != "<" && op != "<=" && op != ">" && op != ">=" && op != "==" && op != "!="))
          ObjectReader::fail(mk, cond, "must be [op, number] with op one of < <= > >= == !=");
        crit.all.push_back({metric, op, cond[1].get<double>()});
      }
      c.criteria.push_back(std::move(crit));
    }
    cr.finish();

    // outputs
    {
      ObjectReader o = top.object("outputs", true);
      c.outputs.case_csv = o.boolean("case_csv", false);
      const Scenario& sc = c.base.scenario;
      c.outputs.case_csv_interval_s = o.number("case_csv_interval_s", 0, 86400,
                                               "seconds in [0, 86400], a whole multiple of the base's control "
                                               "period (0: the base's output_interval_s)", 0.0);
      const double r = c.outputs.case_csv_interval_s / sc.output_dt;
      if (c.outputs.case_csv_interval_s > 0 && (std::fabs(r - std::round(r)) > 1e-6 || r < 1 - 1e-9))
        ObjectReader::fail("outputs.case_csv_interval_s", json(c.outputs.case_csv_interval_s),
                           "must be a whole multiple of the base's output_interval_s " + show_num(sc.output_dt) + " s");
      const double samples = std::floor(sc.duration / sc.output_dt + 1e-9);
      const double dflt_bins = std::min(240.0, samples);
      c.outputs.envelope_bins = static_cast<int>(integer(o, "envelope_bins", 1, std::max(1.0, samples), &dflt_bins));
      o.finish();
    }
    disp.finish();
    top.finish();
  } catch (const ConfigError& e) {
    throw ConfigError(origin + ": " + e.what());
  }
  c.fingerprint = fnv1a64(text + std::string(1, '\0') + c.base_text);
  return c;
}

Campaign load_campaign(const std::string& path, const std::string& data_dir) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open the campaign file \"" + path + "\"");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_campaign(ss.str(), path, data_dir);
}

namespace {

bool holds(const Condition& k, double v) {
  if (k.op == "<") return v < k.value;
  if (k.op == "<=") return v <= k.value;
  if (k.op == ">") return v > k.value;
  if (k.op == ">=") return v >= k.value;
  if (k.op == "==") return v == k.value;
  return v != k.value;
}

json stats_json(const MetricStats& s, long never) {
  json j;
  j["count"] = s.count;
  j["never"] = never;
  j["mean"] = s.mean;
  j["std"] = s.std;
  j["min"] = s.min;
  j["p1"] = s.p1;
  j["p5"] = s.p5;
  j["p50"] = s.p50;
  j["p95"] = s.p95;
  j["p99"] = s.p99;
  j["max"] = s.max;
  return j;
}

}  // namespace

std::string campaign_json(const Campaign& c, const std::vector<CaseResult>& results, const std::string& version) {
  json j;
  j["name"] = c.name;
  j["sunsim_version"] = version;
  try {
    j["campaign_file"] = json::parse(c.text);
  } catch (const json::exception&) {
    j["campaign_file"] = c.text;
  }
  j["base_config"] = json::parse(c.base.resolved_json);
  j["seed"] = c.seed;
  j["cases"] = c.cases;
  std::map<std::string, long> status;
  for (const auto& r : results) ++status[r.status];
  j["status"] = status;
  json metrics = json::object();
  for (std::size_t m = 0; m < c.metric_names.size(); ++m) {
    std::vector<double> v;
    long never = 0;
    for (const auto& r : results) {
      if (r.status != "ok") continue;
      if (r.metrics[m].happened) v.push_back(r.metrics[m].value);
      else ++never;
    }
    metrics[c.metric_names[m]] = stats_json(metric_stats(v), never);
  }
  j["metrics"] = metrics;
  json crits = json::object();
  for (const auto& k : c.criteria) {
    long pass = 0;
    for (const auto& r : results) {
      if (r.status != "ok") continue;
      bool all = true;
      for (const auto& cond : k.all) {
        const auto at = std::find(c.metric_names.begin(), c.metric_names.end(), cond.metric) - c.metric_names.begin();
        const MetricValue& mv = r.metrics[static_cast<std::size_t>(at)];
        all = all && mv.happened && holds(cond, mv.value);
      }
      pass += all ? 1 : 0;
    }
    const Proportion p = wilson_interval(pass, static_cast<long>(results.size()));
    json cj;
    json conds = json::object();
    for (const auto& cond : k.all) conds[cond.metric] = {cond.op, cond.value};
    cj["conditions"] = conds;
    cj["successes"] = p.successes;
    cj["trials"] = p.trials;
    cj["rate"] = p.rate;
    cj["wilson95"] = {p.lo, p.hi};
    crits[k.name] = cj;
  }
  j["criteria"] = crits;
  j["envelope"] = {{"file", c.name + ".envelope.csv"}, {"bins", c.outputs.envelope_bins}};
  return j.dump(2) + "\n";
}

}  // namespace adcs
