// bench_integrators.cpp — which solver set-up is fastest at the required accuracy (issue: the simulation).
//
// Runs the first 2 h of configs/case4000.json (tumble, wheel saturation, acquisition, unloading) with each
// integrator set-up, and compares every 1 Hz sample with a reference run (RK4 at 0.0125 s, 8 steps per control
// period, which agrees with RK4 at 0.025 s to ~1e-12 deg). Prints wall time (median of N repeats), RHS
// evaluations and the largest deviation of the pointing error and of the wheel speeds from the reference.
// Usage: bench_integrators [repeats=3] [duration_s=7200]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/igrf.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
struct Keep final : SampleSink {
  std::vector<double> err, om;
  void on_sample(const Sample& s) override {
    err.push_back(s.point_err);
    for (int k = 0; k < 3; ++k) om.push_back(s.Omega_rw[k]);
  }
};
}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const std::string duration = argc > 2 ? argv[2] : "7200";
  const std::string src = SUNSIM_SOURCE_DIR;
  const IgrfModel igrf = IgrfModel::load(src + "/data/igrf13coeffs.txt");
  auto scenario = [&](std::vector<std::string> sets) {
    sets.push_back("duration_s=" + duration);
    return load_run_config(src + "/configs/case4000.json", sets, src + "/data").scenario;
  };
  Keep ref;
  run_simulation(scenario({"integrator.method=rk4", "integrator.rk4_step_s=0.0125"}), igrf, ref);

  struct Variant {
    const char* label;
    std::vector<std::string> sets;
  };
  const std::vector<Variant> variants = {
      {"cvode_adams rtol 1e-8", {"integrator.method=cvode_adams", "integrator.rtol=1e-8", "integrator.atol=1e-10"}},
      {"cvode_adams rtol 1e-10", {"integrator.method=cvode_adams", "integrator.rtol=1e-10", "integrator.atol=1e-12"}},
      {"cvode_adams rtol 1e-12", {"integrator.method=cvode_adams", "integrator.rtol=1e-12", "integrator.atol=1e-14"}},
      {"cvode_bdf rtol 1e-10", {"integrator.method=cvode_bdf", "integrator.rtol=1e-10", "integrator.atol=1e-12"}},
      {"arkode_erk (DP5) rtol 1e-10", {"integrator.method=arkode_erk", "integrator.rtol=1e-10", "integrator.atol=1e-12"}},
      {"arkode_rk4 0.1 s", {"integrator.method=arkode_rk4", "integrator.rk4_step_s=0.1"}},
      {"rk4 0.1 s (shipped)", {"integrator.method=rk4", "integrator.rk4_step_s=0.1"}},
      {"rk4 0.05 s", {"integrator.method=rk4", "integrator.rk4_step_s=0.05"}},
  };
  std::printf("first %s s of case4000; reference: RK4 at 0.0125 s; wall = median of %d runs\n", duration.c_str(),
              repeats);
  std::printf("%-28s %10s %12s %10s %16s %18s\n", "set-up", "wall_s", "rhs_evals", "steps", "max d_err_deg",
              "max d_Omega_rpm");
  for (const Variant& v : variants) {
    const Scenario sc = scenario(v.sets);
    std::vector<double> walls;
    Keep k;
    Summary s;
    for (int r = 0; r < repeats; ++r) {
      Keep kr;
      const auto t0 = std::chrono::steady_clock::now();
      s = run_simulation(sc, igrf, kr);
      walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      k = std::move(kr);
    }
    std::sort(walls.begin(), walls.end());
    double de = 0, dw = 0;
    for (std::size_t i = 0; i < k.err.size(); ++i) de = std::max(de, std::fabs(k.err[i] - ref.err[i]));
    for (std::size_t i = 0; i < k.om.size(); ++i) dw = std::max(dw, std::fabs(k.om[i] - ref.om[i]));
    std::printf("%-28s %10.3f %12ld %10ld %16.3e %18.3e\n", v.label, walls[walls.size() / 2], s.rhs_evals, s.steps,
                units::rad_to_deg(de), units::rad_s_to_rpm(dw));
  }
  return 0;
}
