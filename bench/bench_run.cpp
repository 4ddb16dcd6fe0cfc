// bench_run.cpp — the figures of the performance issue for one 24-h run of configs/case4000.json as shipped.
//
// Prints a table and a last machine-readable line `BENCH key=value ...`:
//   igrf_us       IGRF-13 degree 13, geodetic input, per evaluation (field_ned_nT at 2022.42)
//   rhs_ns        one right-hand side of the gyrostat (dynamics.cpp)
//   step_us       one control step of the whole simulation (environment, sensors, controller, integration)
//   setup_s       loading and checking the config and the coefficient table
//   sim_s         the 24-h run without output (a sink that drops the samples)
//   csv_s         what writing the 1-Hz CSV adds (run with the CSV writer minus sim_s)
//   total_s       set-up + run + CSV, the wall time of `sunsim run` less process start
//   process_s     the wall time of the `sunsim run` process itself (fork + exec + everything; the first row)
//   process_interp_s  the same with --set environment_interval_s=5 (the interpolated environment, a user's
//                 choice: off by default), run right after it in each repeat
//   first_step_ms from the start of loading the config to the first control step (the start-up row)
//   case_cpu_s    one 24-h case as a campaign runs it: no time series (its 1-Hz rows to a campaign's envelope,
//                 which reads their light part), the environment inline, one thread; CPU s
//   env_x, real_x the same for case4000_env.json and realistic4000.json, as multiples of the ideal case's: the
//                 median over the repeats of each one's ratio to the ideal case run just before it
//   case_interp_cpu_s  case_cpu_s with environment_interval_s = 5 (the interpolated environment of the shipped
//                 campaigns)
//   case_group_cpu_s  per case, the shipped campaign's first four cases (campaign_acq4000.json, 24 h: case4000
//                 dispersed, environment_interval_s 5) as its worker runs them, one group of four
//                 (run_case_group: the plants' RK4 steps in SIMD lanes); group_x = it / case_interp_cpu_s
//   main_cpu_s, env_cpu_s, csv_cpu_s, all_cpu_s  the CPU time of the in-process 24-h run with its CSV, in parts
//                 that add up to all threads' (all_cpu_s): the main thread's in the run without output (the
//                 loop: sensors, flight software, RK4; the environment's first block, computed on it), the
//                 environment's other blocks (that run's other threads) and what the CSV adds (on its thread and
//                 the main thread's hand-offs: the run with the CSV less the run without)
//   floor_s       max(the main thread's CPU in the run with its CSV, all_cpu_s / cores), cores = the CPUs this
//                 process may run on: no schedule of these threads' work on them finishes sooner;
//                 wall_over_floor = that run's wall time (total_s - setup_s) / floor_s
//   pace_gadd_s   the machine's pace at bench_run's start and end (pace_gadd_s_end): a chain of 3e8 dependent
//                 double additions, in billions a second (one per add latency: it follows the core's clock and
//                 the time the core is taken from it, not the caches' or memory's contention). This shared
//                 machine's speed moves by up to 1.6x with its neighbours' load, which the load average does not
//                 show
// Every figure is the median of N repeats (default 5). Usage: bench_run [repeats=5] [duration_s=86400]
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/config.hpp"
#include "adcs/dynamics.hpp"
#include "adcs/envelope.hpp"
#include "adcs/igrf.hpp"
#include "adcs/output.hpp"
#include "adcs/units.hpp"

using namespace adcs;
using clk = std::chrono::steady_clock;

namespace {
volatile double g_pace_sink = 0;  // keeps the pace loop
double seconds_since(clk::time_point t0) { return std::chrono::duration<double>(clk::now() - t0).count(); }
struct Drop final : SampleSink {
  void on_sample(const Sample&) override {}
};
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
/// CPU seconds of every thread of this process so far (user + system).
double process_cpu_s() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const auto sec = [](const timeval& tv) { return static_cast<double>(tv.tv_sec) + 1e-6 * static_cast<double>(tv.tv_usec); };
  return sec(ru.ru_utime) + sec(ru.ru_stime);
}
/// Billions of dependent double additions a second (the compiler keeps them in order: no fast-math).
double pace_gadd_s() {
  volatile double one = 1e-9;
  const double d = one;
  const long n = 300000000;
  double acc = 0;
  const auto t0 = clk::now();
  for (long i = 0; i < n; ++i) acc += d;
  g_pace_sink = acc;  // (stored before the clock is read: the chain is inside the interval)
  const double s = seconds_since(t0);
  return static_cast<double>(n) / s * 1e-9;
}
/// The first progress report is made at the first control step (k = 0).
struct FirstStep {
  clk::time_point t0;
  double ms = -1;
};
void on_progress(double, double, void* user) {
  auto* f = static_cast<FirstStep*>(user);
  if (f->ms < 0) f->ms = seconds_since(f->t0) * 1e3;
}
/// CPU seconds of one run of configs/NAME.json as a campaign case runs it (no output, environment inline).
double case_cpu(const std::string& src, const std::string& name, const std::string& duration,
                const std::string& extra = "") {
  std::vector<std::string> set = {"duration_s=" + duration};
  if (!extra.empty()) set.push_back(extra);
  const RunConfig rc = load_run_config(src + "/configs/" + name + ".json", set, src + "/data");
  const IgrfModel igrf = IgrfModel::load(rc.igrf_coeffs);
  RunOptions opt;
  opt.environment_ahead = false;
  EnvelopeSink envelope(rc.scenario.duration, 240);  // what a campaign's case keeps of its rows (light samples)
  const double c0 = thread_cpu_s();
  run_simulation(rc.scenario, igrf, envelope, opt);
  return thread_cpu_s() - c0;
}
/// CPU seconds per case of the shipped campaign's first four cases (configs/campaign_acq4000.json, 24 h each),
/// run as its worker runs them: one group of four (run_case_group: the plants' RK4 steps in SIMD lanes).
double group_case_cpu(const std::string& src) {
  const Campaign c = load_campaign(src + "/configs/campaign_acq4000.json", src + "/data");
  IgrfCache igrf;
  RunOptions opt;
  opt.environment_ahead = false;
  const double c0 = thread_cpu_s();
  for (const CaseResult& r : run_case_group(c, {0, 1, 2, 3}, igrf, opt))
    if (r.status != "ok") std::fprintf(stderr, "bench_run: campaign case %ld: %s\n", r.index, r.message.c_str());
  return (thread_cpu_s() - c0) / 4;
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
volatile double g_sink = 0;  // keeps the micro-benchmarks from being optimised away
}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string duration = argc > 2 ? argv[2] : "86400";
  const std::string src = SUNSIM_SOURCE_DIR;
  const std::string config = src + "/configs/case4000.json";
  const char* tmp = std::getenv("TMPDIR");
  std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/sunsim_bench_XXXXXX";
  const std::string dir = ::mkdtemp(tmpl.data());

  std::vector<double> setup, sim, with_csv, igrf_us, rhs_ns, process, process_interp, first_step, cpu_ideal, cpu_env,
      cpu_real, cpu_interp, cpu_group, main_cpu, env_cpu, csv_cpu, all_cpu, floor_cpu, over_floor;
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) cores = std::max(1, CPU_COUNT(&set));
  }
  const double pace_begin = pace_gadd_s();
  const char* bin_env = std::getenv("SUNSIM_BINARY");
  const std::string sunsim = bin_env && *bin_env ? bin_env : SUNSIM_BINARY_PATH;
  long steps = 0;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = clk::now();
    const RunConfig rc = load_run_config(config, {"duration_s=" + duration}, src + "/data");
    const IgrfModel igrf = IgrfModel::load(rc.igrf_coeffs);
    setup.push_back(seconds_since(t0));

    Drop drop;
    double main0 = thread_cpu_s(), all0 = process_cpu_s();
    t0 = clk::now();
    const Summary s = run_simulation(rc.scenario, igrf, drop);
    sim.push_back(seconds_since(t0));
    const double main_nocsv = thread_cpu_s() - main0, all_nocsv = process_cpu_s() - all0;
    steps = s.control_steps;

    main0 = thread_cpu_s();
    all0 = process_cpu_s();
    t0 = clk::now();
    {
      CsvWriter csv(dir + "/bench.csv", rc.scenario, sun_direction(rc.scenario));
      run_simulation(rc.scenario, igrf, csv);
      csv.commit();
    }
    with_csv.push_back(seconds_since(t0));
    const double main_csv = thread_cpu_s() - main0;
    all_cpu.push_back(process_cpu_s() - all0);
    main_cpu.push_back(main_nocsv);
    env_cpu.push_back(all_nocsv - main_nocsv);
    csv_cpu.push_back(all_cpu.back() - all_nocsv);  // (a difference of two runs: may come out slightly negative)
    floor_cpu.push_back(std::max(main_csv, all_cpu.back() / cores));
    over_floor.push_back(with_csv.back() / floor_cpu.back());

    // the process as a user runs it
    t0 = clk::now();
    const std::string cmd = "'" + sunsim + "' run --config '" + config + "' --set duration_s=" + duration + " -q -o '" +
                            dir + "' >/dev/null 2>&1";
    const int rc_sys = std::system(cmd.c_str());
    process.push_back(seconds_since(t0));
    if (rc_sys != 0) std::fprintf(stderr, "bench_run: %s failed\n", cmd.c_str());
    const std::string cmd_interp = "'" + sunsim + "' run --config '" + config + "' --set duration_s=" + duration +
                                   " --set environment_interval_s=5 -q -o '" + dir + "' >/dev/null 2>&1";
    t0 = clk::now();
    const int rc_interp = std::system(cmd_interp.c_str());
    process_interp.push_back(seconds_since(t0));
    if (rc_interp != 0) std::fprintf(stderr, "bench_run: %s failed\n", cmd_interp.c_str());
    {  // start-up: load, check, the first environment block, up to the first control step
      FirstStep f{clk::now()};
      const RunConfig rc1 = load_run_config(config, {"duration_s=" + duration}, src + "/data");
      const IgrfModel igrf1 = IgrfModel::load(rc1.igrf_coeffs);
      RunOptions opt;
      opt.progress = on_progress;
      opt.progress_user = &f;
      Drop d1;
      run_simulation(rc1.scenario, igrf1, d1, opt);
      first_step.push_back(f.ms);
    }
    cpu_ideal.push_back(case_cpu(src, "case4000", duration));
    cpu_env.push_back(case_cpu(src, "case4000_env", duration));
    cpu_real.push_back(case_cpu(src, "realistic4000", duration));
    cpu_interp.push_back(case_cpu(src, "case4000", duration, "environment_interval_s=5"));
    cpu_group.push_back(group_case_cpu(src));

    // micro-benchmarks
    const int n_igrf = 1000000;
    t0 = clk::now();
    double acc = 0;
    for (int i = 0; i < n_igrf; ++i) {
      const double lat = -1.5 + 3.0 * (i % 1000) / 1000.0, lon = 0.006283 * (i % 997);
      acc += igrf.field_ned_nT(2022.42, Geodetic{lat, lon, 500e3 + (i % 7) * 50e3}).x();
    }
    igrf_us.push_back(seconds_since(t0) / n_igrf * 1e6);
    const BodyParams body(rc.scenario.J_b, rc.scenario.wheels.J_rw);
    HeldInputs u;
    u.tau_rw_b = Vec3(0.01, -0.02, 0.03);
    u.m_mtq_b = Vec3(10, -5, 20);
    u.b_i = Vec3(2e-5, -1e-5, 3e-5);
    double x[state_size] = {0.9, 0.1, -0.3, 0.3, 0.01, -0.02, 0.024, 100, -200, 300}, xd[state_size];
    const int n_rhs = 10000000;
    t0 = clk::now();
    for (int i = 0; i < n_rhs; ++i) {
      x[4] = 1e-3 * (i & 15);
      gyrostat_rhs(body, u, 0.0, x, xd);
      acc += xd[5];
    }
    rhs_ns.push_back(seconds_since(t0) / n_rhs * 1e9);
    g_sink = acc;
  }
  const double pace_end = pace_gadd_s();
  std::remove((dir + "/bench.csv").c_str());
  ::rmdir(dir.c_str());

  const double sim_s = median(sim), csv_s = std::max(0.0, median(with_csv) - sim_s), setup_s = median(setup);
  std::printf("sunsim bench: configs/case4000.json as shipped, %s s simulated, median of %d runs\n", duration.c_str(),
              repeats);
  std::printf("  %-44s %6.2f %5.2f\n", "machine pace, Gadd/s (at the start, the end)", pace_begin, pace_end);
  std::printf("  %-44s %12.4f\n", "IGRF-13 deg 13, geodetic (us / eval)", median(igrf_us));
  std::printf("  %-44s %12.1f\n", "gyrostat right-hand side (ns / eval)", median(rhs_ns));
  std::printf("  %-44s %12.3f\n", "control step, whole simulation (us)", sim_s / steps * 1e6);
  std::printf("  %-44s %12.3f\n", "set-up: config + coefficient table (s)", setup_s);
  std::printf("  %-44s %12.3f\n", "simulation, no output (s)", sim_s);
  std::printf("  %-44s %12.3f\n", "CSV output at 1 Hz, added (s)", csv_s);
  std::printf("  %-44s %12.3f\n", "total: set-up + simulation + CSV (s)", setup_s + median(with_csv));
  const double ci = median(cpu_ideal);
  // env_x, real_x: the median of each repeat's ratio to the ideal case run right before it in that repeat (the
  // machine's speed drifts between repeats by more than the ratios' own spread; side by side it cancels)
  std::vector<double> env_ratio, real_ratio;
  for (std::size_t i = 0; i < cpu_ideal.size(); ++i) {
    env_ratio.push_back(cpu_env[i] / cpu_ideal[i]);
    real_ratio.push_back(cpu_real[i] / cpu_ideal[i]);
  }
  const double env_x = median(env_ratio), real_x = median(real_ratio);
  std::printf("  %-44s %12.3f\n", "  its CPU: main thread, without output (s)", median(main_cpu));
  std::printf("  %-44s %12.3f\n", "    environment's other blocks (s)", median(env_cpu));
  std::printf("  %-44s %12.3f\n", "    CSV, added (s)", median(csv_cpu));
  std::printf("  %-44s %12.3f\n", "    all threads (s)", median(all_cpu));
  std::printf("  %-44s %12.3f\n", ("  floor: max(main, all / " + std::to_string(cores) + " cores) (s)").c_str(),
              median(floor_cpu));
  std::printf("  %-44s %12.2f\n", "  the run's wall time (with CSV) over the floor", median(over_floor));
  std::printf("  %-44s %12.3f\n", "the sunsim run process, wall (s)", median(process));
  std::printf("  %-44s %12.3f\n", "  with environment_interval_s = 5, wall (s)", median(process_interp));
  std::printf("  %-44s %12.2f\n", "start-up to the first control step (ms)", median(first_step));
  std::printf("  %-44s %12.3f\n", "campaign-style case, CPU, one thread (s)", ci);
  std::printf("  %-44s %12.2f\n", "  case4000_env.json, multiple of it", env_x);
  std::printf("  %-44s %12.2f\n", "  realistic4000.json, multiple of it", real_x);
  std::printf("  %-44s %12.3f\n", "  with environment_interval_s = 5, CPU (s)", median(cpu_interp));
  std::printf("  %-44s %12.3f\n", "  and in a group of four (SIMD lanes), per case", median(cpu_group));
  std::printf("BENCH igrf_us=%.4f rhs_ns=%.1f step_us=%.3f setup_s=%.4f sim_s=%.3f csv_s=%.3f total_s=%.3f "
              "process_s=%.3f process_interp_s=%.3f first_step_ms=%.2f case_cpu_s=%.3f env_x=%.2f real_x=%.2f "
              "case_interp_cpu_s=%.3f case_group_cpu_s=%.3f group_x=%.3f main_cpu_s=%.3f env_cpu_s=%.3f "
              "csv_cpu_s=%.3f all_cpu_s=%.3f floor_s=%.3f wall_over_floor=%.2f cores=%u pace_gadd_s=%.3f "
              "pace_gadd_s_end=%.3f\n",
              median(igrf_us), median(rhs_ns), sim_s / steps * 1e6, setup_s, sim_s, csv_s,
              setup_s + median(with_csv), median(process), median(process_interp), median(first_step), ci,
              env_x,
              real_x, median(cpu_interp), median(cpu_group), median(cpu_group) / median(cpu_interp),
              median(main_cpu), median(env_cpu), median(csv_cpu), median(all_cpu), median(floor_cpu), median(over_floor),
              cores, pace_begin, pace_end);
  return 0;
}
