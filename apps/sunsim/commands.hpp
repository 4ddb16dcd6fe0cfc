// commands.hpp — the subcommands of the sunsim CLI. Each lives in its own cmd_<name>.cpp and registers itself
// on the top-level CLI11 app; its callback runs inside app.parse() and may throw the library's typed errors,
// which main.cpp turns into one line on stderr and an exit code (see exit codes below).
#pragma once
#include <CLI/CLI.hpp>
#include <csignal>
#include <string>
#include <vector>

namespace adcs {
struct RunConfig;
}

namespace sunsim {

/// Exit codes (documented in --help and the README).
enum Exit : int {
  exit_ok = 0,
  exit_failure = 1,     // anything unexpected
  exit_usage = 2,       // bad command line
  exit_config = 3,      // bad config or bad input values
  exit_data = 4,        // bad or missing data file / malformed stdin
  exit_numerical = 5,   // integrator failure, NaN
  exit_io = 6,          // output cannot be written
  exit_interrupted = 130,  // SIGINT (128 + 2); SIGTERM exits 143 (128 + 15)
};

/// Shared by all subcommands.
struct Context {
  std::string version;   // git description
  std::string data_dir;  // default folder of the coefficient tables
  bool quiet = false;
  bool verbose = false;
  int stop_signal = 0;   // set by a command stopped by SIGINT/SIGTERM: main exits 128 + it (130, 143)
};

void add_igrf_command(CLI::App& app, Context& ctx);
void add_sun_command(CLI::App& app, Context& ctx);
void add_propagate_command(CLI::App& app, Context& ctx);
void add_run_command(CLI::App& app, Context& ctx);
void add_report_command(CLI::App& app, Context& ctx);
void add_schema_command(CLI::App& app, Context& ctx);
void add_sgp4_command(CLI::App& app, Context& ctx);
void add_tle_command(CLI::App& app, Context& ctx);
void add_campaign_command(CLI::App& app, Context& ctx);

/// The signal number of a SIGINT/SIGTERM (0: none yet), polled by the loops of `run` and `campaign`.
extern volatile std::sig_atomic_t g_stop;
/// Installs the handler of SIGINT and SIGTERM: the first sets g_stop, a second one kills the process the default
/// way (common.cpp).
void catch_stop_signals();
/// 17 significant digits (std::to_chars, general): enough to round-trip a double.
void append_17g(std::string& out, double v);
std::string g17(double v);

/// The folder of the coefficient tables and why it was chosen (the search order is in paths.cpp).
struct DataDir {
  std::string path;
  std::string origin;  // "environment SUNSIM_DATA_DIR", "installed, beside the executable", "source tree", ...
};
DataDir find_data_dir();
/// A --config check: an existing file, or "-" for standard input.
CLI::Validator config_file_or_stdin();
/// adcs::load_run_config, or the config read from standard input when `path` is "-".
adcs::RunConfig load_config_arg(const std::string& path, const std::vector<std::string>& overrides,
                                const std::string& data_dir);

}  // namespace sunsim
