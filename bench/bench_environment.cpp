// bench_environment.cpp — the environment's cost per control sample, as a run computes it: Environment::at_many
// over a day of 0.1-s samples in blocks of 4096 (EnvironmentStream::block, the stream's steady block; one block
// per call, the blocks of the day in turn), for the shipped configs that differ in it: case4000 (two-body orbit,
// the Sun fixed at the epoch, no shadow), case4000_env (SGP4, the Almanac Sun, the conical shadow) and
// realistic4000 (the same sources as case4000_env). Then case4000's interpolated stream as a campaign's case
// reads it (EnvironmentStream inline, environment_interval_s = 5: exact knots every 50 samples, a quintic
// between), per sample read. Five repeats of the day each, interleaved config by config so that a change of the
// machine's load hits all alike; the median (and best) in ns per sample. A checksum of all results keeps the
// compiler from removing the work.
// These are the figures bench/notes.md quotes for the environment's blocks (its at_many rows); the stage by
// stage split is bench/profile.sh's (instructions, exact).
// Then SGP4 alone, case4000_env's TLE, per lane width this CPU runs (Sgp4::at_many_minutes with its lanes forced).
// Output: a table, then one machine-readable line `BENCH env_ns_... ...`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/environment.hpp"
#include "adcs/igrf.hpp"
#include "adcs/sgp4.hpp"
#include "adcs/simulation.hpp"
#include "adcs/tle.hpp"

namespace {

using clk = std::chrono::steady_clock;

double ns_since(clk::time_point t0, double n) {
  return std::chrono::duration<double, std::nano>(clk::now() - t0).count() / n;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double best(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string src = SUNSIM_SOURCE_DIR;
  const char* names[] = {"case4000", "case4000_env", "realistic4000"};
  struct Source {
    adcs::RunConfig rc;
    adcs::IgrfModel igrf;
  };
  std::vector<Source> sources;
  for (const char* name : names) {
    adcs::RunConfig rc = adcs::load_run_config(src + "/configs/" + name + ".json", {}, src + "/data");
    adcs::IgrfModel igrf = adcs::IgrfModel::load(rc.igrf_coeffs);
    sources.push_back({std::move(rc), std::move(igrf)});
  }
  const long day = 864000;  // 0.1-s samples
  const long block = adcs::EnvironmentStream::block;
  std::vector<double> t(static_cast<std::size_t>(block));
  std::vector<adcs::EnvironmentSample> out(static_cast<std::size_t>(block));
  std::vector<std::vector<double>> exact_ns(sources.size());
  std::vector<double> interp_ns;
  double checksum = 0;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t s = 0; s < sources.size(); ++s) {
      const adcs::Scenario& sc = sources[s].rc.scenario;
      const adcs::Environment env(adcs::environment_settings(sc), sources[s].igrf);
      long samples = 0;
      const auto t0 = clk::now();
      for (long k0 = 0; k0 < day; k0 += block) {
        const long n = std::min(block, day - k0);
        for (long i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = static_cast<double>(k0 + i) * sc.control_dt;
        env.at_many(t.data(), static_cast<std::size_t>(n), out.data());
        checksum += out[0].b_i[0] + out[static_cast<std::size_t>(n - 1)].s_i[1];
        samples += n;
      }
      exact_ns[s].push_back(ns_since(t0, static_cast<double>(samples)));
    }
    {  // case4000's interpolated stream, inline, every sample read as the run loop reads it
      const adcs::Scenario& sc = sources[0].rc.scenario;
      const adcs::Environment env(adcs::environment_settings(sc), sources[0].igrf);
      const auto t0 = clk::now();
      adcs::EnvironmentStream stream(env, sc.control_dt, day, false, 50);
      for (long k = 0; k <= day; ++k) checksum += stream.at(k).b_i[2];
      interp_ns.push_back(ns_since(t0, static_cast<double>(day + 1)));
    }
  }
  // SGP4 alone (case4000_env's TLE), a day of 0.1-s instants in blocks of 4096, per lane width this CPU runs
  // (Sgp4::at_many_minutes with its lanes forced: 0 is the instants side by side in scalars), interleaved.
  std::vector<int> widths = {0};
  if (adcs::Sgp4::lanes_chosen() >= 4) widths.push_back(4);
  if (adcs::Sgp4::lanes_chosen() == 8) widths.push_back(8);
  std::vector<std::vector<double>> sgp4_ns(widths.size());
  {
    const std::vector<std::string> lines = adcs::environment_settings(sources[1].rc.scenario).tle;  // [name,] l1, l2
    const std::size_t o = lines.size() == 3 ? 1 : 0;
    const adcs::Sgp4 sat(adcs::parse_tle(lines[o], lines[o + 1]));
    std::vector<adcs::Sgp4State> states(static_cast<std::size_t>(block));
    for (int r = 0; r < repeats; ++r)
      for (std::size_t w = 0; w < widths.size(); ++w) {
        const auto t0 = clk::now();
        for (long k0 = 0; k0 < day; k0 += block) {
          const long n = std::min(block, day - k0);
          for (long i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = static_cast<double>(k0 + i) / 600.0;
          sat.at_many_minutes(t.data(), static_cast<std::size_t>(n), states.data(), widths[w]);
          checksum += states[0].r_i[0] + states[static_cast<std::size_t>(n - 1)].v_i[1];
        }
        sgp4_ns[w].push_back(ns_since(t0, static_cast<double>(day)));
      }
  }
  std::printf("the environment per control sample (0.1 s; a day, blocks of %ld), %d repeats (median)\n", block,
              repeats);
  std::printf("%-64s %12s %12s\n", "entry", "ns median", "ns best");
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const std::string label = std::string("Environment::at_many, ") + names[s] + ".json";
    std::printf("%-64s %12.1f %12.1f\n", label.c_str(), median(exact_ns[s]), best(exact_ns[s]));
  }
  std::printf("%-64s %12.1f %12.1f\n", "EnvironmentStream inline, case4000.json, environment_interval_s = 5",
              median(interp_ns), best(interp_ns));
  for (std::size_t w = 0; w < widths.size(); ++w) {
    const std::string label = "  of it: Sgp4::at_many_minutes, case4000_env's TLE, lanes " + std::to_string(widths[w]);
    std::printf("%-64s %12.1f %12.1f\n", label.c_str(), median(sgp4_ns[w]), best(sgp4_ns[w]));
  }
  std::printf("checksum %.17g\n", checksum);
  std::printf("BENCH env_ns_case4000=%.1f env_ns_case4000_env=%.1f env_ns_realistic4000=%.1f "
              "env_interp_ns_case4000=%.1f sgp4_ns_scalar=%.1f sgp4_ns_lanes=%.1f sgp4_lanes=%d\n",
              median(exact_ns[0]), median(exact_ns[1]), median(exact_ns[2]), median(interp_ns), median(sgp4_ns[0]),
              median(sgp4_ns.back()), widths.back());
  return 0;
}
