// test_cli.cpp — the `sunsim run` command through the real binary: outputs, exit codes, nothing half-written.
//
// 1. A short run writes the CSV, the summary and the resolved config, and nothing else (no .tmp left).
// 2. A bad config exits 3 with the key path in the message and leaves no output file.
// 3. `--print-config` prints a config that loads again to the same resolved config.
// 4. `propagate --config` takes the orbit of a run config: its first row is the run's t = 0 position.
// 5. Without a terminal there is no progress bar on stderr (only the end summary, and nothing with --quiet).
#include <catch2/catch.hpp>
#include <dirent.h>

#include <set>

#include "cli_util.hpp"
#include "source_dir.hpp"

using namespace testutil;

namespace {
using testutil::src;
using testutil::list_dir;
void remove_dir(const std::string& d) {
  for (const auto& f : list_dir(d)) std::remove((d + "/" + f).c_str());
  ::rmdir(d.c_str());
}
}  // namespace

TEST_CASE("a short run writes its three files and nothing else", "[cli]") {
  const std::string d = make_temp_dir();
  const CommandResult r = run_sunsim("run -c " + src + "/configs/case6000.json --set duration_s=20 -o " + d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(list_dir(d) == std::set<std::string>{"case6000.csv", "case6000.summary.json", "case6000.config.json"});
  const std::string csv = slurp(d + "/case6000.csv");
  CHECK(csv.find("\nt_s,nu_deg,") != std::string::npos);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 11 + 21);  // 11 header lines, t = 0 .. 20 s at 1 Hz
  CHECK(slurp(d + "/case6000.summary.json").find("\"t_acq_1deg_s\"") != std::string::npos);
  CHECK(r.err.find("case6000: 20 s simulated") != std::string::npos);  // the end summary
  CHECK(r.err.find('\r') == std::string::npos);                        // no progress bar: not a terminal
  remove_dir(d);
}

TEST_CASE("a bad config exits 3, names the key and writes nothing", "[cli]") {
  const std::string d = make_temp_dir();
  const CommandResult r =
      run_sunsim("run -c " + src + "/configs/case4000.json --set wheels.max_torque_Nm=-1 -o " + d);
  CHECK(r.status == 3);
  CHECK(r.err.find("wheels.max_torque_Nm") != std::string::npos);
  CHECK(list_dir(d).empty());
  const CommandResult q = run_sunsim("run -c " + src + "/configs/case4000.json --quiet --set duration_s=1 -o " + d);
  CHECK(q.status == 0);
  CHECK(q.err.empty());
  remove_dir(d);
}

TEST_CASE("print-config round-trips", "[cli]") {
  const std::string d = make_temp_dir();
  const CommandResult a = run_sunsim("--config " + src + "/configs/case4000.json --print-config --set duration_s=60");
  REQUIRE(a.status == 0);
  { std::ofstream(d + "/resolved.json") << a.out; }
  const CommandResult b = run_sunsim("run --config " + d + "/resolved.json --print-config");
  REQUIRE(b.status == 0);
  CHECK(a.out.find("\"duration_s\": 60.0") != std::string::npos);
  CHECK(a.out == b.out);  // the name is explicit in the resolved config, so it does not follow the file name
  remove_dir(d);
}

TEST_CASE("propagate --config takes the run's orbit", "[cli][orbit]") {
  const CommandResult p = run_sunsim("propagate --config " + src + "/configs/case4000.json --times 0,60");
  REQUIRE(p.status == 0);
  const std::string d = make_temp_dir();
  const CommandResult r = run_sunsim("run -q -c " + src + "/configs/case4000.json --set duration_s=60 -o " + d);
  REQUIRE(r.status == 0);
  const std::string csv = slurp(d + "/case4000.csv");
  // the t = 0 rows: the same orbit gives the same position, to the last digit
  const auto row0 = csv.substr(csv.find("\n0,") + 1);
  const std::string run_r = row0.substr(0, row0.find('\n'));
  const std::string prop_r = p.out.substr(p.out.find("\n0,") + 1);
  // run: t_s,nu_deg,r_i_x_m,...; propagate: t_s,r_i_x_m,... -> compare the position fields
  auto field = [](const std::string& line, int k) {
    std::size_t pos = 0;
    for (int i = 0; i < k; ++i) pos = line.find(',', pos) + 1;
    return line.substr(pos, line.find(',', pos) - pos);
  };
  for (int k = 0; k < 3; ++k) CHECK(field(run_r, 2 + k) == field(prop_r, 1 + k));
  remove_dir(d);
}
