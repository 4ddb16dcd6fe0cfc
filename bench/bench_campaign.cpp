// bench_campaign.cpp — a campaign's overhead per case over a standalone run of the same config.
//
// For case i of a campaign around configs/case4000.json (the shipped dispersions, `duration_s` each), interleaved:
//   standalone_s  what `sunsim run` does for that case's config (printed by --case i --print-config), less process
//                 start: load the config, run with the environment thread, write the 1-Hz CSV and the summary
//   bare_s        run_simulation alone on that config, no output (a sink that drops the samples), one thread
//   case_s        what a campaign worker does: case_spec + case_config (the base + overrides through the gate) +
//                 run with the EnvelopeSink + the summary metrics + the journal line (run_case + journal_line)
// Times are CPU seconds of the process (all threads), so that other work on the machine does not count.
// Prints the medians over `cases` cases and `overhead = case_s / standalone_s - 1` (the issue asks <= 5 %) and
// `overhead_vs_bare = case_s / bare_s - 1` (what a case costs beyond the simulation itself), then a last line
// `BENCH key=value ...`. Usage: bench_campaign [cases=6] [duration_s=3600]
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/config.hpp"
#include "adcs/igrf.hpp"
#include "adcs/output.hpp"

using namespace adcs;

namespace {
/// CPU seconds of the process (every thread): on a machine shared with other work this measures the work done,
/// where the wall time measures the other jobs too.
double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double seconds_since(double t0) { return cpu_now() - t0; }
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
struct Drop final : SampleSink {
  void on_sample(const Sample&) override {}
};
}  // namespace

int main(int argc, char** argv) {
  const int cases = argc > 1 ? std::atoi(argv[1]) : 6;
  const double duration = argc > 2 ? std::atof(argv[2]) : 3600;
  const std::string src = SUNSIM_SOURCE_DIR, data = src + "/data";
  const char* tmp = std::getenv("TMPDIR");  // a scratch folder, as bench_run does
  std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/bench_campaign_XXXXXX";
  if (!::mkdtemp(tmpl.data())) {
    std::fprintf(stderr, "bench_campaign: cannot create a folder from %s\n", tmpl.c_str());
    return 1;
  }
  const std::string dir = tmpl;
  // the shipped campaign with an inline base of `duration` s
  std::string text;
  {
    std::ifstream in(src + "/configs/campaign_acq4000.json");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  std::ifstream bin(src + "/configs/case4000.json");
  std::stringstream bs;
  bs << bin.rdbuf();
  std::string base = bs.str();
  const auto pos = base.find("\"duration_s\": 86400");
  if (pos != std::string::npos) base.replace(pos, 19, "\"duration_s\": " + std::to_string(duration));
  std::ofstream(dir + "/base.json") << base;
  const auto bpos = text.find("\"case4000.json\"");
  text.replace(bpos, 15, "\"base.json\"");
  std::ofstream(dir + "/camp.json") << text;
  const Campaign c = load_campaign(dir + "/camp.json", data);

  std::vector<double> standalone, bare, per_case;
  IgrfCache cache;
  RunOptions one_thread;
  one_thread.environment_ahead = false;
  for (int i = 0; i < cases; ++i) {
    const std::string cfg = dir + "/case.json";
    std::ofstream(cfg) << case_config(c, case_spec(c, i)).resolved_json;
    {  // sunsim run, in process
      const double t0 = cpu_now();
      const RunConfig rc = load_run_config(cfg, {}, data);
      const IgrfModel igrf = IgrfModel::load(rc.igrf_coeffs);
      CsvWriter csv(dir + "/run.csv", rc.scenario, sun_direction(rc.scenario));
      const Summary s = run_simulation(rc.scenario, igrf, csv);
      AtomicFile sum(dir + "/run.summary.json");
      sum.write(summary_to_json(s, rc.scenario));
      csv.commit();
      sum.commit();
      standalone.push_back(seconds_since(t0));
    }
    {
      const RunConfig rc = load_run_config(cfg, {}, data);
      const IgrfModel& igrf = cache.get(rc.igrf_coeffs);
      Drop drop;
      const double t0 = cpu_now();
      (void)run_simulation(rc.scenario, igrf, drop, one_thread);
      bare.push_back(seconds_since(t0));
    }
    {
      const double t0 = cpu_now();
      const CaseResult r = run_case(c, i, cache, one_thread);
      const std::string line = journal_line(r);
      per_case.push_back(seconds_since(t0));
      if (r.status != "ok" || line.empty()) std::fprintf(stderr, "case %d: %s %s\n", i, r.status.c_str(), r.message.c_str());
    }
  }
  const double s = median(standalone), b = median(bare), k = median(per_case);
  std::printf("campaign overhead per case, %d cases of %.0f s (medians)\n", cases, duration);
  std::printf("  standalone run (config, env thread, CSV, summary)  %8.4f s\n", s);
  std::printf("  bare run_simulation (no output, one thread)        %8.4f s\n", b);
  std::printf("  campaign case (spec, config, run, envelope, line)  %8.4f s\n", k);
  std::printf("  overhead vs standalone %+.1f %%, vs bare %+.1f %%\n", 100 * (k / s - 1), 100 * (k / b - 1));
  std::printf("BENCH cases=%d duration_s=%.0f standalone_s=%.5f bare_s=%.5f case_s=%.5f overhead=%.4f "
              "overhead_vs_bare=%.4f\n", cases, duration, s, b, k, k / s - 1, k / b - 1);
  for (const char* f : {"/run.csv", "/run.summary.json", "/case.json", "/camp.json", "/base.json"})
    std::remove((dir + f).c_str());
  ::rmdir(dir.c_str());
  return 0;
}
