// test_regression.cpp — the regression anchor: the two assignment runs stay bit-identical whatever is added.
// Tag: [regression] (and [cli]: the real sunsim binary writes the files).
//
// 1. Each shipped config (configs/case4000.json, configs/case6000.json) run for its full 24 h gives, in the
//    42 columns the CSV had before the environment issue, exactly the same text (an FNV-1a 64-bit hash of those
//    fields of every data row, and the row count), and exactly the same summary values (every key of the stored
//    summary but wall_s). New columns and summary keys are appended after the old ones and are not compared.
// Source of the reference numbers: tests/data/regression/<case>.json, made from the outputs of `sunsim run` at
//   the commit its "what" field names (tests/data/regression/rebase.py). No tolerance: the runs are
//   deterministic (same binary, same inputs), and any change of a bit in the old columns is a change of the
//   assignment's results that must be deliberate (then re-base the references with rebase.py and say why, with
//   the largest difference per column, in the commit).
// 2. Every value of the summary of the version before any such change (the file's "before": 624aba4's outputs)
//    is the run's at the precision the README's Results table prints it, within half a unit of its last digit
//    (the performance issue's condition for a speed-up that changes last bits); the values it does not print,
//    exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"
#include "source_dir.hpp"

using namespace testutil;

namespace {
using testutil::src;

struct CsvDigest {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
  long rows = 0;
};

/// FNV-1a 64 over the first `ncols` comma-separated fields of each data row (each followed by '\n').
CsvDigest digest(const std::string& path, int ncols) {
  CsvDigest d;
  std::ifstream in(path);
  std::string line;
  auto eat = [&d](char c) {
    d.hash ^= static_cast<unsigned char>(c);
    d.hash *= 0x100000001b3ULL;
  };
  while (std::getline(in, line)) {  // the column names' line counts as a row, as in the reference
    if (!line.empty() && line[0] == '#') continue;
    int fields = 1;
    for (const char c : line) {
      if (c == ',' && ++fields > ncols) break;
      eat(c);
    }
    eat('\n');
    ++d.rows;
  }
  return d;
}
}  // namespace

TEST_CASE("regression (24 h): the assignment runs are bit-identical in their old columns and summary", "[regression][cli]") {
  for (const std::string name : {"case4000", "case6000"}) {
    const nlohmann::json ref = nlohmann::json::parse(slurp(src + "/tests/data/regression/" + name + ".json"));
    const std::string d = make_temp_dir();
    const CommandResult r = run_sunsim("run -q -c " + src + "/configs/" + name + ".json -o " + d);
    INFO(name << ": " << r.err);
    REQUIRE(r.status == 0);
    const CsvDigest got = digest(d + "/" + name + ".csv", ref.at("csv_columns").get<int>());
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(got.hash));
    CHECK(got.rows == ref.at("csv_rows").get<long>());
    CHECK(std::string(hex) == ref.at("csv_fnv1a64").get<std::string>());
    const nlohmann::json sum = nlohmann::json::parse(slurp(d + "/" + name + ".summary.json"));
    for (const auto& [key, value] : ref.at("summary").items()) {
      INFO("summary key " << key);
      REQUIRE(sum.contains(key));
      CHECK(sum.at(key) == value);
    }
    // 2. the version before, at the README's printed precision (its Results table): each value within half a
    //    unit of the last digit the table prints (event times 0.1 s; the others their significant digits), so
    //    that the table's text stands for both (at a rounding boundary it may print the other neighbour: case6000's
    //    final pointing error 5.133e-11 -> 5.152e-11 deg, printed 5.1e-11 -> 5.2e-11); the values it does not
    //    print, exactly.
    const std::map<std::string, int> digits = {  // > 0: significant digits; -1: one decimal
        {"t_acq_1deg_s", -1},          {"t_acq_0p1deg_s", -1},          {"t_first_0p01deg_s", -1},
        {"wheel_saturated_s", -1},     {"max_wheel_rpm", -1},           {"max_point_err_after_acq_deg", 4},
        {"max_point_err_hold_deg", 2}, {"final_point_err_deg", 2},      {"wheel_rpm_norm_6h", 3},
        {"wheel_rpm_norm_12h", 2},     {"wheel_rpm_norm_end", 2},       {"h_rw_norm_end_Nms", 2},
        {"max_wheel_overshoot_rpm", 2}, {"max_wheel_torque_Nm", 3},     {"max_dipole_Am2", 3}};
    for (const auto& [key, value] : ref.at("before").at("summary").items()) {
      INFO("summary key " << key << " against " << ref.at("before").at("what").get<std::string>());
      REQUIRE(sum.contains(key));
      const auto d = digits.find(key);
      if (d == digits.end()) {
        CHECK(sum.at(key) == value);
        continue;
      }
      const double before = value.get<double>(), now = sum.at(key).get<double>();
      const double unit = d->second < 0 ? 0.1 : std::pow(10.0, std::floor(std::log10(std::abs(before))) - d->second + 1);
      INFO("now " << now << ", before " << before << ", half a printed unit " << 0.5 * unit);
      CHECK(std::abs(now - before) <= 0.5 * unit);
    }
    for (const char* f : {".csv", ".summary.json", ".config.json"}) std::remove((d + "/" + name + f).c_str());
    ::rmdir(d.c_str());
  }
}
