// test_igrf.cpp — IgrfModel (igrf.hpp) and the `sunsim igrf` calculator.
//
// 1. Reference vectors: 212 cases of the official igrf13syn (tests/data/igrf13_reference_vectors.txt, see
//    tests/data/README.md), within 0.02 nT per component and in F; the measured maxima are printed.
// 2. Poles: colat 0 and 180 (geodetic and geocentric) are finite and the limit of nearby colatitudes.
// 3. Time: continuity at every epoch; 2019.999999 belongs to the 2015-2020 interval (igrf13syn's
//    single-precision quirk is not copied); the SV equals the finite-difference rate of the main field.
// 4. IGRF-14 loads with the same code; 1900-2015 equals IGRF-13; 2022 differs slightly.
// 5. Malformed tables: DataError naming the file and the line. Bad arguments: ConfigError with value and range.
// 6. field_ned_nT (the simulation's hot path) equals synth(itype 1).
// 7. The real binary: stdin -> stdout, errors name the stdin line and give the documented exit codes.
// 8. field_ned_nT_batch (the batched, SIMD form) equals field_ned_nT bit for bit on every kernel this CPU runs
//    (scalar, portable, avx2, avx512, automatic): 100 000 random points along dates 1995-2030, 20 000 with random dates
//    (groups across epochs), the poles exactly, and the inputs of the 212 official reference vectors.
// 9. The vectorised single point (field_ned_nT: default, automatic, avx2, avx512) equals the previous single-point code
//    (Kernel::scalar, its operations unchanged) bit for bit (memcmp): 10^6 random points of IGRF-13 and 200 000
//    of IGRF-14 over each table's whole date range, heights 0-2000 km, plus the poles and the equator exactly,
//    every epoch and the range's ends.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/geodesy.hpp"
#include "adcs/igrf.hpp"
#include "adcs/units.hpp"

namespace {

using adcs::IgrfField;
using adcs::IgrfModel;

// Built with AddressSanitizer (GCC defines __SANITIZE_ADDRESS__; Clang has __has_feature).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool sanitized_build = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool sanitized_build = true;
#else
constexpr bool sanitized_build = false;
#endif
#else
constexpr bool sanitized_build = false;
#endif

const std::string igrf13_path = SUNSIM_SOURCE_DIR "/data/igrf13coeffs.txt";
const std::string igrf14_path = SUNSIM_SOURCE_DIR "/data/igrf14coeffs.txt";
const std::string vectors_path = SUNSIM_SOURCE_DIR "/tests/data/igrf13_reference_vectors.txt";

struct RefCase {
  int isv, itype;
  double date, alt, colat, elong, x, y, z, f;
};

std::vector<RefCase> read_reference_vectors() {
  std::ifstream in(vectors_path);
  REQUIRE(in.good());
  std::vector<RefCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    RefCase c{};
    ss >> c.isv >> c.date >> c.itype >> c.alt >> c.colat >> c.elong >> c.x >> c.y >> c.z >> c.f;
    REQUIRE(!ss.fail());
    cases.push_back(c);
  }
  return cases;
}

double max_abs_diff(const IgrfField& a, const IgrfField& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z), std::abs(a.f - b.f)});
}

/// A spread of inputs (geodetic and geocentric) used by the property tests.
struct Point {
  int itype;
  double alt, colat, elong;
};
const std::vector<Point> spread = {
    {1, 0.0, 90.0, 0.0},     {1, 400.0, 45.0, 10.0},  {1, 700.0, 135.0, 250.0}, {1, 1500.0, 5.0, 300.0},
    {1, -0.5, 170.0, 33.0},  {2, 6371.2, 60.0, 120.0}, {2, 6771.2, 100.0, 200.0}, {2, 12000.0, 20.0, 359.0},
};

/// A temporary file that deletes itself.
struct TempFile {
  std::filesystem::path path;
  explicit TempFile(const std::string& tag, const std::string& text) {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("sunsim_igrf_" + tag + "_" + std::to_string(rd()) + ".txt");
    std::ofstream(path) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string s;
  while (std::getline(in, s)) lines.push_back(s);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// The DataError message of loading `text`, or "" if it loads.
std::string load_error(const TempFile& f) {
  try {
    (void)IgrfModel::load(f.path.string());
  } catch (const adcs::DataError& e) {
    return e.what();
  }
  return "";
}

int line_of(const std::vector<std::string>& lines, const std::string& prefix) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(prefix, 0) == 0) return int(i) + 1;
  return -1;
}

}  // namespace

TEST_CASE("igrf: every official igrf13syn reference vector within 0.02 nT", "[igrf]") {
  // Numbers: tests/data/igrf13_reference_vectors.txt, 212 main-field cases (109 geodetic, 103 geocentric, poles
  // included) computed by the official igrf13syn (gfortran), see tests/data/README.md.
  // Tolerance 0.02 nT per component and in F: igrf13syn keeps its coefficients and constants (6371.2 km,
  // deg -> rad, WGS84 a^2, b^2) in single precision, which moves its results by up to ~0.01 nT from a
  // double-precision port (shared/data/README.md).
  const IgrfModel model = IgrfModel::load(igrf13_path);
  const auto cases = read_reference_vectors();
  REQUIRE(cases.size() == 212);
  double max_dx = 0, max_dy = 0, max_dz = 0, max_df = 0, max_rel = 0;
  for (const RefCase& c : cases) {
    const IgrfField b = model.synth(c.isv == 1, c.date, c.itype, c.alt, c.colat, c.elong);
    INFO("case " << c.date << " " << c.itype << " " << c.alt << " " << c.colat << " " << c.elong);
    CHECK(std::abs(b.x - c.x) <= 0.02);
    CHECK(std::abs(b.y - c.y) <= 0.02);
    CHECK(std::abs(b.z - c.z) <= 0.02);
    CHECK(std::abs(b.f - c.f) <= 0.02);
    max_dx = std::max(max_dx, std::abs(b.x - c.x));
    max_dy = std::max(max_dy, std::abs(b.y - c.y));
    max_dz = std::max(max_dz, std::abs(b.z - c.z));
    max_df = std::max(max_df, std::abs(b.f - c.f));
    max_rel = std::max(max_rel, std::hypot(b.x - c.x, b.y - c.y, b.z - c.z) / c.f);
  }
  std::ostringstream report;
  report << "igrf13syn reference vectors: " << cases.size() << " cases, max |dx| = " << max_dx
         << " nT, max |dy| = " << max_dy << " nT, max |dz| = " << max_dz << " nT, max |dF| = " << max_df
         << " nT, max |dB|/F = " << max_rel;
  WARN(report.str());
}

TEST_CASE("igrf: table facts of IGRF-13 (epochs and range and degree per interval)", "[igrf]") {
  // Numbers: the header of data/igrf13coeffs.txt (epochs 1900.0 .. 2020.0, SV "2020-25") and igrf13syn
  // (refuses dates outside 1900.0 .. 2030.0, warns after 2025.0, nmx = 10 before 1995.0, 13 from it).
  // Exact: these are table facts, no arithmetic.
  const IgrfModel model = IgrfModel::load(igrf13_path);
  CHECK(model.epochs().size() == 25);
  CHECK(model.first_epoch() == 1900.0);
  CHECK(model.last_epoch() == 2020.0);
  CHECK(model.sv_end() == 2025.0);
  CHECK(model.max_date() == 2030.0);
  CHECK(model.max_degree() == 13);
  CHECK(model.degree_at(1900.0) == 10);
  CHECK(model.degree_at(1994.999) == 10);
  CHECK(model.degree_at(1995.0) == 13);
  CHECK(model.degree_at(2022.42) == 13);
  CHECK(model.degree_at(2030.0) == 13);
  CHECK_FALSE(model.in_extrapolation(2025.0));
  CHECK(model.in_extrapolation(2025.001));
  CHECK(model.source() == igrf13_path);
}

TEST_CASE("igrf: poles are finite and the limit of nearby colatitudes", "[igrf]") {
  // Numbers: the field 1e-7 deg from each pole (on the same meridian) from synth itself, and the horizontal
  // intensity sqrt(x^2+y^2) and z, which at a pole cannot depend on the longitude given.
  // Tolerance 1e-3 nT: 1e-7 deg is 1.1 cm on the ground; the field changes by < 1e-3 nT over it (main-field
  // gradients are below ~30 nT/km), plus rounding ~1e-9 nT. At colat 0/180 igrf13syn's y = ... / sin(colat)
  // would be 0/0; the port carries P/sin(colat) by its own recurrence, which has the limit of the official
  // branch, at both poles.
  const IgrfModel model = IgrfModel::load(igrf13_path);
  for (int itype : {1, 2}) {
    for (double date : {1950.0, 2003.5, 2022.42}) {
      for (double alt : {0.0, 500.0, 3000.0}) {
        const double a = itype == 1 ? alt : 6371.2 + alt;
        for (double pole : {0.0, 180.0}) {
          const double near = pole == 0.0 ? 1e-7 : 180.0 - 1e-7;
          double h0 = -1, z0 = 0;
          for (double elong : {0.0, 37.0, 123.0, 270.0}) {
            INFO("itype " << itype << " date " << date << " alt " << a << " colat " << pole << " elong " << elong);
            const IgrfField b = model.synth(false, date, itype, a, pole, elong);
            const IgrfField bn = model.synth(false, date, itype, a, near, elong);
            REQUIRE(std::isfinite(b.x));
            REQUIRE(std::isfinite(b.y));
            REQUIRE(std::isfinite(b.z));
            CHECK(b.f > 1000.0);
            CHECK(std::abs(b.x - bn.x) < 1e-3);
            CHECK(std::abs(b.y - bn.y) < 1e-3);
            CHECK(std::abs(b.z - bn.z) < 1e-3);
            const double h = std::hypot(b.x, b.y);
            if (h0 < 0) {
              h0 = h;
              z0 = b.z;
            }
            CHECK(std::abs(h - h0) < 1e-6);
            CHECK(std::abs(b.z - z0) < 1e-6);
          }
        }
      }
    }
  }
}

TEST_CASE("igrf: continuous at every epoch and 2019.999999 is not the 2015 field", "[igrf]") {
  // Numbers: synth itself on either side of each epoch. Tolerance 1e-5 nT across 2e-9 yr: rates are below
  // ~200 nT/yr (4e-7 nT over 2e-9 yr) and rounding of the coefficients is ~1e-10 nT.
  // The quirk: igrf13syn picks the previous epoch's coefficients for about a minute before 2000 ... 2020
  // (single-precision 0.2 in its interval index), e.g. 2019.999999 returns the 2015.0 field
  // (shared/data/README.md). Here the date is compared exactly, so 2019.999999 is within 1e-3 nT of 2020.0
  // (rates < 200 nT/yr x 1e-6 yr) and hundreds of nT away from 2015.0.
  const IgrfModel model = IgrfModel::load(igrf13_path);
  const auto& epochs = model.epochs();
  for (std::size_t i = 1; i < epochs.size(); ++i) {
    const double e = epochs[i];
    for (const Point& p : spread) {
      INFO("epoch " << e << " itype " << p.itype << " colat " << p.colat);
      const IgrfField before = model.synth(false, e - 1e-9, p.itype, p.alt, p.colat, p.elong);
      const IgrfField at = model.synth(false, e, p.itype, p.alt, p.colat, p.elong);
      const IgrfField after = model.synth(false, e + 1e-9, p.itype, p.alt, p.colat, p.elong);
      CHECK(max_abs_diff(before, at) < 1e-5);
      CHECK(max_abs_diff(after, at) < 1e-5);
    }
  }
  for (double e : {2000.0, 2005.0, 2010.0, 2015.0, 2020.0}) {
    for (const Point& p : spread) {
      INFO("epoch " << e << " itype " << p.itype << " colat " << p.colat);
      const IgrfField just_before = model.synth(false, e - 1e-6, p.itype, p.alt, p.colat, p.elong);
      const IgrfField at = model.synth(false, e, p.itype, p.alt, p.colat, p.elong);
      const IgrfField previous = model.synth(false, e - 5.0, p.itype, p.alt, p.colat, p.elong);
      CHECK(max_abs_diff(just_before, at) < 1e-3);
      CHECK(max_abs_diff(just_before, previous) > 10.0);
    }
  }
}

TEST_CASE("igrf: SV equals the finite-difference rate of the main field", "[igrf]") {
  // Numbers: central differences of synth(main) over +-0.25 yr inside one interval vs synth(sv). The field is
  // linear in time within an interval [1, Eq. 2], so the difference is exact up to rounding: 5e4 nT x 1e-16 /
  // 0.5 yr ~ 1e-11 nT/yr; tolerance 1e-6 nT/yr. Also: at the last epoch on, the SV is the table's SV column.
  const IgrfModel model = IgrfModel::load(igrf13_path);
  const double h = 0.25;
  for (double date : {1902.6, 1957.3, 1993.0, 1997.5, 2003.7, 2017.2, 2022.42, 2027.0}) {
    for (const Point& p : spread) {
      INFO("date " << date << " itype " << p.itype << " colat " << p.colat);
      const IgrfField sv = model.synth(true, date, p.itype, p.alt, p.colat, p.elong);
      const IgrfField hi = model.synth(false, date + h, p.itype, p.alt, p.colat, p.elong);
      const IgrfField lo = model.synth(false, date - h, p.itype, p.alt, p.colat, p.elong);
      CHECK(std::abs((hi.x - lo.x) / (2 * h) - sv.x) < 1e-6);
      CHECK(std::abs((hi.y - lo.y) / (2 * h) - sv.y) < 1e-6);
      CHECK(std::abs((hi.z - lo.z) / (2 * h) - sv.z) < 1e-6);
      CHECK(sv.f == Approx(std::sqrt(sv.x * sv.x + sv.y * sv.y + sv.z * sv.z)).epsilon(1e-15));
      CHECK(sv.f > 1.0);
    }
  }
  // The SV column of IGRF-13 is constant from 2020.0: the same SV at 2020.0 and 2030.0.
  const IgrfField a = model.synth(true, 2020.0, 2, 6371.2, 30.0, 40.0);
  const IgrfField b = model.synth(true, 2030.0, 2, 6371.2, 30.0, 40.0);
  CHECK(max_abs_diff(a, b) == 0.0);
}

TEST_CASE("igrf: IGRF-14 loads with the same code and agrees with IGRF-13 up to 2015", "[igrf]") {
  // Numbers: data/igrf14coeffs.txt (IGRF-14 re-laid in the IGRF-13 layout, data/README.md): epochs 1900..2025,
  // SV "2025-30"; its 1900..2015 columns are IGRF-13's, so the same code gives bit-identical results up to
  // 2015.0 (exact comparison). After 2015 the 2020 DGRF (IGRF-14) replaces the 2020 IGRF (IGRF-13): the fields
  // differ by a few nT to some tens of nT (bounds 0.05 .. 300 nT, loose on purpose).
  const IgrfModel m13 = IgrfModel::load(igrf13_path);
  const IgrfModel m14 = IgrfModel::load(igrf14_path);
  CHECK(m14.first_epoch() == 1900.0);
  CHECK(m14.last_epoch() == 2025.0);
  CHECK(m14.epochs().size() == 26);
  CHECK(m14.sv_end() == 2030.0);
  CHECK(m14.max_date() == 2035.0);
  CHECK(m14.max_degree() == 13);
  for (double date : {1900.0, 1933.3, 1994.99, 1995.0, 2001.1, 2012.7, 2015.0}) {
    for (const Point& p : spread) {
      INFO("date " << date << " itype " << p.itype << " colat " << p.colat);
      const IgrfField a = m13.synth(false, date, p.itype, p.alt, p.colat, p.elong);
      const IgrfField b = m14.synth(false, date, p.itype, p.alt, p.colat, p.elong);
      CHECK(a.x == b.x);
      CHECK(a.y == b.y);
      CHECK(a.z == b.z);
    }
  }
  double max_diff_2022 = 0;
  for (const Point& p : spread) {
    const IgrfField a = m13.synth(false, 2022.0, p.itype, p.alt, p.colat, p.elong);
    const IgrfField b = m14.synth(false, 2022.0, p.itype, p.alt, p.colat, p.elong);
    const double d = std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
    INFO("itype " << p.itype << " colat " << p.colat << " |dB| " << d);
    CHECK(d > 0.05);
    CHECK(d < 300.0);
    max_diff_2022 = std::max(max_diff_2022, d);
  }
  WARN("IGRF-14 vs IGRF-13 at 2022.0 over the test points: max |dB| = " << max_diff_2022 << " nT");
}

TEST_CASE("igrf: field_ned_nT equals synth(itype 1)", "[igrf]") {
  // Numbers: synth(false, year, 1, h/1000, 90 - lat_deg, lon_deg) on a grid of points and dates.
  // Tolerance 1e-9 nT: the two differ by the rounding of the colatitude and by field_ned_nT's sines by table
  // (1e-16 rad x 1e5 nT/rad).
  const IgrfModel model = IgrfModel::load(igrf13_path);
  using adcs::units::deg;
  for (double year : {1931.2, 1999.0, 2022.42, 2026.5}) {
    for (double lat_deg : {-90.0, -63.0, -10.0, 0.0, 25.0, 89.9, 90.0}) {
      for (double lon_deg : {-170.0, -45.0, 0.0, 100.0, 179.0}) {
        for (double h : {-100.0, 0.0, 550e3, 3000e3}) {
          adcs::Geodetic g;
          g.lat = lat_deg * deg;
          g.lon = lon_deg * deg;
          g.h = h;
          const adcs::Vec3 b = model.field_ned_nT(year, g);
          const IgrfField s = model.synth(false, year, 1, h / 1000.0, 90.0 - lat_deg, lon_deg);
          INFO("year " << year << " lat " << lat_deg << " lon " << lon_deg << " h " << h);
          CHECK(std::abs(b.x() - s.x) < 1e-9);
          CHECK(std::abs(b.y() - s.y) < 1e-9);
          CHECK(std::abs(b.z() - s.z) < 1e-9);
        }
      }
    }
  }
}

namespace {

/// Inputs of field_ned_nT_batch as arrays (what IgrfModel::Points points into).
struct BatchInput {
  std::vector<double> year, sin_lat, cos_lat, sin_lon, cos_lon, h;
  void add(double y, double lat, double lon, double h_m) {
    year.push_back(y);
    sin_lat.push_back(std::sin(lat));
    cos_lat.push_back(std::cos(lat));
    sin_lon.push_back(std::sin(lon));
    cos_lon.push_back(std::cos(lon));
    h.push_back(h_m);
  }
  IgrfModel::Points points() const {
    return {year.data(), sin_lat.data(), cos_lat.data(), sin_lon.data(), cos_lon.data(), h.data()};
  }
};

/// The kernels this CPU runs (avx2 and avx512 only where it has them: else said).
std::vector<IgrfModel::Kernel> kernels_here() {
  using K = IgrfModel::Kernel;
  std::vector<K> ks = {K::automatic, K::scalar, K::portable};
  if (IgrfModel::kernel_available(K::avx2))
    ks.push_back(K::avx2);
  else
    WARN("this CPU has no AVX2: the avx2 kernel is not tested here");
  if (IgrfModel::kernel_available(K::avx512))
    ks.push_back(K::avx512);
  else
    WARN("this CPU has no AVX-512F: the avx512 kernel is not tested here");
  return ks;
}

/// Number of points whose batched field differs in any bit-visible way (==) from field_ned_nT's, per kernel.
long batch_mismatches(const IgrfModel& model, const BatchInput& in, IgrfModel::Kernel kernel) {
  const std::size_t n = in.year.size();
  std::vector<adcs::Vec3> got(n, adcs::Vec3::Constant(-1.0));
  model.field_ned_nT_batch(n, in.points(), got.data(), kernel);
  long bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const adcs::Vec3 ref =
        model.field_ned_nT(in.year[i], in.sin_lat[i], in.cos_lat[i], in.sin_lon[i], in.cos_lon[i], in.h[i]);
    if (!(got[i].x() == ref.x() && got[i].y() == ref.y() && got[i].z() == ref.z())) {
      if (bad < 3)
        UNSCOPED_INFO("point " << i << " year " << in.year[i] << " h " << in.h[i] << ": batch ("
                               << got[i].transpose() << ") != scalar (" << ref.transpose() << ")");
      ++bad;
    }
  }
  return bad;
}

}  // namespace

TEST_CASE("igrf: field_ned_nT_batch is bit-identical to field_ned_nT on every kernel", "[igrf]") {
  // Numbers: field_ned_nT itself, point by point, is the reference. Tolerance none (== on every double): each
  // lane does the scalar operations in the scalar order without fused multiply-adds, so the bits must agree.
  const IgrfModel model = IgrfModel::load(igrf13_path);
  using adcs::units::deg;
  std::mt19937_64 rng(20240615);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto random_lat = [&] { return std::asin(2.0 * u(rng) - 1.0); };  // uniform over the sphere
  const auto random_lon = [&] { return (u(rng) * 360.0 - 180.0) * deg; };
  const auto random_h = [&] {  // mostly low orbits, some up to beyond GEO, a few below the ellipsoid
    const double v = u(rng);
    return v < 0.8 ? 200e3 + v / 0.8 * 1800e3 : v < 0.98 ? 2000e3 + (v - 0.8) / 0.18 * 40000e3 : -500.0;
  };

  // (a) dates along 1995-2030 in order, as a run's samples are (groups of 2 or 4 share an interval but near
  // the epochs 2000 ... 2025), each point anywhere: 100 000 points; n not a multiple of 2, 4, 8 (a tail).
  BatchInput along;
  const int n_along = 100003;
  for (int i = 0; i < n_along; ++i)
    along.add(1995.0 + 35.0 * i / (n_along - 1), random_lat(), random_lon(), random_h());
  // (b) random dates 1995-2030: most groups straddle an epoch (the point-by-point fallback of a group).
  BatchInput mixed;
  for (int i = 0; i < 20000; ++i) mixed.add(1995.0 + 35.0 * u(rng), random_lat(), random_lon(), random_h());
  // (c) the poles exactly (cos lat = 0) and the equator, at dates inside one interval.
  BatchInput poles;
  for (int i = 0; i < 64; ++i) {
    const double lon = random_lon();
    const double y = 2021.0 + 0.01 * i;
    const double sl = i % 3 == 0 ? 1.0 : i % 3 == 1 ? -1.0 : 0.0, cl = i % 3 == 2 ? 1.0 : 0.0;
    poles.year.push_back(y);
    poles.sin_lat.push_back(sl);
    poles.cos_lat.push_back(cl);
    poles.sin_lon.push_back(std::sin(lon));
    poles.cos_lon.push_back(std::cos(lon));
    poles.h.push_back(random_h());
  }
  // (d) the dates, heights and positions of the 212 official reference vectors (1900-2030, degrees 10 and 13),
  // each taken as a geodetic point (the geocentric cases' radius as a height), in the file's order.
  BatchInput official;
  for (const RefCase& c : read_reference_vectors())
    official.add(c.date, (90.0 - c.colat) * deg, c.elong * deg, c.alt * 1000.0);
  REQUIRE(official.year.size() == 212);

  CHECK(IgrfModel::kernel_available(IgrfModel::kernel_chosen()));
  for (const IgrfModel::Kernel k : kernels_here()) {
    INFO("kernel " << static_cast<int>(k));
    CHECK(batch_mismatches(model, along, k) == 0);
    CHECK(batch_mismatches(model, mixed, k) == 0);
    CHECK(batch_mismatches(model, poles, k) == 0);
    CHECK(batch_mismatches(model, official, k) == 0);
  }
  // The official vectors' geodetic main-field cases, in one batch (the automatic kernel), are within the 0.02 nT
  // of the first test case (the same reason).
  std::vector<RefCase> geodetic;
  BatchInput in;
  for (const RefCase& c : read_reference_vectors()) {
    if (c.isv != 0 || c.itype != 1) continue;
    geodetic.push_back(c);
    in.add(c.date, (90.0 - c.colat) * deg, c.elong * deg, c.alt * 1000.0);
  }
  REQUIRE(geodetic.size() > 100);
  std::vector<adcs::Vec3> b(geodetic.size());
  model.field_ned_nT_batch(b.size(), in.points(), b.data());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const RefCase& c = geodetic[i];
    INFO("case " << c.date << " " << c.alt << " " << c.colat << " " << c.elong);
    CHECK(std::abs(b[i].x() - c.x) <= 0.02);
    CHECK(std::abs(b[i].y() - c.y) <= 0.02);
    CHECK(std::abs(b[i].z() - c.z) <= 0.02);
  }
}

TEST_CASE("igrf: synth validates its arguments (ConfigError naming value and range)", "[igrf]") {
  // Numbers: igrf13syn's date range 1900.0 .. 2030.0, itype 1/2, colat 0..180. Exact messages' parts.
  const IgrfModel model = IgrfModel::load(igrf13_path);
  auto message = [&](double date, int itype, double alt, double colat, double elong) -> std::string {
    try {
      (void)model.synth(false, date, itype, alt, colat, elong);
    } catch (const adcs::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string m1 = message(1899.5, 1, 0, 45, 0);
  CHECK_THAT(m1, Catch::Contains("date 1899.5") && Catch::Contains("1900.0–2030.0") &&
                     Catch::Contains("igrf13coeffs.txt"));
  CHECK_THAT(message(2030.001, 1, 0, 45, 0), Catch::Contains("date 2030.001"));
  CHECK_THAT(message(std::nan(""), 1, 0, 45, 0), Catch::Contains("date nan"));
  CHECK_THAT(message(2022, 3, 0, 45, 0), Catch::Contains("itype 3"));
  CHECK_THAT(message(2022, 1, 0, -0.1, 0), Catch::Contains("colat_deg -0.1") && Catch::Contains("[0, 180]"));
  CHECK_THAT(message(2022, 1, 0, 180.5, 0), Catch::Contains("colat_deg 180.5"));
  CHECK_THAT(message(2022, 1, std::nan(""), 45, 0), Catch::Contains("alt_km nan"));
  CHECK_THAT(message(2022, 2, 0.0, 45, 0), Catch::Contains("alt_km 0") && Catch::Contains("> 0"));
  CHECK_THAT(message(2022, 1, -7000.0, 45, 0), Catch::Contains("alt_km -7000"));
  CHECK_THAT(message(2022, 1, 0, 45, INFINITY), Catch::Contains("elong_deg inf"));
  // Accepted: the ends of the range, any longitude (wrapped by the trigonometry).
  CHECK(message(1900.0, 1, 0, 45, 0).empty());
  CHECK(message(2030.0, 2, 6371.2, 0, 0).empty());
  const IgrfField a = model.synth(false, 2022.5, 1, 400, 45, 10);
  const IgrfField b = model.synth(false, 2022.5, 1, 400, 45, 10 + 720);
  const IgrfField c = model.synth(false, 2022.5, 1, 400, 45, 10 - 360);
  CHECK(max_abs_diff(a, b) < 1e-8);
  CHECK(max_abs_diff(a, c) < 1e-8);
}

TEST_CASE("igrf: malformed tables give DataError naming the file and the line", "[igrf]") {
  // Numbers: data/igrf13coeffs.txt with one defect each; the line numbers are those of the defect.
  const auto good = read_lines(igrf13_path);
  const int header = line_of(good, "g/h n m");
  const int row_g21 = line_of(good, "g  2  1");
  const int row_g32 = line_of(good, "g  3  2");
  REQUIRE(header == 4);
  REQUIRE(row_g21 > header);

  SECTION("missing file") {
    const std::string path = "/nonexistent/dir/igrf_missing_table.txt";
    std::string msg;
    try {
      (void)IgrfModel::load(path);
    } catch (const adcs::DataError& e) {
      msg = e.what();
    }
    CHECK_THAT(msg, Catch::Contains(path));
  }
  SECTION("truncated row") {
    auto lines = good;
    lines[row_g21 - 1] = lines[row_g21 - 1].substr(0, lines[row_g21 - 1].size() / 2);
    const TempFile f("truncated", join(lines));
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":" + std::to_string(row_g21) + ":") &&
                                  Catch::Contains("truncated row"));
  }
  SECTION("non-numeric token") {
    auto lines = good;
    lines[row_g21 - 1].replace(lines[row_g21 - 1].find(" 2905 "), 6, " 29x5 ");  // g 2 1 at 1900.0
    const TempFile f("nonnumeric", join(lines));
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":" + std::to_string(row_g21) + ":") &&
                                  Catch::Contains("'29x5'") && Catch::Contains("epoch 1900.0"));
  }
  SECTION("duplicate (n, m)") {
    auto lines = good;
    lines.insert(lines.begin() + row_g32, lines[row_g21 - 1]);  // a second g 2 1 after g 3 2
    const TempFile f("duplicate", join(lines));
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":" + std::to_string(row_g32 + 1) + ":") &&
                                  Catch::Contains("duplicate coefficient g 2 1") &&
                                  Catch::Contains("first at line " + std::to_string(row_g21)));
  }
  SECTION("missing (n, m)") {
    auto lines = good;
    lines.erase(lines.begin() + (row_g32 - 1));
    const TempFile f("missing", join(lines));
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":" + std::to_string(good.size() - 1) + ":") &&
                                  Catch::Contains("coefficient g 3 2"));
  }
  SECTION("no header") {
    auto lines = good;
    lines.erase(lines.begin() + (header - 1));
    const TempFile f("noheader", join(lines));
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":" + std::to_string(header) + ":") &&
                                  Catch::Contains("before the header"));
  }
  SECTION("empty file") {
    const TempFile f("empty", "");
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":0:") && Catch::Contains("without a header"));
  }
  SECTION("SV label that does not start at the last epoch") {
    auto lines = good;
    lines[header - 1].replace(lines[header - 1].find("2020-25"), 7, "2015-20");
    const TempFile f("svlabel", join(lines));
    CHECK_THAT(load_error(f), Catch::Contains(f.path.string() + ":" + std::to_string(header) + ":") &&
                                  Catch::Contains("2015-20"));
  }
  SECTION("the unmodified copy loads") {
    const TempFile f("good", join(good));
    CHECK(load_error(f).empty());
  }
}

namespace {
struct Run {
  int status;
  std::string output;  // stdout and stderr
};

Run run_binary(const std::string& args, const std::string& stdin_text) {
  const TempFile input("stdin", stdin_text);
  const std::string cmd = "\"" SUNSIM_BINARY "\" " + args + " < \"" + input.path.string() + "\" 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return Run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string line_17g(const IgrfField& b) {
  std::string s;
  for (double v : {b.x, b.y, b.z, b.f}) {
    char buf[40];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    if (!s.empty()) s += ' ';
    s.append(buf, res.ptr);
  }
  return s + "\n";
}
}  // namespace

TEST_CASE("igrf: the sunsim igrf calculator (real binary)", "[igrf]") {
  // Numbers: IgrfModel::synth on the same inputs, printed with 17 significant digits: the calculator must
  // print exactly the same text. Exit codes from apps/sunsim/commands.hpp (3 config/input value, 4 data/stdin).
  REQUIRE(std::filesystem::exists(SUNSIM_BINARY));
  const IgrfModel m13 = IgrfModel::load(igrf13_path);
  const IgrfModel m14 = IgrfModel::load(igrf14_path);
  const std::string input = "# date itype alt colat elong\n\n2022.5 1 400 45 10\n  2000 2 6771.2 90 -30\n";
  const std::string expect13 =
      line_17g(m13.synth(false, 2022.5, 1, 400, 45, 10)) + line_17g(m13.synth(false, 2000, 2, 6771.2, 90, -30));
  SECTION("main field") {
    const Run r = run_binary("igrf", input);
    CHECK(r.status == 0);
    CHECK(r.output == expect13);
  }
  SECTION("--coeffs gives the same as the default") {
    const Run r = run_binary("igrf --coeffs \"" + igrf13_path + "\"", input);
    CHECK(r.status == 0);
    CHECK(r.output == expect13);
  }
  SECTION("--sv") {
    const Run r = run_binary("igrf --sv", input);
    CHECK(r.status == 0);
    CHECK(r.output ==
          line_17g(m13.synth(true, 2022.5, 1, 400, 45, 10)) + line_17g(m13.synth(true, 2000, 2, 6771.2, 90, -30)));
  }
  SECTION("--model igrf14") {
    const Run r = run_binary("igrf --model igrf14", input);
    CHECK(r.status == 0);
    CHECK(r.output == line_17g(m14.synth(false, 2022.5, 1, 400, 45, 10)) +
                          line_17g(m14.synth(false, 2000, 2, 6771.2, 90, -30)));
  }
  SECTION("malformed line: exit 4 naming the line") {
    const Run r = run_binary("igrf", "2022.5 1 400 45 10\n# comment\n2022.5 1 400 45\n");
    CHECK(r.status == 4);
    CHECK_THAT(r.output, Catch::Contains("stdin line 3") && Catch::Contains("expected 5 numbers"));
  }
  SECTION("trailing junk: exit 4") {
    const Run r = run_binary("igrf", "2022.5 1 400 45 10x\n");
    CHECK(r.status == 4);
    CHECK_THAT(r.output, Catch::Contains("stdin line 1"));
  }
  SECTION("out-of-range value: exit 3 naming the line") {
    const Run r = run_binary("igrf", "2022.5 1 400 45 10\n1850 1 400 45 10\n");
    CHECK(r.status == 3);
    CHECK_THAT(r.output, Catch::Contains("stdin line 2") && Catch::Contains("date 1850"));
  }
  SECTION("extrapolation: one warning for several dates") {
    const Run r = run_binary("igrf", "2026 1 400 45 10\n2027 1 400 45 10\n");
    CHECK(r.status == 0);
    std::size_t count = 0;
    for (std::size_t pos = r.output.find("warning"); pos != std::string::npos;
         pos = r.output.find("warning", pos + 1))
      ++count;
    CHECK(count == 1);
  }
  SECTION("missing table: exit 4") {
    const Run r = run_binary("igrf --coeffs /nonexistent/table.txt", "2022.5 1 400 45 10\n");
    CHECK(r.status == 4);
    CHECK_THAT(r.output, Catch::Contains("/nonexistent/table.txt"));
  }
}

namespace {

/// Points of field_ned_nT whose result differs in any bit (memcmp of the three doubles) from the reference's
/// (Kernel::scalar: the single-point code as it was before the vectorised one, its operations unchanged in
/// igrf.cpp as eval_geodetic<false> and sum_geocentric<false>, the code synth runs; the geodetic conversion and
/// the longitude table are helpers both paths call), for each forced variant and the default.
struct PointCheck {
  std::vector<IgrfModel::Kernel> kernels;  // besides the default overload
  long points = 0;
  std::vector<long> bad;  // per kernel, then the default overload last
  void run(const IgrfModel& model, double y, double sl, double cl, double so, double co, double h) {
    ++points;
    const adcs::Vec3 ref = model.field_ned_nT(y, sl, cl, so, co, h, IgrfModel::Kernel::scalar);
    for (std::size_t i = 0; i <= kernels.size(); ++i) {
      const adcs::Vec3 got = i < kernels.size() ? model.field_ned_nT(y, sl, cl, so, co, h, kernels[i])
                                                : model.field_ned_nT(y, sl, cl, so, co, h);
      if (std::memcmp(got.data(), ref.data(), 3 * sizeof(double)) != 0) {
        if (bad[i] < 3)
          UNSCOPED_INFO("variant " << i << " year " << y << " sin_lat " << sl << " cos_lat " << cl << " sin_lon "
                                   << so << " cos_lon " << co << " h " << h << ": (" << got.transpose()
                                   << ") != reference (" << ref.transpose() << ")");
        ++bad[i];
      }
    }
  }
};

}  // namespace

TEST_CASE("igrf: the vectorised field_ned_nT equals the previous single-point code bit for bit on 10^6 points",
          "[igrf]") {
  // Numbers: the reference is the previous code itself (Kernel::scalar). Tolerance none: memcmp of the doubles
  // (the sign of a zero and every last bit): the vectorised code does each output's operations in the same
  // order, without fused multiply-adds.
  using K = IgrfModel::Kernel;
  PointCheck check;
  check.kernels = {K::automatic, K::portable};
  if (IgrfModel::kernel_available(K::avx2))
    check.kernels.push_back(K::avx2);
  else
    WARN("this CPU has no AVX2: the avx2 variant of field_ned_nT is not tested here");
  if (IgrfModel::kernel_available(K::avx512))
    check.kernels.push_back(K::avx512);
  else
    WARN("this CPU has no AVX-512F: the avx512 variant of field_ned_nT is not tested here");
  check.bad.assign(check.kernels.size() + 1, 0);
  std::mt19937_64 rng(0x1A2B3C4D5E6F7788ull);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pi = 3.14159265358979323846;

  for (const std::string& path : {igrf13_path, igrf14_path}) {
    const IgrfModel model = IgrfModel::load(path);
    const double y0 = model.first_epoch(), y1 = model.max_date();
    // Under ASan + UBSan (./test.sh's second pass) a twentieth: the sanitizers check memory and arithmetic on
    // the same code paths (every special point of (b) still runs), and the full million took 132 s there,
    // the longest test of that pass; the Release pass runs all of them.
    const long n_random = (path == igrf13_path ? 1000000 : 200000) / (sanitized_build ? 20 : 1);
    // (a) random points: any date of the table's range (degree-10 and degree-13 intervals, the SV after the
    // last epoch), latitude uniform over the sphere, any longitude, heights 0-2000 km.
    for (long i = 0; i < n_random; ++i) {
      const double y = y0 + (y1 - y0) * u(rng);
      const double lat = std::asin(2.0 * u(rng) - 1.0), lon = (2.0 * u(rng) - 1.0) * pi;
      const double h = 2000e3 * u(rng);
      check.run(model, y, std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon), h);
    }
    // (b) special points: the poles and the equator exactly, the meridians 0 and 180 deg exactly, heights 0 and
    // 2000 km and a few outside (below the ellipsoid, GEO), every epoch, the range's ends and just below epochs.
    // (and dates ~1e300 years away, where the coefficients g + dt dg overflow: the same infinities and NaNs)
    std::vector<double> dates = {y0, y1, model.sv_end(), 2022.42, 1e300, -1e300, 1e307, -1e307};
    for (const double e : model.epochs()) {
      dates.push_back(e);
      dates.push_back(std::nextafter(e, 0.0));
    }
    const double lats[][2] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {std::sin(1e-9), std::cos(1e-9)},
                              {std::sin(pi / 2 - 1e-9), std::cos(pi / 2 - 1e-9)}, {-0.0, 1.0}};
    const double lons[][2] = {{0.0, 1.0}, {0.0, -1.0}, {1.0, 0.0}, {-1.0, 0.0}, {std::sin(2.0), std::cos(2.0)}};
    const double heights[] = {0.0, 2000e3, 400e3, -500.0, 35786e3};
    for (const double y : dates)
      for (const auto& la : lats)
        for (const auto& lo : lons)
          for (const double h : heights) check.run(model, y, la[0], la[1], lo[0], lo[1], h);
    // (c) random points at the poles and on the equator (the recurrence's zero lanes), random dates and heights.
    for (int i = 0; i < 20000; ++i) {
      const double y = y0 + (y1 - y0) * u(rng), lon = (2.0 * u(rng) - 1.0) * pi, h = 2000e3 * u(rng);
      const double sl = i % 3 == 0 ? 1.0 : i % 3 == 1 ? -1.0 : 0.0, cl = i % 3 == 2 ? 1.0 : 0.0;
      check.run(model, y, sl, cl, std::sin(lon), std::cos(lon), h);
    }
  }
  INFO("points compared: " << check.points);
  CHECK(check.points >= (sanitized_build ? 1000000 / 20 : 1000000));
  for (std::size_t i = 0; i < check.bad.size(); ++i) {
    INFO("variant " << i << " (the last: the default overload)");
    CHECK(check.bad[i] == 0);
  }
  // A forced kernel the CPU lacks is refused, as field_ned_nT_batch does.
  for (const K k : {K::avx2, K::avx512}) {
    if (IgrfModel::kernel_available(k)) continue;
    const IgrfModel model = IgrfModel::load(igrf13_path);
    CHECK_THROWS_AS(model.field_ned_nT(2022.0, 0.5, std::sqrt(0.75), 0.0, 1.0, 400e3, k), adcs::ConfigError);
  }
}
