// igrf.hpp — the International Geomagnetic Reference Field: a port of the official synthesis routine
// `igrf13syn` that reads its coefficient table (data/igrf13coeffs.txt; data/igrf14coeffs.txt loads with the same
// code), for the main field and its secular variation (SV).
//
// References:
//   [1] Alken, P. et al. (2021). International Geomagnetic Reference Field: the thirteenth generation.
//       Earth, Planets and Space 73:49, doi:10.1186/s40623-020-01288-x. Eq. 1 (potential, Schmidt
//       semi-normalised Gauss coefficients g_n^m, h_n^m, reference radius a = 6371.2 km), Eq. 2 (linear time
//       dependence between 5-year epochs, SV after the last epoch).
//   [2] igrf13syn, the official Fortran synthesis routine in igrf13.f (IAGA V-MOD; S. Macmillan, W. Brown,
//       2019/2020), https://www.ngdc.noaa.gov/IAGA/vmod/igrf13.f: date range and warning, the per-epoch degree
//       (nmx), the geodetic -> geocentric conversion, the recurrences, the pole branch and the final rotation.
//   [3] Langel, R. A. (1987). The main field. In J. A. Jacobs (ed.), Geomagnetism, vol. 1, Academic Press,
//       pp. 249-512: Schmidt semi-normalised associated Legendre functions and their recurrences.
//   [4] Winch, D. E., Ivers, D. J., Turner, J. P. R., Stening, R. J. (2005). Geomagnetism and Schmidt
//       quasi-normalization. Geophys. J. Int. 160, 487-504 (the normalisation, recurrences and derivative
//       identities of the Schmidt functions).
//   [5] NIMA TR8350.2 (2000), Table 3.1: WGS84 a and 1/f (adcs/geodesy.hpp).
//
// Conventions (those of igrf13syn [2]):
//   * Output x north, y east, z down; nT for the main field, nT/yr for SV; f = sqrt(x^2 + y^2 + z^2) (for SV it
//     is the norm of the SV vector, not dF/dt).
//   * `date` / `year_dec` is a decimal year (adcs/time.hpp). From the last epoch on, the field is the last
//     epoch's + (date - last) * SV; before it, linear between the bracketing epochs. The interval is chosen by
//     exact comparison (a date just below an epoch uses the interval that ends there: the single-precision
//     quirk of igrf13syn, which picks the previous epoch about a minute before 2000 ... 2020, is not copied).
//   * itype 1 (geodetic): alt = height above the WGS84 ellipsoid in km, colat = geodetic colatitude; output in the
//     local geodetic frame (z along the ellipsoid normal). itype 2 (geocentric): alt = radius in km, colat =
//     geocentric; x = -B_theta, y = B_phi, z = -B_r.
//   * Degree: each interval uses the highest degree with a non-zero coefficient at either of its ends (for the
//     IGRF-13 and -14 tables: 10 before 1995, 13 from 1995, as nmx in [2]). The sum always runs to
//     degree_capacity; the slots above an interval's degree hold zeros, which add exact zeros.
//   * Constants in double precision: WGS84 a = 6378.137 km, b = a (1 - f), f = 1/298.257223563 [5]; reference
//     radius 6371.2 km [1]. [2] keeps them (and deg -> rad) as single-precision literals, so a double port
//     differs from it by up to ~0.01 nT.
//   * field_ned_nT_batch: the hot path for many points at once, SIMD across points (one point per lane), the
//     kernel chosen at run time from the CPU (AVX-512F, AVX2, portable); bit-identical to field_ned_nT.
//   * field_ned_nT: on a CPU with AVX2 (chosen at run time) vectorised within the point (a Legendre row four
//     orders at a time, the (g, h) terms two orders at a time, every sum in the reference's order, no FMA);
//     bit-identical to the reference, the previous single-point code, which a CPU without AVX2 runs (for every
//     finite input; a NaN result may differ in its sign bit, which IEEE leaves to the operands' order).
// Invariants: a loaded model holds at least one epoch, strictly increasing epochs, a complete set of (n, m) for
//   1 <= n <= max_degree() <= degree_capacity, and an SV column that starts at the last epoch.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "adcs/geodesy.hpp"
#include "adcs/types.hpp"

namespace adcs {

/// A field vector in igrf13syn's output convention.
struct IgrfField {
  double x = 0;  // north, nT (nT/yr for SV)
  double y = 0;  // east, nT (nT/yr for SV)
  double z = 0;  // down, nT (nT/yr for SV)
  double f = 0;  // sqrt(x^2 + y^2 + z^2), same unit
};

class IgrfModel {
 public:
  static constexpr int degree_capacity = 13;  // highest degree a table may hold (IGRF-13 and -14: 13)

  /// Reads a coefficient table in the layout of igrf13coeffs.txt: `#` comment lines, descriptive lines, one
  /// header line `g/h n m <epoch> ... <epoch> <SV label "YYYY-YY">`, then one row `g|h n m <values>` per
  /// coefficient (nT; SV in nT/yr). Throws DataError naming the file and the line: missing file, no header,
  /// a row with the wrong number of columns, a non-numeric token, n or m out of range, duplicate or missing (n, m).
  static IgrfModel load(const std::string& path);
  /// The same reader over a table held in memory: `text` is the table, `origin` names it in messages (load()
  /// reads the file and calls this with its path). At most max_epochs epochs.
  static IgrfModel parse(const std::string& text, const std::string& origin);
  static constexpr int max_epochs = 1000;  // IGRF-13 has 25, IGRF-14 26: a guard against a runaway header

  const std::string& source() const { return source_; }  // the path given to load() (the origin of parse())
  const std::vector<double>& epochs() const { return epochs_; }
  double first_epoch() const { return epochs_.front(); }
  double last_epoch() const { return epochs_.back(); }
  /// End of the SV column's interval (2025 for "2020-25"); after it [2] warns that accuracy is reduced.
  double sv_end() const { return sv_end_; }
  /// Latest accepted date: sv_end() + (sv_end() - last_epoch()) = 2030 for IGRF-13 ([2] refuses beyond).
  double max_date() const { return max_date_; }
  /// True for dates after sv_end() (where [2] prints its warning): the caller warns once.
  bool in_extrapolation(double year_dec) const { return year_dec > sv_end_; }
  /// Highest degree in the table.
  int max_degree() const { return max_degree_; }
  /// Degree synthesised at `year_dec` (10 before 1995, 13 from 1995 for IGRF-13). Dates outside the table's
  /// range use its first or its last interval.
  int degree_at(double year_dec) const;

  /// igrf13syn [2] with validated inputs: `sv` false for the main field (nT), true for the SV (nT/yr);
  /// `date` in [first_epoch(), max_date()]; `itype` 1 (geodetic) or 2 (geocentric); `alt_km` finite (itype 1:
  /// height above WGS84, > -b; itype 2: radius, > 0); `colat_deg` in [0, 180]; `elong_deg` finite (any value).
  /// Throws ConfigError naming the argument, its value and the allowed range.
  IgrfField synth(bool sv, double date, int itype, double alt_km, double colat_deg, double elong_deg) const;

  /// Hot path of the simulation: the main field b_n in nT, in the NED frame at a geodetic point (lat, lon in rad,
  /// h in m) = synth(false, year_dec, 1, h/1000, 90 - lat_deg, lon_deg). Inputs are NOT checked (assumed
  /// valid: finite, |lat| <= pi/2, h > -b; a date outside the table's range extends its first or last interval).
  /// No allocation, no file access, no trig call per order m; the latitude's and longitude's sines and cosines
  /// by table and turn (small_rotation.hpp's sincos_by_table, within 1.1e-16 of libm's, absolute; beyond |x| =
  /// 6.5 rad, libm's), then the overload below.
  Vec3 field_ned_nT(double year_dec, const Geodetic& p) const;
  /// The same from the sines and cosines of the geodetic latitude and longitude and the height h_m (m), for a
  /// caller that has them already (the simulation's environment step): no trigonometry here.
  Vec3 field_ned_nT(double year_dec, double sin_lat, double cos_lat, double sin_lon, double cos_lon,
                    double h_m) const;

  /// The batched form of the hot path: b_n_nT[i] = field_ned_nT(year_dec[i], sin_lat[i], cos_lat[i],
  /// sin_lon[i], cos_lon[i], h_m[i]) for i < count, bit for bit (each SIMD lane does the scalar code's operations
  /// in its order, with no fused multiply-add), several points at a time. Inputs NOT checked, as field_ned_nT.
  struct Points {          // count points, structure of arrays (any alignment)
    const double* year_dec;  // decimal year
    const double* sin_lat;   // of the geodetic latitude
    const double* cos_lat;
    const double* sin_lon;   // of the longitude
    const double* cos_lon;
    const double* h_m;       // m, height above WGS84
  };
  /// Which implementation field_ned_nT_batch uses. automatic: the widest the CPU runs (checked at run time:
  /// avx512, else avx2, else portable); the others force one (tests compare them, bench times them).
  ///   scalar: field_ned_nT point by point; portable: 2 points at a time (SSE2 on x86-64, the compiler's vector
  ///   extension elsewhere; scalar without GCC/Clang); avx2: 4 points at a time (x86-64 with AVX2 only).
  ///   avx512: 8 points at a time (x86-64 with AVX-512F only).
  enum class Kernel { automatic, scalar, portable, avx2, avx512 };
  /// True when `kernel` runs on this CPU (automatic, scalar and portable always do).
  static bool kernel_available(Kernel kernel);
  /// The kernel `automatic` stands for on this CPU.
  static Kernel kernel_chosen();
  /// Throws ConfigError when a forced `kernel` does not run on this CPU.
  void field_ned_nT_batch(std::size_t count, const Points& p, Vec3* b_n_nT, Kernel kernel = Kernel::automatic) const;
  /// field_ned_nT (sines and cosines given) with a forced implementation, all bit-identical (tests compare them,
  /// bench times them). automatic: what field_ned_nT uses (avx512 where the CPU runs it, else avx2 where it
  /// does, else the reference); scalar and portable: the reference, the single-point code as it was before the
  /// vectorised one (eval_geodetic<false>, also synth's code); avx2: the vectorised single point (a Legendre row
  /// four orders at a time, the terms two orders at a time, the sums in the reference's order), compiled for
  /// AVX2 without FMA; avx512: the same eight and four orders at a time, for AVX-512F (its FMA left unused:
  /// igrf.cpp is compiled with -ffp-contract=off). Throws ConfigError when a forced kernel does not run on this
  /// CPU.
  /// (field_ned_nT_batch's `scalar`, by contrast, is field_ned_nT point by point, i.e. this function's
  /// `automatic`: the same bits either way.)
  Vec3 field_ned_nT(double year_dec, double sin_lat, double cos_lat, double sin_lon, double cos_lon, double h_m,
                    Kernel kernel) const;

 private:
  /// One (n, m) slot of an interval: the coefficients at its start epoch and their rate over it (each pair
  /// 16-byte aligned: the synthesis loads (g, h) and (dg, dh) as 2-vectors).
  struct alignas(16) Coef {
    double g, h;    // nT at the interval's start epoch (h = 0 for m = 0)
    double dg, dh;  // nT/yr over the interval (the SV column for the last one)
  };
  static constexpr int slot_count = (degree_capacity + 1) * (degree_capacity + 2) / 2;  // (n, m), 0 <= m <= n

  /// The field in geocentric spherical components (x = -B_theta, y = B_phi, z = -B_r) of interval `iv`, with
  /// the coefficients base + dt * rate (Sv false: nT) or the rates alone (Sv true: nT/yr), at radius `r_km`,
  /// geocentric colatitude (sin, cos) and longitude (cos, sin) [2]. Inputs assumed valid; finite at the poles
  /// (sin_th = 0). f is left 0.
  template <bool Sv>
  IgrfField sum_geocentric(std::size_t iv, double dt, double r_km, double sin_th, double cos_th, double cos_lon,
                           double sin_lon) const;
  /// Geodetic (itype 1) evaluation shared by synth() and field_ned_nT(): height above WGS84 in km and the
  /// geodetic colatitude's sin and cos; output in the local geodetic frame [2]. f is left 0.
  template <bool Sv>
  IgrfField eval_geodetic(std::size_t iv, double dt, double alt_km, double sin_th, double cos_th, double cos_lon,
                          double sin_lon) const;

  /// W points at a time (W = 2, 4 or 8: lanes of the compiler's vector extension), all in interval `iv`: dt, alt_km
  /// and the geodetic colatitude's (sin, cos) and the longitude's (cos, sin) per lane; lane l does exactly the
  /// operations of eval_geodetic<false> on its point. Defined in igrf.cpp only (inlined into each kernel).
  template <int W>
  void lanes_geodetic(std::size_t iv, const double* dt, const double* alt_km, const double* st, const double* ct,
                      const double* cl, const double* sl, Vec3* out) const;
  /// One of the kernels of field_ned_nT_batch: groups of W points of one interval go to lanes_geodetic<W>, the
  /// rest (a group across an epoch, the tail) point by point.
  template <int W>
  void batch_kernel(std::size_t count, const Points& p, Vec3* b_n_nT) const;
  void batch_portable(std::size_t count, const Points& p, Vec3* b_n_nT) const;
  void batch_avx2(std::size_t count, const Points& p, Vec3* b_n_nT) const;
  void batch_avx512(std::size_t count, const Points& p, Vec3* b_n_nT) const;

  /// The vectorised single point (field_ned_nT), built for AVX2: the operations of eval_geodetic<false> on each
  /// output, the Legendre recurrence of a row computed four orders m at a time, the (g, h) terms two orders at a
  /// time, every sum added in the reference's order.
  Vec3 point_avx2(std::size_t iv, double dt, double alt_km, double sin_th, double cos_th, double cos_lon,
                  double sin_lon) const;
  /// Their code, for W = 4 or 8 lanes (defined in igrf.cpp only, inlined into each).
  template <int W>
  Vec3 point_lanes(std::size_t iv, double dt, double alt_km, double sin_th, double cos_th, double cos_lon,
                   double sin_lon) const;
  /// The same for AVX-512F: the recurrence eight orders at a time, the terms four orders at a time.
  Vec3 point_avx512(std::size_t iv, double dt, double alt_km, double sin_th, double cos_th, double cos_lon,
                    double sin_lon) const;

  IgrfModel() = default;

  /// Index of the interval whose line is used at `year_dec`: i with epochs_[i] <= year_dec < epochs_[i + 1],
  /// the last (from the last epoch on, with SV) or the first (before the first epoch). Exact comparisons.
  std::size_t interval_at(double year_dec) const;

  std::string source_;
  std::vector<double> epochs_;
  double sv_end_ = 0;
  double max_date_ = 0;
  int max_degree_ = 0;
  std::vector<int> interval_degree_;  // per interval (one per epoch; the last runs from the last epoch with SV)
  std::vector<Coef> coef_;            // interval i, slot n(n+1)/2 + m at [i * slot_count + slot]
  // Recurrence factors of the Schmidt semi-normalised Legendre functions [3], [4], per slot:
  // P_n^m = rec_a (cos th) P_{n-1}^m - rec_b P_{n-2}^m for m < n; P_n^n = rec_a sin(th) P_{n-1}^{n-1}, n >= 2;
  // the derivative identities' sqrt(n^2 - m^2) (m >= 1; 0 for m = n) and sqrt(n (n+1) / 2) per degree n.
  std::array<double, slot_count> rec_a_{};
  std::array<double, slot_count> rec_b_{};
  std::array<double, slot_count> deriv_e_{};
  std::array<double, degree_capacity + 1> deriv_0_{};
  // The same factors for the vectorised single point, in a square layout: row n (0 <= n <= degree_capacity),
  // column m - 1 (1 <= m <= sq_cols, four orders per vector): rec_a_, rec_b_, deriv_e_ for m < n, 0 elsewhere
  // (P~_n^n has its own recurrence, computed apart).
  static constexpr int sq_cols = 16;
  std::array<double, (degree_capacity + 1) * sq_cols> sq_a_{};
  std::array<double, (degree_capacity + 1) * sq_cols> sq_b_{};
  std::array<double, (degree_capacity + 1) * sq_cols> sq_e_{};
  // The coefficients as (g, h) pairs for the vectorised single point: interval i at [i * 2 * pair_stride], the
  // pairs (g, h) of its slots, then at + pair_stride the pairs (dg, dh); the values of coef_, zero-padded: the
  // AVX-512 single point's last quad of degree 13 reads the pairs of three slots past the last (m = 14 .. 16).
  static constexpr std::size_t pair_stride = 2 * slot_count + 6;
  std::vector<double> pairs_;
};

}  // namespace adcs
