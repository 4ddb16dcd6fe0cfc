// bench_igrf.cpp — speed of the IGRF synthesis (igrf.hpp), the simulation's per-control-step cost.
//
// Loads data/igrf13coeffs.txt once, then times 1e6 evaluations of field_ned_nT (the hot path: geodetic point in
// SI, degree 13 at date 2022.42) over a spread of 4096 points (all latitudes and longitudes, heights 300-800 km),
// and the same for synth (validated public entry, degrees) and for a date of a degree-10 interval (1950.0; the sum
// runs to degree 13 over zeros, so it costs the same). Five repeats of
// each; the median is reported. A checksum of all results keeps the compiler from removing the work.
// Then the batched form the run uses (field_ned_nT_batch over blocks of 4096 points whose dates advance as a
// run's samples do, from 2022.42, with the sines and cosines given), per kernel this CPU runs, beside the
// single-point form with the same inputs (field_ned_nT from sines and cosines), and their ratio; and the single
// point's implementations with the same inputs (field_ned_nT with a forced Kernel: the reference, i.e. the
// previous single-point code, beside the vectorised ones, AVX2 and AVX-512 where the CPU runs them; the last is
// what field_ned_nT runs), interleaved repeat by repeat so that a change of the machine's load hits all alike.
// Targets (issue 15): single point <= 0.20 us, batched (amortised) <= 0.08 us per evaluation.
// Output: a table, then one machine-readable line `BENCH igrf_us_per_eval=... ...`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "adcs/igrf.hpp"
#include "adcs/units.hpp"

namespace {

struct Timing {
  double us_per_eval;  // median
  double evals_per_s;  // from the median
  double us_best;      // fastest repeat (less sensitive to other load on the machine)
};

/// Median over `repeats` runs of `body(n)` (which performs n evaluations), in microseconds per evaluation.
template <class Body>
Timing time_median(int repeats, std::size_t n, Body&& body) {
  std::vector<double> us;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    body(n);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / double(n));
  }
  std::sort(us.begin(), us.end());
  const double med = us[us.size() / 2];
  return Timing{med, 1e6 / med, us.front()};
}

}  // namespace

int main() {
  using adcs::units::deg;
  const adcs::IgrfModel model = adcs::IgrfModel::load(SUNSIM_SOURCE_DIR "/data/igrf13coeffs.txt");

  // A spread of points from a fixed linear congruential sequence (reproducible, no global state).
  constexpr std::size_t n_points = 4096;
  std::vector<adcs::Geodetic> pts(n_points);
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  auto uniform = [&s]() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  };
  for (auto& p : pts) {
    p.lat = (uniform() * 180.0 - 90.0) * deg;
    p.lon = (uniform() * 360.0 - 180.0) * deg;
    p.h = 300e3 + uniform() * 500e3;
  }

  const std::size_t n = 1000000;
  const int repeats = 5;
  double checksum = 0;

  auto hot = [&](double year) {
    return [&, year](std::size_t count) {
      double acc = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const adcs::Vec3 b = model.field_ned_nT(year, pts[i % n_points]);
        acc += b.x() + 1e-3 * b.y() + 1e-6 * b.z();
      }
      checksum += acc;
    };
  };
  auto validated = [&](std::size_t count) {
    double acc = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const adcs::Geodetic& p = pts[i % n_points];
      const adcs::IgrfField b = model.synth(false, 2022.42, 1, p.h / 1000.0, 90.0 - p.lat / deg, p.lon / deg);
      acc += b.x + 1e-3 * b.y + 1e-6 * b.z + 1e-9 * b.f;
    }
    checksum += acc;
  };

  hot(2022.42)(n / 10);  // warm-up
  const Timing t_hot = time_median(repeats, n, hot(2022.42));
  const Timing t_synth = time_median(repeats, n, validated);
  const Timing t_deg10 = time_median(repeats, n, hot(1950.0));

  // The batched form: structure-of-arrays inputs, dates 0.1 s apart (a 10-Hz run's samples).
  std::vector<double> year(n_points), sin_lat(n_points), cos_lat(n_points), sin_lon(n_points), cos_lon(n_points),
      h(n_points);
  for (std::size_t i = 0; i < n_points; ++i) {
    year[i] = 2022.42 + double(i) * 0.1 / (365.25 * 86400.0);
    sin_lat[i] = std::sin(pts[i].lat);
    cos_lat[i] = std::cos(pts[i].lat);
    sin_lon[i] = std::sin(pts[i].lon);
    cos_lon[i] = std::cos(pts[i].lon);
    h[i] = pts[i].h;
  }
  const adcs::IgrfModel::Points points{year.data(), sin_lat.data(), cos_lat.data(), sin_lon.data(),
                                       cos_lon.data(), h.data()};
  std::vector<adcs::Vec3> out(n_points);
  auto single_trig = [&](std::size_t count) {
    double acc = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t j = i % n_points;
      const adcs::Vec3 b = model.field_ned_nT(year[j], sin_lat[j], cos_lat[j], sin_lon[j], cos_lon[j], h[j]);
      acc += b.x() + 1e-3 * b.y() + 1e-6 * b.z();
    }
    checksum += acc;
  };
  using Kernel = adcs::IgrfModel::Kernel;
  auto batched = [&](Kernel k) {
    return [&, k](std::size_t count) {
      double acc = 0;
      for (std::size_t done = 0; done < count; done += n_points) {
        model.field_ned_nT_batch(n_points, points, out.data(), k);
        acc += out[done % 7].x();
      }
      checksum += acc;
    };
  };
  const Timing t_single = time_median(repeats, n, single_trig);
  // The single point's variants, the repeats of each interleaved.
  auto single_kernel = [&](Kernel k) {
    return [&, k](std::size_t count) {
      double acc = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const std::size_t j = i % n_points;
        const adcs::Vec3 b = model.field_ned_nT(year[j], sin_lat[j], cos_lat[j], sin_lon[j], cos_lon[j], h[j], k);
        acc += b.x() + 1e-3 * b.y() + 1e-6 * b.z();
      }
      checksum += acc;
    };
  };
  struct PointRow {
    const char* name;
    Kernel kernel;
  };
  std::vector<PointRow> point_rows = {{"field_ned_nT, reference (previous code)", Kernel::scalar}};
  if (adcs::IgrfModel::kernel_available(Kernel::avx2))
    point_rows.push_back({"field_ned_nT, vectorised (avx2)", Kernel::avx2});
  if (adcs::IgrfModel::kernel_available(Kernel::avx512))  // the last: what field_ned_nT runs on this CPU
    point_rows.push_back({"field_ned_nT, vectorised (avx512)", Kernel::avx512});
  std::vector<std::vector<double>> point_us(point_rows.size());
  for (int r = 0; r < repeats; ++r)
    for (std::size_t v = 0; v < point_rows.size(); ++v)
      point_us[v].push_back(time_median(1, n, single_kernel(point_rows[v].kernel)).us_per_eval);
  std::vector<Timing> t_point;
  for (std::vector<double>& us : point_us) {
    std::sort(us.begin(), us.end());
    t_point.push_back(Timing{us[us.size() / 2], 1e6 / us[us.size() / 2], us.front()});
  }
  struct KernelRow {
    const char* name;
    Kernel kernel;
  };
  const KernelRow kernel_rows[] = {{"field_ned_nT_batch, automatic", Kernel::automatic},
                                   {"field_ned_nT_batch, avx512 (8 lanes)", Kernel::avx512},
                                   {"field_ned_nT_batch, avx2 (4 lanes)", Kernel::avx2},
                                   {"field_ned_nT_batch, portable (2 lanes)", Kernel::portable},
                                   {"field_ned_nT_batch, scalar", Kernel::scalar}};
  std::vector<std::pair<const char*, Timing>> t_batch;
  for (const KernelRow& kr : kernel_rows) {
    if (!adcs::IgrfModel::kernel_available(kr.kernel)) continue;
    const std::size_t nb = (n / n_points + 1) * n_points;  // whole blocks
    t_batch.emplace_back(kr.name, time_median(repeats, nb, batched(kr.kernel)));
  }
  const Kernel kc = adcs::IgrfModel::kernel_chosen();
  const char* chosen = kc == Kernel::avx512 ? "avx512" : kc == Kernel::avx2 ? "avx2" : "portable";

  std::printf("IGRF-13 synthesis, %zu evaluations x %d repeats (median), %zu geodetic points, h 300-800 km\n", n,
              repeats, n_points);
  std::printf("%-40s %14s %16s %14s\n", "entry", "evals/s", "us/eval median", "us/eval best");
  const auto row = [](const char* name, const Timing& t) {
    std::printf("%-40s %14.3e %16.4f %14.4f\n", name, t.evals_per_s, t.us_per_eval, t.us_best);
  };
  row("field_ned_nT, 2022.42 (degree 13)", t_hot);
  row("synth (validated, degrees), 2022.42", t_synth);
  row("field_ned_nT, 1950.0 (degree-10 interval)", t_deg10);
  row("field_ned_nT, sines and cosines given", t_single);
  for (std::size_t v = 0; v < point_rows.size(); ++v) row(point_rows[v].name, t_point[v]);
  for (const auto& [name, t] : t_batch) row(name, t);
  const double batch_us = t_batch.front().second.us_per_eval;
  std::printf("batched (automatic = %s) against the single point with the same inputs: %.2fx faster\n", chosen,
              t_single.us_per_eval / batch_us);
  std::printf("single point: the vectorised one (as field_ned_nT runs it) against the reference: %.2fx faster\n",
              t_point.front().us_per_eval / t_point.back().us_per_eval);
  std::printf("checksum %.17g\n", checksum);
  std::printf("BENCH igrf_us_per_eval=%.4f igrf_evals_per_s=%.4g igrf_us_per_eval_best=%.4f "
              "igrf_synth_us_per_eval=%.4f igrf_deg10_us_per_eval=%.4f igrf_single_trig_us_per_eval=%.4f "
              "igrf_batch_us_per_eval=%.4f igrf_batch_kernel=%s igrf_batch_speedup=%.2f "
              "target_single_us_per_eval=0.20 target_batch_us_per_eval=0.08 igrf_single_reference_us_per_eval=%.4f "
              "igrf_single_vectorised_us_per_eval=%.4f\n",
              t_hot.us_per_eval, t_hot.evals_per_s, t_hot.us_best, t_synth.us_per_eval, t_deg10.us_per_eval,
              t_single.us_per_eval, batch_us, chosen, t_single.us_per_eval / batch_us, t_point.front().us_per_eval,
              t_point.back().us_per_eval);
  return 0;
}
