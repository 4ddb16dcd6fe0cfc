// test_gate.cpp — the input gate and the outputs, through the real binary (tests/cli_util.hpp): each class of bad
// input is refused before the run with its exit code and a one-line message naming the key, file or line, and no
// output file is left behind. The README's table "What the tool answers to bad input" lists the same cases.
//
// 1. Config: unknown key (with the nearest key), wrong type, range, physical sense (inertia, perigee, wheel
//    rotor), time grid, epoch (calendar, inside the IGRF table's range), duplicate keys, nesting, bad JSON,
//    --set syntax and values (exit 3).
// 2. Data: a bad coefficient table through `igrf --coeffs` and `run --set igrf.coeffs_file` (exit 4, file:line);
//    the igrf calculator's stdin (malformed line: exit 4 with its number; value out of range: exit 3).
// 3. Outputs: a folder that cannot be created or written is refused before the run (exit 6); a missing last folder
//    is created; a full disk is exit 6 and leaves nothing (the three files land together or not at all);
//    SIGINT / SIGTERM stop the run with 130 / 143 and remove the temporaries; a numerical failure
//    (quaternion drift, integrator giving up, a controller commanding NaN) stops with t and the reason (exit 5).
// 4. Determinism: two runs of one config write byte-identical CSV and resolved config, and summaries that differ
//    in wall_s only.
// 5. Fuzzing regressions: every input of fuzz/corpus/ (seeds and the crashes the fuzzers found) is accepted or
//    refused with the library's typed error.
#include <catch2/catch.hpp>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/controller.hpp"
#include "adcs/error.hpp"
#include "adcs/igrf.hpp"
#include "adcs/simulation.hpp"
#include "cli_util.hpp"
#include "sim_util.hpp"
#include "source_dir.hpp"

using namespace testutil;

namespace {
using testutil::src;
const std::string case4000 = src + "/configs/case4000.json";

/// Every entry of a folder but . and .. (dot files included: a leftover probe or temporary must show).
std::set<std::string> entries(const std::string& d) {
  std::set<std::string> out;
  if (DIR* dp = ::opendir(d.c_str())) {
    while (dirent* e = ::readdir(dp))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.insert(e->d_name);
    ::closedir(dp);
  }
  return out;
}

void remove_tree(const std::string& d) {
  for (const auto& f : entries(d)) {
    const std::string p = d + "/" + f;
    struct stat st {};
    if (::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      remove_tree(p);
    else
      std::remove(p.c_str());
  }
  ::rmdir(d.c_str());
}

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

/// A scratch folder with an empty output folder `out` in it, removed at the end of the test.
struct Scratch {
  std::string dir = make_temp_dir();
  std::string out = dir + "/out";
  Scratch() { ::mkdir(out.c_str(), 0755); }
  ~Scratch() { remove_tree(dir); }
  std::string file(const std::string& name, const std::string& text) const {
    write(dir + "/" + name, text);
    return dir + "/" + name;
  }
};

/// `sunsim run -c CONFIG -o OUT ARGS`: expects `code`, every piece of `want` in stderr, one line on stderr
/// and an empty output folder.
void refused(const Scratch& s, const std::string& config, const std::string& args, int code,
             const std::vector<std::string>& want) {
  const CommandResult r = run_sunsim("run -c " + config + " -o " + s.out + " " + args);
  INFO("args: " << args << "\nstderr: " << r.err);
  CHECK(r.status == code);
  for (const auto& w : want) CHECK_THAT(r.err, Catch::Contains(w));
  CHECK(lines(r.err) == 1);
  CHECK(entries(s.out).empty());
}

std::string table() { return slurp(src + "/data/igrf13coeffs.txt"); }

/// The table with line `n` (1-based) replaced by `text` (or removed when `text` is null).
std::string edit_line(const std::string& t, int n, const char* text) {
  std::istringstream in(t);
  std::string out, line;
  for (int k = 1; std::getline(in, line); ++k) {
    if (k == n) {
      if (text) out += std::string(text) + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

pid_t spawn_sunsim(const std::vector<std::string>& args, const std::string& err_path) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(SUNSIM_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SUNSIM_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}
}  // namespace

TEST_CASE("config gate: keys, types, ranges", "[gate]") {
  Scratch s;
  refused(s, case4000, "--set magnetorquers.k_mtq_1_s=-0.01", 3,
          {"magnetorquers.k_mtq_1_s: unknown key", "did you mean \"magnetorquers.k_mtr_1_s\"?"});
  refused(s, case4000, "--set duration=5", 3, {"duration: unknown key", "\"duration_s\""});
  refused(s, case4000, "--set wheels.max_speed_rpm='\"fast\"'", 3,
          {"wheels.max_speed_rpm: \"fast\" is not allowed; must be a number, RPM in (0, 100000]"});
  refused(s, case4000, "--set wheels.max_torque_Nm=0", 3, {"wheels.max_torque_Nm: 0", "(0, 10]"});
  refused(s, case4000, "--set orbit.eccentricity=1", 3, {"orbit.eccentricity: 1", "in [0, 1)"});
  refused(s, case4000, "--set orbit.eccentricity=-0.1", 3, {"orbit.eccentricity: -0.1", "in [0, 1)"});
  refused(s, case4000, "--set attitude.pitch_deg=91", 3, {"attitude.pitch_deg: 91", "[-90, 90]"});
  refused(s, case4000, "--set attitude.w_b_bi_rad_s=[0,0]", 3, {"attitude.w_b_bi_rad_s", "array of 3 numbers"});
  refused(s, case4000, "--set wheels.initial_speed_rpm=[0,0,5000]", 3,
          {"wheels.initial_speed_rpm[2]: 5000", "within +-max_speed_rpm"});
  refused(s, case4000, "--set integrator.max_steps=10.5", 3, {"integrator.max_steps: 10.5", "an integer"});
  refused(s, case4000, "--set integrator.method=euler", 3, {"integrator.method: \"euler\"", "\"cvode_adams\""});
  refused(s, case4000, "--set controller.compensate_mtq=1", 3, {"controller.compensate_mtq: 1", "true or false"});
  refused(s, case4000, "--set 'name=\"../x\"'", 3, {"name: \"../x\" is not allowed", "portable file name"});
  refused(s, case4000, "--set orbit.true_anomaly_deg=10", 3, {"orbit: give exactly one of", "both are present"});
  // output_dir "" (without -o, which overrides it): refused before anything is written anywhere
  const CommandResult r = run_sunsim("run -c " + case4000 + " --set 'output_dir=\"\"'");
  CHECK(r.status == 3);
  CHECK_THAT(r.err, Catch::Contains("output_dir: \"\" is not allowed"));
}

TEST_CASE("config gate: physical sense and the time grid", "[gate]") {
  Scratch s;
  refused(s, case4000, "--set 'spacecraft.inertia_kg_m2=[[310,1,0],[2,360,0],[0,0,530]]'", 3,
          {"spacecraft.inertia_kg_m2: not symmetric", "[0][1] = 1 but [1][0] = 2"});
  refused(s, case4000, "--set 'spacecraft.inertia_kg_m2=[[310,0,0],[0,-360,0],[0,0,530]]'", 3,
          {"spacecraft.inertia_kg_m2: not positive definite"});
  refused(s, case4000, "--set 'spacecraft.inertia_kg_m2=[[100,0,0],[0,100,0],[0,0,530]]'", 3,
          {"spacecraft.inertia_kg_m2: not a physical body", "triangle inequality"});
  refused(s, case4000, "--set 'spacecraft.inertia_kg_m2=[[1e300,0,0],[0,1e300,0],[0,0,1e300]]'", 3,
          {"spacecraft.inertia_kg_m2[0][0]: 1e+300", "|element| <= 1e9"});
  refused(s, case4000, "--set orbit.semi_major_axis_km=6500 --set orbit.eccentricity=0.1", 3,
          {"perigee radius", "inside the Earth"});
  refused(s, case4000, "--set 'spacecraft.inertia_kg_m2=[[0.01,0,0],[0,0.01,0],[0,0,0.01]]'", 3,
          {"wheels.rotor_inertia_kg_m2: 0.01911", "smallest principal moment 0.01 kg m^2"});
  refused(s, case4000, "--set output_interval_s=0.25", 3, {"output_interval_s: 0.25", "whole multiple"});
  refused(s, case4000, "--set duration_s=10.05", 3, {"duration_s: 10.05", "whole multiple"});
  refused(s, case4000, "--set duration_s=0.05", 3, {"duration_s: 0.05", "at least one control period"});
  refused(s, case4000, "--set control_rate_hz=5000", 3, {"control_rate_hz: 5000", "[0.1, 1000]"});
}

TEST_CASE("config gate: the epoch is a real instant inside the coefficient table", "[gate]") {
  Scratch s;
  refused(s, case4000, "--set epoch_utc=2022-02-30T00:00:00", 3, {"epoch_utc:", "day 30 is outside 1..28"});
  refused(s, case4000, "--set epoch_utc=2022-06-04T24:00:00", 3, {"epoch_utc:", "hour 24"});
  refused(s, case4000, "--set epoch_utc=yesterday", 3, {"epoch_utc:", "\"yesterday\""});
  refused(s, case4000, "--set epoch_utc=1890-01-01T00:00:00", 3,
          {"epoch_utc: \"1890-01-01T00:00:00.000Z\"", "before the table's first epoch", "1900.0000 to 2030.0000",
           "igrf13coeffs.txt"});
  refused(s, case4000, "--set epoch_utc=2031-01-01T00:00:00", 3, {"epoch_utc:", "after the table's last date"});
  refused(s, case4000, "--set epoch_utc=2029-12-31T00:00:00 --set duration_s=172800", 3,
          {"epoch_utc + duration_s:", "ends at \"2030-01-02T00:00:00.000Z\"", "after the table's last date"});
}

TEST_CASE("config gate: the JSON itself and --set", "[gate]") {
  Scratch s;
  const std::string good = slurp(case4000);
  refused(s, s.file("cut.json", good.substr(0, 200)), "", 3, {"cut.json: not valid JSON", "parse error"});
  refused(s, s.file("big.json", std::string(good).replace(good.find("86400"), 5, "1e999")), "", 3,
          {"big.json: not valid JSON", "number overflow"});
  const std::string twice = std::string(good).replace(good.find("\"max_torque_Nm\""), 0, "\"max_speed_rpm\": 1, ");
  refused(s, s.file("twice.json", twice), "", 3, {"twice.json: wheels.max_speed_rpm: duplicate key"});
  refused(s, s.file("list.json", "[1, 2]"), "", 3, {"list.json: the config: [1,2] is not allowed", "JSON object"});
  refused(s, s.file("deep.json", std::string(100, '[') + std::string(100, ']')), "", 3, {"nested deeper than"});
  refused(s, case4000, "--set wheels", 3, {"--set \"wheels\": expected key.path=value"});
  refused(s, case4000, "--set orbit..x=1", 3, {"empty key"});
  refused(s, case4000, "--set duration_s=1e999", 3, {"--set \"duration_s=1e999\"", "number overflow"});
  refused(s, case4000, "--set \"name=$(printf '\\377')\"", 3, {"not valid UTF-8"});
  // found by fuzz_config (fuzz/corpus/config/crash-utf8-key-in-override.bin): a key that is not UTF-8, under a key
  // whose type is then wrong, made the error message itself throw nlohmann's type_error (exit 1)
  refused(s, case4000, "--set \"name.$(printf '\\305')=1\"", 3, {"not valid UTF-8"});
  // the command line itself: exit 2 (usage)
  const CommandResult r = run_sunsim("run -c " + case4000 + " -o ''");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--output-dir") && Catch::Contains("must not be empty"));
  CHECK(run_sunsim("run -c " + s.dir + "/missing.json").status == 2);
  CHECK(run_sunsim("frobnicate").status == 2);
}

TEST_CASE("data gate: a bad coefficient table names the file and line", "[gate]") {
  Scratch s;
  const std::string t = table();
  struct Bad {
    const char* name;
    std::string text;
    std::vector<std::string> want;
  };
  const std::vector<Bad> bad = {
      {"truncated.txt", t.substr(0, 5000), {"truncated.txt:26: truncated row: expected 29 columns", "got 6"}},
      {"nonnumeric.txt", edit_line(t, 5, "g  1  0 -31543 x -31354 -31212 -31060 -30926 -30805 -30715 -30654 -30594 "
                                         "-30554 -30500 -30421 -30334 -30220 -30100 -29992 -29873 -29775 -29692 "
                                         "-29619.4 -29554.63 -29496.57 -29441.46 -29404.8 5.7"),
       {"nonnumeric.txt:5: non-numeric token 'x' in column 5 (epoch 1905.0)"}},
      {"duplicate.txt", edit_line(t, 6, "g  1  0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"),
       {"duplicate.txt:6: duplicate coefficient g 1 0 (first at line 5)"}},
      {"missing.txt", edit_line(t, 30, nullptr), {"missing.txt:198: end of table without coefficient g 5 1"}},
      {"layout.txt", slurp(case4000), {"layout.txt:", "without a header line", "(wrong layout)"}},
      {"degree.txt", edit_line(t, 5, "g 14 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"),
       {"degree.txt:5: degree n = 14 outside 1..13"}},
      {"header.txt", edit_line(t, 4, "g/h n m 1900.0 1905.0"), {"header.txt:4: last header column '1905.0'",
                                                                "is not an SV label"}},
  };
  for (const Bad& b : bad) {
    const std::string path = s.file(b.name, b.text);
    const CommandResult r = run_sunsim("igrf --coeffs " + path, "2022.5 1 500 45 10\n");
    INFO(b.name << ": " << r.err);
    CHECK(r.status == 4);
    CHECK(r.out.empty());
    CHECK(lines(r.err) == 1);
    for (const auto& w : b.want) CHECK_THAT(r.err, Catch::Contains(w));
    // the same table through a run: refused before anything is written
    refused(s, case4000, "--set 'igrf.coeffs_file=\"" + path + "\"'", 4, {"igrf: " + path});
  }
  refused(s, case4000, "--set 'igrf.coeffs_file=\"" + s.dir + "/none.txt\"'", 4,
          {"cannot open coefficient table '" + s.dir + "/none.txt'"});
  refused(s, case4000, "--set 'igrf.coeffs_file=\"" + s.dir + "\"'", 4, {"cannot read coefficient table"});
  const CommandResult r = run_sunsim("igrf --coeffs " + s.dir + "/none.txt", "2022.5 1 500 45 10\n");
  CHECK(r.status == 4);
  CHECK_THAT(r.err, Catch::Contains("none.txt"));
}

TEST_CASE("data gate: the calculators' inputs", "[gate]") {
  struct Case {
    std::string args, in;
    int code;
    std::string want;
  };
  const std::vector<Case> cases = {
      {"igrf", "2022.5 1 500 45 10\n2022.5 1 500 x 10\n", 4, "stdin line 2: expected 5 numbers"},
      {"igrf", "# comment\n\n2022.5 1 500 45\n", 4, "stdin line 3: expected 5 numbers"},
      {"igrf", "2022.5 1 500 190 10\n", 3, "stdin line 1: igrf: colat_deg 190 outside [0, 180]"},
      {"igrf", "2022.5 1 500 -1 10\n", 3, "colat_deg -1 outside [0, 180]"},
      {"igrf", "1899.5 1 500 45 10\n", 3, "date 1899.5 outside the table's range 1900.0"},
      {"igrf", "2030.5 1 500 45 10\n", 3, "date 2030.5 outside the table's range"},
      {"igrf", "2022.5 3 500 45 10\n", 3, "itype 3 is not 1 (geodetic) or 2 (geocentric)"},
      {"igrf", "2022.5 2 -5 45 10\n", 3, "alt_km -5 (itype 2: geocentric radius) must be > 0"},
      {"igrf", "2022.5 1 nan 45 10\n", 3, "alt_km nan is not finite"},
      {"sun --utc 2022-13-01T00:00:00", "", 3, "--utc: UTC time \"2022-13-01T00:00:00\": month 13"},
      {"propagate --a-km 7000 --e 1 --i-deg 0 --raan-deg 0 --argp-deg 0 --mean-anomaly-deg 0 --times 0", "", 3,
       "--e 1 is outside the allowed range [0, 1)"},
      {"propagate --a-km 6000 --e 0 --i-deg 0 --raan-deg 0 --argp-deg 0 --mean-anomaly-deg 0 --times 0", "", 3,
       "perigee radius a(1 - e) = 6000 km is not above the Earth's radius"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_sunsim(c.args, c.in);
    INFO(c.args << " <<< " << c.in << "\nstderr: " << r.err);
    CHECK(r.status == c.code);
    CHECK_THAT(r.err, Catch::Contains(c.want));
  }
}

TEST_CASE("outputs: the folder is checked before the run", "[gate]") {
  Scratch s;
  const std::string run = "run -c " + case4000 + " --set duration_s=1 -o ";
  CommandResult r = run_sunsim(run + s.dir + "/no/such/out");
  CHECK(r.status == 6);
  CHECK_THAT(r.err, Catch::Contains("\"" + s.dir + "/no/such/out\" does not exist and its parent \"" + s.dir +
                                    "/no/such\" does not exist"));
  CHECK_FALSE(file_exists(s.dir + "/no"));  // no tree grown
  const std::string f = s.file("plain", "x");
  r = run_sunsim(run + f);
  CHECK(r.status == 6);
  CHECK_THAT(r.err, Catch::Contains("exists and is not a folder"));
  r = run_sunsim(run + f + "/out");
  CHECK(r.status == 6);
  CHECK_THAT(r.err, Catch::Contains("is not a folder"));
  r = run_sunsim(run + "/proc");  // unwritable for everyone, root included
  CHECK(r.status == 6);
  CHECK_THAT(r.err, Catch::Contains("output folder \"/proc\" is not writable"));
  r = run_sunsim(run + "/proc/sunsim_out");
  CHECK(r.status == 6);
  CHECK_THAT(r.err, Catch::Contains("\"/proc/sunsim_out\" cannot be created"));
  if (::geteuid() != 0) {  // permissions bind only non-root users
    ::chmod(s.out.c_str(), 0555);
    r = run_sunsim(run + s.out);
    CHECK(r.status == 6);
    CHECK_THAT(r.err, Catch::Contains("is not writable"));
    ::chmod(s.out.c_str(), 0755);
  }
  // a missing last folder is created, and holds the three files only
  r = run_sunsim("run -q -c " + case4000 + " --set duration_s=1 -o " + s.out + "/new");
  CHECK(r.status == 0);
  CHECK(entries(s.out + "/new") ==
        std::set<std::string>{"case4000.csv", "case4000.summary.json", "case4000.config.json"});
  // a folder created for a run that fails is removed again
  r = run_sunsim("run -q -c " + case4000 + " --set integrator.method=cvode_adams --set integrator.max_steps=10 -o " +
                 s.out + "/failed");
  CHECK(r.status == 5);
  CHECK_FALSE(file_exists(s.out + "/failed"));
}

TEST_CASE("outputs: a full disk is an I/O error that leaves nothing", "[gate]") {
  // A full disk without root or a small mount: the temporary name is made a link to /dev/full, on which every
  // write fails with ENOSPC. First the CSV (during the run), then the summary (after the CSV has landed: the CSV
  // must go again, the three files land together or not at all).
  for (const char* tmp : {"case4000.csv.tmp", "case4000.summary.json.tmp"}) {
    Scratch s;
    REQUIRE(::symlink("/dev/full", (s.out + "/" + tmp).c_str()) == 0);
    const CommandResult r = run_sunsim("run -q -c " + case4000 + " --set duration_s=600 -o " + s.out);
    INFO(tmp << ": " << r.err);
    CHECK(r.status == 6);
    CHECK_THAT(r.err, Catch::Contains("sunsim: I/O error: cannot write") && Catch::Contains("No space left on device"));
    CHECK(entries(s.out).empty());
  }
}

TEST_CASE("outputs: SIGINT and SIGTERM stop the run and leave nothing", "[gate]") {
  for (const int sig : {SIGINT, SIGTERM}) {
    Scratch s;
    const std::string err = s.dir + "/err";
    const pid_t pid = spawn_sunsim({"run", "-c", case4000, "-o", s.out}, err);
    REQUIRE(pid > 0);
    // wait until the run is under way (its CSV temporary exists), then signal it
    const auto t0 = std::chrono::steady_clock::now();
    while (!file_exists(s.out + "/case4000.csv.tmp") &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    CHECK(file_exists(s.out + "/case4000.csv.tmp"));
    ::kill(pid, sig);
    int raw = 0;
    ::waitpid(pid, &raw, 0);
    REQUIRE(WIFEXITED(raw));
    CHECK(WEXITSTATUS(raw) == 128 + sig);  // 130, 143
    const std::string msg = slurp(err);
    INFO(msg);
    const std::string want = std::string("sunsim: ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ": interrupted at t = ";
    CHECK_THAT(msg, Catch::Contains(want) && Catch::Contains("no output written"));
    CHECK(entries(s.out).empty());
  }
}

TEST_CASE("outputs: a numerical failure stops the run with t and the reason", "[gate]") {
  Scratch s;
  // RK4 with 10-s steps at 1 rad/s: the quaternion's norm drifts far beyond the bound at the first sample
  refused(s, case4000,
          "--set duration_s=100 --set control_rate_hz=0.1 --set output_interval_s=10 --set integrator.method=rk4 "
          "--set integrator.rk4_step_s=10 --set attitude.w_b_bi_rad_s=[1,1,1]",
          5, {"sunsim: numerical failure: quaternion norm drifted to", "at t = 10 s"});
  // CVODE allowed 10 internal steps per control step at the tightest tolerance gives up at once
  refused(s, case4000,
          "--set integrator.method=cvode_bdf --set integrator.max_steps=10 --set integrator.rtol=1e-15 "
          "--set integrator.atol=1e-15",
          5, {"sunsim: numerical failure: CVODE failed at t = ", "CV_TOO_MUCH_WORK"});
}

namespace {
/// Flight software gone wrong: NaN commands from t = 0.5 s on.
struct NanController final : adcs::AttitudeController {
  int k = 0;
  adcs::Commands step(const adcs::SensorReadings&) override {
    adcs::Commands c{};
    c.tau_rw_b = c.m_mtq_b = c.tau_mtq_b = c.u_b = adcs::Vec3::Zero();
    if (++k > 5) c.tau_rw_b = adcs::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    return c;
  }
};
using simutil::NullSink;
}  // namespace

TEST_CASE("outputs: a controller commanding NaN is a numerical failure at its time", "[gate]") {
  const adcs::RunConfig rc = adcs::load_run_config(case4000, {"duration_s=10"}, src + "/data");
  const adcs::IgrfModel igrf = adcs::IgrfModel::load(rc.igrf_coeffs);
  for (const char* method : {"arkode_erk", "cvode_adams", "rk4"}) {
    adcs::Scenario sc = rc.scenario;
    sc.integrator.method = adcs::integrator_method_from_string(method);
    NanController nan;
    NullSink sink;
    INFO(method);
    CHECK_THROWS_MATCHES(adcs::run_simulation(sc, igrf, sink, {}, &nan), adcs::NumericalError,
                         Catch::Matchers::Predicate<adcs::NumericalError>(
                             [](const adcs::NumericalError& e) {
                               const std::string w = e.what();
                               return w.find("t = 0.") != std::string::npos;
                             },
                             "names the simulated time (0.5 .. 0.6 s)"));
  }
}

TEST_CASE("determinism: two runs give byte-identical outputs but for wall_s", "[gate]") {
  Scratch s;
  // the same output folder both times (the resolved config echoes it); the first run's files are moved aside
  const std::string a = s.dir + "/first", b = s.out;
  ::mkdir(a.c_str(), 0755);
  for (int k = 0; k < 2; ++k) {
    // 10 min: the slew, a wheel running into its speed limit (restarts at the limit), the coils saturated
    const CommandResult r = run_sunsim("run -q -c " + case4000 + " --set duration_s=600 -o " + b);
    REQUIRE(r.status == 0);
    if (k == 0)
      for (const char* f : {"/case4000.csv", "/case4000.summary.json", "/case4000.config.json"})
        REQUIRE(std::rename((b + f).c_str(), (a + f).c_str()) == 0);
  }
  CHECK(slurp(a + "/case4000.csv") == slurp(b + "/case4000.csv"));
  CHECK(slurp(a + "/case4000.config.json") == slurp(b + "/case4000.config.json"));
  nlohmann::json sa = nlohmann::json::parse(slurp(a + "/case4000.summary.json"));
  nlohmann::json sb = nlohmann::json::parse(slurp(b + "/case4000.summary.json"));
  REQUIRE(sa.contains("wall_s"));
  sa.erase("wall_s");
  sb.erase("wall_s");
  CHECK(sa == sb);
  CHECK(sa.dump() == sb.dump());  // the same digits, not only the same values
}

TEST_CASE("fuzzing regressions: the corpus is accepted or refused with a typed error", "[gate][fuzz]") {
  long n_config = 0, n_igrf = 0;
  for (const auto& f : entries(src + "/fuzz/corpus/config")) {
    const std::string in = slurp(src + "/fuzz/corpus/config/" + f);
    // as fuzz_config.cpp: the config, then NUL-separated --set overrides
    const std::size_t nul = in.find('\0');
    std::vector<std::string> sets;
    for (std::size_t pos = nul; pos != std::string::npos && pos < in.size();) {
      const std::size_t next = in.find('\0', pos + 1);
      sets.push_back(in.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1));
      pos = next;
    }
    INFO("fuzz/corpus/config/" << f);
    try {
      const adcs::RunConfig rc = adcs::parse_run_config(in.substr(0, nul), "fuzz.json", sets, "data");
      CHECK(adcs::parse_run_config(rc.resolved_json, "resolved.json", {}, "data").resolved_json == rc.resolved_json);
    } catch (const adcs::ConfigError&) {
    }
    ++n_config;
  }
  for (const auto& f : entries(src + "/fuzz/corpus/igrf")) {
    INFO("fuzz/corpus/igrf/" << f);
    try {
      const adcs::IgrfModel m = adcs::IgrfModel::parse(slurp(src + "/fuzz/corpus/igrf/" + f), f);
      CHECK(m.max_degree() >= 1);
      (void)m.synth(false, m.first_epoch(), 1, 500, 45, 10);
    } catch (const adcs::DataError&) {
    }
    ++n_igrf;
  }
  CHECK(n_config >= 5);
  CHECK(n_igrf >= 3);
}
