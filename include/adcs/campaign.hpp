// campaign.hpp — a campaign file and its cases: Monte Carlo dispersions and parameter sweeps over a base run
// config. Case i's run config is a pure function of (campaign file, i): the base config with the case's values
// applied as `--set` overrides, then the run config's own gate (parse_run_config). A dispersed key is just a key
// path, so any key the run config has, or will have, is dispersible.
//
// Campaign file (JSON; the README's "Campaigns" section has every key):
//   name, base (a run config: a path relative to the campaign file, or inline), seed, cases (Monte Carlo),
//   dispersions {key path: distribution}, sweep {key path: [values]} with repeat, criteria {name: {metric:
//   [op, value], ...}}, outputs {case_csv, case_csv_interval_s, envelope_bins}, output_dir.
// Case order: with a sweep, the grid is the cartesian product of the sweep keys in sorted key order, the last key
//   varying fastest; case i is grid point i / repeat. Without one, cases = `cases`.
// Streams (random.hpp): case seed = case_seed(seed, i); the dispersion of key k draws from Rng::for_key(case
//   seed, k); dispersions are applied in sorted key order (the order of the file does not matter).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/dispersion.hpp"

namespace adcs {

/// One condition of a criterion: metric op value (op one of < <= > >= == !=). A metric that never happened
/// (summary -1) and a failed case meet no condition.
struct Condition {
  std::string metric, op;
  double value = 0;
};
struct Criterion {
  std::string name;
  std::vector<Condition> all;  // every one must hold
};

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // compact JSON text
};

struct CampaignOutputSettings {
  bool case_csv = false;           // keep each case's CSV (DIR/NAME.cases/NAME_NNNNNN.csv)
  double case_csv_interval_s = 0;  // s, the kept CSV's row interval (0: the base's output_interval_s)
  int envelope_bins = 240;         // time bins of the envelope
};

struct Campaign {
  std::string name;
  std::string origin;       // the campaign file's path ("" inline)
  std::string text;         // the campaign file's text
  std::string base_text;    // the base run config's text
  std::string base_origin;  // its path (relative keys such as orbit.tle_file are read from its folder)
  std::string data_dir;
  std::string output_dir = "out";
  std::uint64_t seed = 0;
  long cases = 0;  // total
  long repeat = 1;
  std::vector<std::string> set;         // "key.path=<JSON>": the base's fixed overrides (key "set"), sorted by key
  std::vector<Dispersion> dispersions;  // sorted by key
  std::vector<SweepAxis> sweep;         // sorted by key
  std::vector<Criterion> criteria;      // in name order
  CampaignOutputSettings outputs;
  RunConfig base;               // the base, resolved
  std::vector<std::string> metric_names;  // summary_metrics' names
  std::uint64_t fingerprint = 0;          // of text and base_text: a journal of another campaign is refused
};

/// Reads and checks a campaign file (ConfigError naming the key path, the value and what is allowed): unknown
/// keys or distributions, sigma < 0, lo >= hi, a dispersed key path that does not exist in the resolved base.
Campaign parse_campaign(const std::string& text, const std::string& origin, const std::string& data_dir);
Campaign load_campaign(const std::string& path, const std::string& data_dir);

struct CaseSpec {
  long index = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;  // "key.path=<JSON>", as `--set`
  std::vector<std::string> columns;    // one per case_columns() entry
};

/// The cases-table columns of the dispersed and swept values.
std::vector<std::string> case_columns(const Campaign& c);
/// Case i's values (no config parsed). Throws ConfigError for i outside [0, cases).
CaseSpec case_spec(const Campaign& c, long i);
/// Case i's run config: the base with its overrides, through parse_run_config (throws its ConfigError).
RunConfig case_config(const Campaign& c, const CaseSpec& spec);

}  // namespace adcs
