// environment.hpp — the environment at a control sample, a function of time only (STYLE.md step 1): the orbit
// source (two-body or SGP4, TEME), Earth rotation, the IGRF field, the Sun source (fixed at the epoch or moving)
// and the shadow function; computed ahead of the integration, a block of samples at a time, on a second thread.
//
// References: [1] the assignment (two-body orbit, GMST-only TEME -> PEF, IGRF-13, the Sun fixed at the epoch);
//   [2] STYLE.md "One simulation step"; the models' own headers (orbit, sgp4, sun, sun_erfa, eclipse, igrf).
// Conventions: inertial i = TEME; e = PEF; the field b_i in tesla, inertial; s_i the unit vector Earth -> Sun;
//   r_sun_i the Earth -> Sun vector in m; sun_fraction the shadow function nu in [0, 1] (1 sunlit).
//   Nothing here depends on the attitude, so the values at k are those of Environment::at(k * dt), bit for bit,
//   whichever thread computes them.
#pragma once
#include <array>
#include <deque>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "adcs/eclipse.hpp"
#include "adcs/orbit.hpp"
#include "adcs/time.hpp"
#include "adcs/types.hpp"

namespace adcs {

struct Sgp4State;

class IgrfModel;

enum class OrbitModel { two_body, sgp4 };
enum class SunModel { fixed_at_epoch, almanac, erfa };

/// One instant of the environment.
struct EnvironmentSample {
  OrbitState orbit;           // r_i (m), v_i (m/s), anomalies (osculating, for SGP4)
  Mat3 D_e_i;                 // TEME -> PEF
  Vec3 b_i;                   // T, geomagnetic field, inertial components
  Vec3 s_i;                   // unit, toward the Sun: from the Earth with sun.model fixed_at_epoch (the
                              //   assignment), from the satellite with a moving Sun
  double sun_distance = 0;    // m, the distance along s_i
  double sun_fraction = 1;    // shadow function at the satellite
  double density = 0;         // kg/m^3, atmospheric density at the satellite (0 unless asked for)
  bool anomalies_pending = false;  // SGP4 in a batch (at_many): orbit.nu, E, M not computed yet (NaN); they are
                                   //   output-only, so the run fills them for its output rows alone
  bool true_anomaly_pending = false;  // two-body in a batch: orbit.nu alone not computed yet (NaN; E and M are)
};

/// The osculating anomalies nu, E, M of an orbit state from its r_i, v_i (RV2COE).
void osculating_anomalies(OrbitState& o);

/// What the environment is made of (SI; the config reader fills it).
struct EnvironmentSettings {
  UtcCalendar epoch_utc;                    // t = 0
  double duration = 86400;                  // s, the span at() will be asked for (sun.model erfa tabulates it)
  OrbitModel orbit_model = OrbitModel::two_body;
  KeplerElements elements;                  // two_body
  std::vector<std::string> tle;             // sgp4: the two lines (optionally a name line first)
  SunModel sun_model = SunModel::fixed_at_epoch;
  EclipseModel eclipse_model{};             // none (value 0)
  bool density = false;                     // compute the atmospheric density (drag on)
};

/// The environment's sources, built once; at(t) is const and thread-safe.
class Environment {
 public:
  /// Throws ConfigError for bad settings (a TLE refused by its parser, an SGP4 initialisation error).
  Environment(const EnvironmentSettings& s, const IgrfModel& igrf);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;
  /// The environment at t seconds after the epoch. Throws NumericalError with t and the reason when the orbit
  /// source fails (an SGP4 error: the orbit has decayed, ...).
  EnvironmentSample at(double t) const;
  /// s.orbit with its pending anomalies filled (output-only; at_many leaves them to the rows that print them):
  /// SGP4's osculating ones from r, v (osculating_anomalies), the two-body true anomaly from E
  /// (true_from_eccentric); the values are bit for bit those of at().
  OrbitState orbit_with_anomalies(const EnvironmentSample& s) const;
  /// The environment at t[0], ..., t[n-1]: out[i] = at(t[i]) bit for bit (the output-only anomalies left pending,
  /// NaN: orbit_with_anomalies gives at()'s), with the field evaluated several
  /// samples at a time (IgrfModel::field_ned_nT_batch): the orbit and the geodetic points of all the samples
  /// first, then the field, then the rest. Throws as at() does, for the first t that fails.
  void at_many(const double* t, std::size_t n, EnvironmentSample* out) const;
  const EnvironmentSettings& settings() const { return s_; }
  /// The shadow function at r_i (m) with the Sun along s_i at sun_distance (m), as at() computes it (1 without
  /// an eclipse model): for the stream's interpolated samples.
  double shadow(const Vec3& r_i, const Vec3& s_i, double sun_distance) const;
  /// SGP4: seconds from the TLE's epoch to the run's (tsince = tle_offset() + t); 0 for two-body.
  double tle_offset() const;

 private:
  struct Sources;
  /// The IGRF inputs at one sample: decimal year, geodetic latitude's and longitude's sin and cos, height (m).
  struct FieldPoint {
    double year_dec, sin_lat, cos_lat, sin_lon, cos_lon, h;
    JulianDate jd;  // the sample's date (the moving Sun's input too)
  };
  /// at()'s first part for t[i] into out[i] and fps[i], i < n: the orbit, D_e_i, and the geodetic point the field
  /// needs, each step for the samples side by side (the same bits as one at a time).
  void orbit_and_points(const double* t, std::size_t n, EnvironmentSample* out, FieldPoint* fps) const;
  /// at_many's two ways: in pieces, each step side by side (the computation), and sample after sample (where
  /// a sample failed: the error the samples in order meet first).
  void at_many_pieces(const double* t, std::size_t n, EnvironmentSample* out) const;
  void at_many_in_order(const double* t, std::size_t n, EnvironmentSample* out) const;
  /// The field (nT, NED) at the points fps[i], i < n, batched (IgrfModel::field_ned_nT_batch).
  void field_at(const FieldPoint* fps, std::size_t n, Vec3* b_n_nT) const;
  /// An SGP4 state into the sample at t (its orbit); throws NumericalError, with t, if SGP4 failed there.
  void sgp4_sample(double t, const Sgp4State& st, EnvironmentSample& env) const;
  /// at()'s last part, given the field b_n_nT (nT, NED) at fp: b_i, the Sun, the shadow, the density.
  /// r_sun: the Sun's position from the Earth at t (sun_from_earth) if already computed (a moving Sun).
  void complete(double t, const FieldPoint& fp, const Vec3& b_n_nT, EnvironmentSample& env,
                const Vec3* r_sun = nullptr) const;
  /// The moving Sun's position from the Earth at t, m, inertial (the almanac, or linear between the ERFA nodes).
  Vec3 sun_from_earth(double t) const;
  /// sun_from_earth(t[i]) into out[i], i < n, bit for bit, from the dates fps[i].jd (orbit_and_points'), the
  /// Almanac's side by side (sun_vectors_by_table).
  void suns_from_earth(const double* t, const FieldPoint* fps, std::size_t n, Vec3* out) const;
  EnvironmentSettings s_;
  const IgrfModel& igrf_;
  JulianDate jd0_;
  std::unique_ptr<Sources> src_;
};

/// The environment at every control sample k = 0..n (t = k dt), computed ahead, a block at a time, on a
/// second thread (or inline when `ahead` is false); the values are those of Environment::at(), bit for bit.
/// Blocks grow from first_block samples, doubling up to block: the run starts after a short first block (its
/// start-up) and the thread stays ahead of the loop from there on.
class EnvironmentStream {
 public:
  static constexpr long block = 4096;
  static constexpr long first_block = 256;
  /// Blocks computed ahead at once, each on its own thread (ahead = true). The environment is a function of t
  /// alone, so blocks are independent and the values the same bits however many are in flight; the exact one
  /// costs more per sample than the main thread's step, and with one block ahead the main thread waited on it
  /// with a core idle. 24-h case4000, process wall on 2 cores (medians of 7, side by side): 1 block ahead
  /// 0.86 s, 2: 0.66 s, 3: 0.61 s, 4: 0.59 s; peak memory 15.6 / 19.6 / 23.7 / 26.7 MB (a block is 4096
  /// samples of ~230 bytes, and each thread has its allocator arena), whatever the run's duration. Three: most
  /// of the gain, five threads at most in a run.
  static constexpr int blocks_ahead = 3;
  /// The first sample of block b: 0, 256, 768, 1792, 3840, then 4096 apart.
  static long block_start(long b);
  /// every > 1: only every `every`-th sample is exact (at_many); the ones between are interpolated: a quintic
  /// through the six nearest exact samples (Lagrange; at the ends the first or last six) for the position,
  /// velocity, field, Sun direction and distance, density and D_e_i, and the shadow function evaluated exactly
  /// at the interpolated position and Sun (a constant Sun copied); their anomalies are left pending
  /// (orbit_with_anomalies). n must then be a whole multiple of `every`; a run shorter than five intervals is exact.
  /// An orbit that fails (an SGP4 error) is reported at the knot that fails, up to three intervals after the
  /// first control sample that needs it.
  /// Why a quintic: at knots 5 s apart its error is already mostly the exact samples' own rounding jitter (the
  /// field's 1.6e-11 relative comes mainly from GMST's argument, up to ~1.8e-11 rad, and hardly shrinks with
  /// closer knots; the quintic's own share is ~2e-8 nT inside, ~1e-7 nT in the end intervals); a cubic needs
  /// knots 1 s apart for that (at 5 s: 3.6e-9 relative).
  static constexpr long nodes = 6;
  /// What a run reads at every sample (every > 1): the field, the Sun's direction and distance and the shadow
  /// function always; the orbit (position, velocity), D_e_i and the density only where these say so. At the
  /// other samples those are not interpolated and are NaN, except at the samples k with k % full_every == 0
  /// and the last (a run's output rows), which are complete, and at the exact knots. The default reads everything everywhere. The
  /// values interpolated are the same bits whatever is asked (each quantity's sums are its own).
  struct Reads {
    bool orbit = true;    // r_i, v_i (the disturbance torques)
    bool frame = true;    // D_e_i (output only in the run loop)
    bool density = true;  // the drag
    long full_every = 1;  // complete samples: these, the exact knots and the last (<= 0: the knots alone)
  };
  EnvironmentStream(const Environment& env, double dt, long n, bool ahead = true, long every = 1);
  EnvironmentStream(const Environment& env, double dt, long n, bool ahead, long every, const Reads& reads);
  ~EnvironmentStream();
  /// Sample k; k must not decrease between calls. The reference stays valid until a call for a sample it does
  /// not hold (holds), which moves it to its next block.
  const EnvironmentSample& at(long k) {
    return k < cur_end_ ? cur_[static_cast<std::size_t>(k - cur_start_)] : next_block_at(k);
  }
  /// A hint to the CPU to bring sample k into its cache if the block at hand holds it (no effect on any value):
  /// the run loop asks for a sample a few steps ahead of the one it reads. A block is written by the
  /// environment's thread (or, inline, long before its samples are read) and read one sample a step, which the
  /// hardware's prefetchers did not foresee: the reads of the next sample's field waited on memory (24-h case4000:
  /// two thirds of RunLoop::act's time in `perf record`; a campaign group's case, 15 % of its time).
  /// (On x86-64 an instruction of its own: GCC 12 dropped __builtin_prefetch from this function.)
  void prefetch(long k) const {
    const EnvironmentSample* s = prefetch_target(k);
    if (!s) return;
    const char* p = reinterpret_cast<const char*>(s);
    for (std::size_t off = 0; off < sizeof(EnvironmentSample); off += 64) prefetch_line(p + off);
    prefetch_line(p + sizeof(EnvironmentSample) - 1);
  }
  /// What prefetch(k) brings in: sample k of the block at hand (&at(k) without moving), or nullptr when the block
  /// does not hold it (the last block ends at the run's last sample, before the block's nominal end).
  const EnvironmentSample* prefetch_target(long k) const {
    if (k < cur_start_ || static_cast<std::size_t>(k - cur_start_) >= cur_.size()) return nullptr;
    return cur_.data() + (k - cur_start_);
  }
  /// Whether at(k) would return from the block at hand, leaving the references it gave valid.
  bool holds(long k) const { return k >= cur_start_ && k < cur_end_; }

 private:
  /// Block b into `out` (resized; its storage reused: every field of every sample is written).
  void compute(long b, std::vector<EnvironmentSample>& out) const;
  const EnvironmentSample& next_block_at(long k);  // at() past the block at hand
  void launch_ahead();  // keeps blocks_ahead blocks in flight (ahead_)
  void interpolate(long k0, long k1, std::vector<EnvironmentSample>& out) const;  // [k0, k1), every_ > 1
  static void prefetch_line(const char* p) {
#if defined(__GNUC__) && defined(__x86_64__)
    asm volatile("prefetcht0 %0" : : "m"(*p));
#elif defined(__GNUC__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
  }
  static void lagrange_weights(double x, double* w);                  // at x for the nodes 0 .. nodes - 1
  const Environment& env_;
  double dt_;
  long n_;
  bool ahead_;
  long every_;
  Reads reads_;
  std::vector<std::array<double, nodes>> weights_;  // every_ > 1: the nodes' weights at offset o / every_
  long cur_block_ = 0;
  long cur_start_ = 0, cur_end_ = first_block;  // the samples [cur_start_, cur_end_) of cur_
  std::vector<EnvironmentSample> cur_;
  std::deque<std::future<std::vector<EnvironmentSample>>> next_;  // blocks cur_block_ + 1, + 2, ...
  /// The storage of blocks used up, for the next ones: a fresh block's ~0.9 MB were value-initialised (zeroed)
  /// and page-faulted anew each time, half the time of a campaign case's interpolated stream.
  std::vector<std::vector<EnvironmentSample>> spare_;
  long launched_ = 0;                                             // the last block launched
};

}  // namespace adcs
