// test_cli_conventions.cpp — the habits of the sunsim command line, through the real binary.
//
// 1. --version prints "sunsim <major.minor.patch>[-<git describe>]"; in a git checkout it carries the commit
//    (refreshed at build time, not configure time).
// 2. Every subcommand has its own --help (exit 0), and every --help ends with the exit codes.
// 3. `-` is standard input for --config (run, propagate): the same resolved config as from the file, a run
//    from stdin writes its files (named "run" when the config has no name).
// 4. The progress bar appears only on a terminal: without one, no '\r' on stderr (also with --verbose); under
//    a pseudo-terminal (script(1) from util-linux, skipped when absent) the bar with elapsed and remaining
//    time, then the end summary; --quiet removes both.
// 5. The end summary fits on one screen and names acquisition times, final error, wheel speed and wall time.
// 6. Usage errors exit 2; `sunsim` alone prints the help and exits 2.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

#include "cli_util.hpp"
#include "source_dir.hpp"

using namespace testutil;

namespace {
using testutil::src;
const std::string cfg4000 = src + "/configs/case4000.json";

/// The output of a shell command (stdout), empty on failure.
std::string shell(const std::string& cmd) {
  const std::string dir = make_temp_dir(), out = dir + "/out";
  const int rc = std::system((cmd + " >" + out + " 2>/dev/null").c_str());
  std::string text = rc == 0 ? slurp(out) : std::string();
  std::remove(out.c_str());
  ::rmdir(dir.c_str());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

void remove_tree(const std::string& d) { std::system(("rm -rf \"" + d + "\"").c_str()); }

std::vector<std::string> subcommands() {
  const CommandResult h = run_sunsim("--help");
  std::vector<std::string> names;
  const auto at = h.out.find("Subcommands:\n");
  if (at == std::string::npos) return names;
  std::istringstream in(h.out.substr(at + 13));
  std::string line;
  while (std::getline(in, line) && line.rfind("  ", 0) == 0) {
    std::istringstream w(line);
    std::string name;
    w >> name;
    names.push_back(name);
  }
  return names;
}
}  // namespace

TEST_CASE("sunsim --version names the version and, in a git checkout, the commit", "[cli]") {
  const CommandResult v = run_sunsim("--version");
  REQUIRE(v.status == 0);
  CHECK(std::regex_search(v.out, std::regex("^sunsim [0-9]+\\.[0-9]+\\.[0-9]+")));
  const std::string describe = shell("git -C \"" + src + "\" describe --always --tags");
  if (!describe.empty() && file_exists(src + "/.git")) {
    INFO("git describe: " << describe << "; rebuild if a commit happened since the build");
    CHECK(v.out.find("-" + describe) != std::string::npos);
  }
}

TEST_CASE("the version header follows git at build time and falls back to the project version", "[cli]") {
  if (shell("command -v git").empty() || shell("command -v cmake").empty()) {
    WARN("git or cmake not found: the version script is not tested");
    return;
  }
  // cmake/sunsim_version.cmake, as the sunsim_version target runs it at every build, on a scratch repository.
  const std::string d = make_temp_dir(), repo = d + "/repo", header = d + "/v.hpp";
  const std::string script = "cmake -DSOURCE_DIR=" + repo + " -DOUTPUT=" + header +
                             " -DPROJECT_VERSION=9.8.7 -DGIT_EXECUTABLE=git -P " + src + "/cmake/sunsim_version.cmake";
  const std::string git = "git -C " + repo + " -c user.name=t -c user.email=t@t ";
  REQUIRE(std::system(("mkdir " + repo + " && " + script).c_str()) == 0);
  CHECK(slurp(header).find("#define SUNSIM_VERSION \"9.8.7\"") != std::string::npos);  // not a git checkout
  REQUIRE(std::system(("git init -q " + repo + " && " + git + "commit -q --allow-empty -m a").c_str()) == 0);
  REQUIRE(std::system(script.c_str()) == 0);
  const std::string first = shell(git + "rev-parse --short HEAD");
  CHECK(slurp(header).find("\"9.8.7-" + first) != std::string::npos);
  const std::string stamp = shell("stat -c %Y.%y " + header);
  REQUIRE(std::system(script.c_str()) == 0);
  CHECK(shell("stat -c %Y.%y " + header) == stamp);  // unchanged description: the header is not rewritten
  REQUIRE(std::system((git + "commit -q --allow-empty -m b && " + script).c_str()) == 0);
  const std::string second = shell(git + "rev-parse --short HEAD");
  CHECK(second != first);
  CHECK(slurp(header).find("\"9.8.7-" + second) != std::string::npos);  // a new commit: a new version
  remove_tree(d);
}

TEST_CASE("every subcommand has its --help, and every --help ends with the exit codes", "[cli]") {
  const auto names = subcommands();
  REQUIRE(names.size() >= 6);  // run igrf sun propagate report schema
  CHECK(std::find(names.begin(), names.end(), "schema") != names.end());
  std::vector<std::string> all = {""};
  all.insert(all.end(), names.begin(), names.end());
  for (const auto& n : all) {
    INFO("sunsim " << n << " --help");
    const CommandResult h = run_sunsim(n + " --help");
    CHECK(h.status == 0);
    CHECK(h.out.find("Exit codes: 0 ok") != std::string::npos);
    CHECK(h.out.find("130 interrupted") != std::string::npos);
    if (!n.empty()) CHECK(h.out.find("Usage: sunsim " + n) != std::string::npos);
  }
  const CommandResult top = run_sunsim("--help");
  CHECK(top.out.find("Data folder (IGRF tables): ") != std::string::npos);
  CHECK(top.out.find("SUNSIM_DATA_DIR") != std::string::npos);
}

TEST_CASE("run --config - reads the config from stdin", "[cli]") {
  const std::string text = slurp(cfg4000);
  const CommandResult file = run_sunsim("run --config " + cfg4000 + " --print-config");
  const CommandResult in = run_sunsim("run --config - --print-config", text);
  REQUIRE(file.status == 0);
  REQUIRE(in.status == 0);
  CHECK(in.out == file.out);

  // Without a name the run from stdin is called "run".
  std::string unnamed = text;
  unnamed.erase(unnamed.find("\"name\": \"case4000\","), std::string("\"name\": \"case4000\",").size());
  const std::string d = make_temp_dir();
  const CommandResult r = run_sunsim("run -q -c - --set duration_s=2 -o " + d, unnamed);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(file_exists(d + "/run.csv"));
  CHECK(file_exists(d + "/run.summary.json"));
  CHECK(file_exists(d + "/run.config.json"));
  remove_tree(d);

  const CommandResult bad = run_sunsim("run -c -", "{\"epoch_utc\": 3");
  CHECK(bad.status == 3);
  CHECK(bad.err.find("<stdin>") != std::string::npos);

  const CommandResult p = run_sunsim("propagate --config - --times 0,60", text);
  CHECK(p.status == 0);
  CHECK(p.out.rfind("t_s,r_i_x_m,", 0) == 0);

  const CommandResult missing = run_sunsim("run -c /nonexistent/config.json");
  CHECK(missing.status == 2);
}

TEST_CASE("no progress bar without a terminal, and the end summary fits on one screen", "[cli]") {
  const std::string d = make_temp_dir();
  const CommandResult r = run_sunsim("run -v -c " + cfg4000 + " --set duration_s=30 -o " + d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find('\r') == std::string::npos);
  CHECK(r.err.find("elapsed") == std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') <= 12);
  for (const char* s : {"s simulated in", "s wall", "pointing < 1 deg from", "< 0.1 deg from", "final error",
                        "wheel speed: max", "RPM", "outputs: "})
    CHECK(r.err.find(s) != std::string::npos);
  CHECK(r.err.find("never") != std::string::npos);  // 30 s is too short to acquire: said in words, not "-1"
  remove_tree(d);
}

TEST_CASE("on a terminal the progress bar shows elapsed and remaining time", "[cli]") {
  if (shell("command -v script").empty()) {
    WARN("script(1) not found (util-linux / bsdutils): the terminal case is not tested");
    return;
  }
  const std::string d = make_temp_dir();
  const std::string run = std::string(SUNSIM_BINARY) + " run -c " + cfg4000 + " --set duration_s=20 -o " + d;
  // script runs the command on a pseudo-terminal; its stdout carries what the command wrote to the terminal.
  const std::string tty = shell("script -q -e -c \"" + run + "\" /dev/null </dev/null");
  INFO(tty);
  CHECK(tty.find('\r') != std::string::npos);
  CHECK(tty.find("elapsed") != std::string::npos);
  CHECK(tty.find("remaining") != std::string::npos);
  CHECK(tty.find("100%") != std::string::npos);
  CHECK(tty.find("case4000: 20 s simulated") != std::string::npos);  // the summary after the bar
  const std::string quiet = shell("script -q -e -c \"" + run + " --quiet\" /dev/null </dev/null");
  CHECK(quiet.find("elapsed") == std::string::npos);
  CHECK(quiet.find("simulated") == std::string::npos);
  remove_tree(d);
}

TEST_CASE("usage errors exit 2, and no subcommand prints the help", "[cli]") {
  const CommandResult none = run_sunsim("");
  CHECK(none.status == 2);
  CHECK(none.err.find("Usage: sunsim") != std::string::npos);
  CHECK(run_sunsim("no-such-command").status == 2);
  CHECK(run_sunsim("run --no-such-flag -c " + cfg4000).status == 2);
}
