// environment.cpp — the environment's sources and the stream computed ahead (see environment.hpp).
#include "adcs/environment.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>

#include "adcs/error.hpp"
#include "adcs/frames.hpp"
#include "adcs/geodesy.hpp"
#include "adcs/igrf.hpp"
#include "adcs/sgp4.hpp"
#include "adcs/sun.hpp"
#include "adcs/sun_erfa.hpp"
#include "adcs/tle.hpp"
#include "adcs/atmosphere.hpp"
#include "adcs/eclipse.hpp"
#include "adcs/units.hpp"

namespace adcs {

namespace {
constexpr double au = 149597870700.0;  // m, IAU 2012 Resolution B2
/// sun.model erfa: ERFA's Sun (66 us a call) is evaluated every erfa_step seconds and followed linearly in
/// between. The Sun's geocentric path turns by w h over a step (w = 2 pi / year = 2.0e-7 rad/s): a chord departs
/// from the arc by at most (w h)^2 / 8 = 1.8e-9 rad of direction at h = 600 s, far below ERFA's own accuracy of
/// what it is used for here (the Almanac formula differs by 2e-4 rad).
constexpr double erfa_step = 600;  // s

std::string at_text(double t) {
  std::ostringstream os;
  os.precision(10);
  os << "t = " << t << " s";
  return os.str();
}

/// The TLE of the settings: its two lines, optionally after a name line.
Tle tle_of(const std::vector<std::string>& lines) {
  if (lines.size() == 2) return parse_tle(lines[0], lines[1]);
  if (lines.size() == 3) return parse_tle(lines[1], lines[2], lines[0]);
  throw ConfigError("orbit.tle: " + std::to_string(lines.size()) +
                    " lines is not allowed; give the two lines of the TLE, optionally after a name line");
}
}  // namespace

struct Environment::Sources {
  std::optional<TwoBodyOrbit> two_body;
  std::optional<Sgp4> sgp4;
  double tsince0 = 0;  // s, the run's epoch after the TLE's epoch
  SunVector sun0;      // at the epoch
  std::vector<Vec3> erfa_nodes;  // m, the ERFA Sun (Earth -> Sun) every erfa_step from t = 0 (sun.model erfa)
  explicit Sources(const EnvironmentSettings& s) : sun0(sun_vector(utc_to_jd(s.epoch_utc))) {
    if (s.sun_model == SunModel::erfa) {
      const JulianDate j0 = utc_to_jd(s.epoch_utc);
      const long n = static_cast<long>(std::ceil(std::max(0.0, s.duration) / erfa_step)) + 2;
      for (long k = 0; k < n; ++k) {
        const SunVector sv = sun_vector_erfa(jd_add_seconds(j0, static_cast<double>(k) * erfa_step));
        erfa_nodes.push_back(sv.s_i * (sv.dist_au * au));
      }
    }
    if (s.orbit_model == OrbitModel::two_body) {
      two_body.emplace(s.elements);
    } else {
      sgp4.emplace(tle_of(s.tle));
      if (const int e = sgp4->init_error())
        throw ConfigError("orbit.tle: SGP4 refuses these elements (error " + std::to_string(e) + ": " +
                          sgp4_error_message(e) + ")");
      const JulianDate je = sgp4->tle().epoch_utc, j0 = utc_to_jd(s.epoch_utc);
      tsince0 = ((j0.day - je.day) + (j0.frac - je.frac)) * 86400.0;
    }
  }
};

Environment::Environment(const EnvironmentSettings& s, const IgrfModel& igrf)
    : s_(s), igrf_(igrf), jd0_(utc_to_jd(s.epoch_utc)), src_(std::make_unique<Sources>(s)) {}

Environment::~Environment() = default;

double Environment::tle_offset() const { return src_->tsince0; }

void Environment::orbit_and_points(const double* t, std::size_t n, EnvironmentSample* out, FieldPoint* fps) const {
  // In chunks of samples, each step for every sample of the chunk before the next: a sample is a chain of libm
  // calls and divisions, and the samples are independent, so side by side the core overlaps their chains (each
  // sample gets the same operations: the same bits as one at a time).
  constexpr std::size_t chunk = 16;
  for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
    const std::size_t m = std::min(chunk, n - i0);
    const double* tc = t + i0;
    EnvironmentSample* env = out + i0;
    FieldPoint* fp = fps + i0;
    if (src_->two_body) {
      OrbitState orbit[chunk];
      src_->two_body->at_many(tc, m, orbit, false);  // nu (output-only) left to orbit_with_anomalies
      for (std::size_t i = 0; i < m; ++i) {
        env[i].orbit = orbit[i];
        env[i].anomalies_pending = false;
        env[i].true_anomaly_pending = true;
      }
    } else {
      double tsince_min[chunk];
      Sgp4State st[chunk];
      for (std::size_t i = 0; i < m; ++i) tsince_min[i] = (src_->tsince0 + tc[i]) / 60.0;  // Sgp4::at's minutes
      src_->sgp4->at_many_minutes(tsince_min, m, st);
      for (std::size_t i = 0; i < m; ++i) sgp4_sample(tc[i], st[i], env[i]);
    }
    JulianDate jd[chunk];
    double gmst[chunk];
    for (std::size_t i = 0; i < m; ++i) jd[i] = jd_add_seconds(jd0_, tc[i]);
    for (std::size_t i = 0; i < m; ++i) gmst[i] = jd_to_gmst(jd[i]);
    for (std::size_t i = 0; i < m; ++i) env[i].D_e_i = dcm_pef_from_teme(gmst[i]);
    Vec3 r_e[chunk];
    GeodeticPoint g[chunk];
    for (std::size_t i = 0; i < m; ++i) r_e[i] = env[i].D_e_i * env[i].orbit.r_i;
    ecef_to_geodetic_points(r_e, m, g, false);  // the latitude's sine and cosine, not its angle
    double year_dec[chunk];
    decimal_years(jd, m, year_dec);  // after the point, as one at a time
    for (std::size_t i = 0; i < m; ++i) {
      fp[i].year_dec = year_dec[i];
      fp[i].jd = jd[i];
    }
    // The sines and cosines once for IGRF and D_n_e (those the height needed); the longitude's straight from r_e
    // (no trigonometry, no angle).
    for (std::size_t i = 0; i < m; ++i) {
      fp[i].sin_lat = g[i].sin_lat;
      fp[i].cos_lat = g[i].cos_lat;
      const double p = g[i].p;
      fp[i].sin_lon = p > 0 ? r_e[i].y() / p : 0.0;
      fp[i].cos_lon = p > 0 ? r_e[i].x() / p : 1.0;
      fp[i].h = g[i].h;
    }
  }
}

void Environment::sgp4_sample(double t, const Sgp4State& st, EnvironmentSample& env) const {
  if (st.error)
    throw NumericalError("SGP4 error " + std::to_string(st.error) + " at " + at_text(t) + " (" +
                         std::to_string((src_->tsince0 + t) / 60.0) + " min after the TLE epoch): " +
                         sgp4_error_message(st.error));
  env.orbit.r_i = st.r_i;
  env.orbit.v_i = st.v_i;
  // the osculating anomalies (output only): orbit_with_anomalies, at once in at(), for output rows in a run
  env.orbit.nu = env.orbit.E = env.orbit.M = std::numeric_limits<double>::quiet_NaN();
  env.anomalies_pending = true;
  env.true_anomaly_pending = false;
}

EnvironmentSample Environment::at(double t) const {
  EnvironmentSample env;
  FieldPoint fp;
  orbit_and_points(&t, 1, &env, &fp);
  const Vec3 b_n_nT = igrf_.field_ned_nT(fp.year_dec, fp.sin_lat, fp.cos_lat, fp.sin_lon, fp.cos_lon, fp.h);
  complete(t, fp, b_n_nT, env);
  env.orbit = orbit_with_anomalies(env);
  env.anomalies_pending = env.true_anomaly_pending = false;
  return env;
}

void osculating_anomalies(OrbitState& o) {
  const KeplerElements osc = kepler_from_rv(o.r_i, o.v_i);  // osculating, for the anomaly columns
  o.nu = osc.anomaly;
  o.E = eccentric_from_true(osc.anomaly, osc.e);
  o.M = mean_from_eccentric(o.E, osc.e);
}

OrbitState Environment::orbit_with_anomalies(const EnvironmentSample& s) const {
  OrbitState o = s.orbit;
  if (s.anomalies_pending) {
    osculating_anomalies(o);
  } else if (s.true_anomaly_pending) {
    o.nu = true_from_eccentric(o.E, src_->two_body->elements().e);  // TwoBodyOrbit::at's
  }
  return o;
}

void Environment::at_many(const double* t, std::size_t n, EnvironmentSample* out) const {
  try {
    at_many_pieces(t, n, out);
  } catch (const std::exception&) {
    // A sample failed. Side by side, a step may meet a later sample's failure before an earlier sample's
    // failure in a later step: the samples' steps in order find the failure one at a time would (each
    // sample's orbit and point, then the field, then the rest), and that error is the one reported.
    at_many_in_order(t, n, out);
    throw;  // (not reached unless the order finds none)
  }
}

void Environment::at_many_in_order(const double* t, std::size_t n, EnvironmentSample* out) const {
  std::vector<FieldPoint> fps(n);
  for (std::size_t i = 0; i < n; ++i) orbit_and_points(t + i, 1, out + i, &fps[i]);
  std::vector<Vec3> b_n_nT(n);
  field_at(fps.data(), n, b_n_nT.data());
  for (std::size_t i = 0; i < n; ++i) complete(t[i], fps[i], b_n_nT[i], out[i]);
}

void Environment::field_at(const FieldPoint* fps, std::size_t n, Vec3* b_n_nT) const {
  // The points' inputs as arrays (IgrfModel::Points), 64 at a time on the stack; the field batched.
  constexpr std::size_t piece = 64;
  for (std::size_t i0 = 0; i0 < n; i0 += piece) {
    const std::size_t m = std::min(piece, n - i0);
    double year[piece], sin_lat[piece], cos_lat[piece], sin_lon[piece], cos_lon[piece], h[piece];
    for (std::size_t i = 0; i < m; ++i) {
      const FieldPoint& fp = fps[i0 + i];
      year[i] = fp.year_dec;
      sin_lat[i] = fp.sin_lat;
      cos_lat[i] = fp.cos_lat;
      sin_lon[i] = fp.sin_lon;
      cos_lon[i] = fp.cos_lon;
      h[i] = fp.h;
    }
    igrf_.field_ned_nT_batch(m, {year, sin_lat, cos_lat, sin_lon, cos_lon, h}, b_n_nT + i0);
  }
}

void Environment::at_many_pieces(const double* t, std::size_t n, EnvironmentSample* out) const {
  // In pieces of 64 samples (their scratch on the stack: a block's worth on the heap, fresh at every block,
  // cost its pages' faults): the orbits and points, the field of the piece batched (field_at), the rest.
  constexpr std::size_t piece = 64;
  for (std::size_t i0 = 0; i0 < n; i0 += piece) {
    const std::size_t m = std::min(piece, n - i0);
    const double* tp = t + i0;
    EnvironmentSample* o = out + i0;
    FieldPoint fps[piece];
    orbit_and_points(tp, m, o, fps);
    Vec3 b_n_nT[piece];
    field_at(fps, m, b_n_nT);
    if (s_.sun_model == SunModel::fixed_at_epoch) {
      for (std::size_t i = 0; i < m; ++i) complete(tp[i], fps[i], b_n_nT[i], o[i]);
    } else {  // the moving Sun of each sample first, side by side (as orbit_and_points' steps)
      Vec3 r_sun[piece];
      suns_from_earth(tp, fps, m, r_sun);
      for (std::size_t i = 0; i < m; ++i) complete(tp[i], fps[i], b_n_nT[i], o[i], &r_sun[i]);
    }
  }
}

void Environment::suns_from_earth(const double* t, const FieldPoint* fps, std::size_t n, Vec3* out) const {
  if (s_.sun_model != SunModel::almanac) {
    for (std::size_t i = 0; i < n; ++i) out[i] = sun_from_earth(t[i]);
    return;
  }
  constexpr std::size_t chunk = 64;
  for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
    const std::size_t m = std::min(chunk, n - i0);
    JulianDate jd[chunk];
    SunVector sv[chunk];
    for (std::size_t i = 0; i < m; ++i) jd[i] = fps[i0 + i].jd;  // jd_add_seconds(jd0_, t): sun_from_earth's
    sun_vectors_by_table(jd, m, sv);
    for (std::size_t i = 0; i < m; ++i) out[i0 + i] = sv[i].s_i * (sv[i].dist_au * au);
  }
}

Vec3 Environment::sun_from_earth(double t) const {
  if (s_.sun_model == SunModel::almanac) {
    const SunVector sv = sun_vector_by_table(jd_add_seconds(jd0_, t));
    return sv.s_i * (sv.dist_au * au);
  }
  // linear between the ERFA nodes (see erfa_step)
  const auto& nodes = src_->erfa_nodes;
  const double u = std::max(0.0, t) / erfa_step;
  const std::size_t k = std::min(static_cast<std::size_t>(u), nodes.size() - 2);
  const double f = u - static_cast<double>(k);
  return nodes[k] + f * (nodes[k + 1] - nodes[k]);
}

void Environment::complete(double t, const FieldPoint& fp, const Vec3& b_n_nT, EnvironmentSample& env,
                           const Vec3* r_sun) const {
  const double sl = fp.sin_lat, cl = fp.cos_lat, so = fp.sin_lon, co = fp.cos_lon;
  const Mat3 D_n_e = dcm_ned_from_ecef(sl, cl, so, co);
  env.b_i = env.D_e_i.transpose() * (D_n_e.transpose() * (b_n_nT * units::nT));
  // The Sun: fixed at the epoch (the assignment: the Earth -> Sun direction), or moving (then seen from the
  // satellite: the parallax of the orbit, up to 4.8e-5 rad, is kept).
  Vec3 r_sun_i;
  if (s_.sun_model == SunModel::fixed_at_epoch) {
    env.s_i = src_->sun0.s_i;
    env.sun_distance = src_->sun0.dist_au * au;
    r_sun_i = env.s_i * env.sun_distance;
  } else {
    r_sun_i = r_sun ? *r_sun : sun_from_earth(t);
    const Vec3 d = r_sun_i - env.orbit.r_i;
    env.sun_distance = d.norm();
    env.s_i = d / env.sun_distance;
  }
  env.sun_fraction = s_.eclipse_model == EclipseModel::none ? 1.0 : shadow_function(s_.eclipse_model, env.orbit.r_i, r_sun_i);
  env.density = s_.density ? exponential_density(fp.h) : 0.0;
}

long EnvironmentStream::block_start(long b) {
  long start = 0, size = first_block;
  for (; b > 0 && size < block; --b, size *= 2) start += size;  // the growing blocks
  return start + b * block;
}

double Environment::shadow(const Vec3& r_i, const Vec3& s_i, double sun_distance) const {
  // (complete() keeps its own r_sun_i: r_i + s_i |d| is r_sun_i only to rounding, and the exact samples must
  // stay bit for bit what they were)
  if (s_.eclipse_model == EclipseModel::none) return 1.0;
  // complete()'s r_sun_i: from the Earth with the fixed Sun, from the satellite with a moving one
  const Vec3 r_sun_i = s_.sun_model == SunModel::fixed_at_epoch ? Vec3(s_i * sun_distance) : Vec3(r_i + s_i * sun_distance);
  return shadow_function(s_.eclipse_model, r_i, r_sun_i);
}

EnvironmentStream::EnvironmentStream(const Environment& env, double dt, long n, bool ahead, long every)
    : EnvironmentStream(env, dt, n, ahead, every, Reads{}) {}

EnvironmentStream::EnvironmentStream(const Environment& env, double dt, long n, bool ahead, long every,
                                     const Reads& reads)
    : env_(env), dt_(dt), n_(n), ahead_(ahead), every_(std::max(1L, every)), reads_(reads) {
  const long span = nodes - 1;  // a stencil's intervals
  if (every_ > 1 && n_ < span * every_) every_ = 1;  // shorter than one stencil's intervals: exact
  if (every_ > 1 && n_ % every_ != 0)
    throw ConfigError("environment_interval_s: the run's " + std::to_string(n_) + " control periods are not a whole "
                      "number of intervals of " + std::to_string(every_) + " periods");
  if (every_ > 1) {  // the nodes' weights at every offset from a stencil's first node (0 .. span intervals)
    weights_.resize(static_cast<std::size_t>(span * every_));
    for (long o = 0; o < span * every_; ++o)
      lagrange_weights(static_cast<double>(o) / static_cast<double>(every_), weights_[static_cast<std::size_t>(o)].data());
  }
  compute(0, cur_);
  if (ahead_) launch_ahead();
}

EnvironmentStream::~EnvironmentStream() {
  for (auto& f : next_)
    if (f.valid()) f.wait();
}

void EnvironmentStream::launch_ahead() {
  while (static_cast<long>(next_.size()) < blocks_ahead && block_start(launched_ + 1) <= n_) {
    ++launched_;
    std::vector<EnvironmentSample> buf;
    if (!spare_.empty()) {
      buf = std::move(spare_.back());
      spare_.pop_back();
    }
    next_.push_back(std::async(std::launch::async, [this, b = launched_, buf = std::move(buf)]() mutable {
      compute(b, buf);
      return std::move(buf);
    }));
  }
}

const EnvironmentSample& EnvironmentStream::next_block_at(long k) {
  while (k >= cur_end_) {
    ++cur_block_;
    cur_start_ = cur_end_;
    cur_end_ = block_start(cur_block_ + 1);
    if (!ahead_) {
      compute(cur_block_, cur_);
      continue;
    }
    spare_.push_back(std::move(cur_));
    cur_ = next_.front().get();  // rethrows what the worker threw (the blocks in order: the first failure first)
    next_.pop_front();
    launch_ahead();
  }
  return cur_[static_cast<std::size_t>(k - cur_start_)];
}

void EnvironmentStream::compute(long b, std::vector<EnvironmentSample>& out) const {
  const long k0 = block_start(b), k1 = std::min(n_ + 1, block_start(b + 1));
  if (every_ > 1) return interpolate(k0, k1, out);
  const std::size_t n = static_cast<std::size_t>(std::max(0L, k1 - k0));
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(k0 + static_cast<long>(i)) * dt_;
  out.resize(n);
  env_.at_many(t.data(), n, out.data());
}

void EnvironmentStream::lagrange_weights(double x, double* w) {
  for (long a = 0; a < nodes; ++a) {
    double p = 1;
    for (long c = 0; c < nodes; ++c)
      if (c != a) p *= (x - static_cast<double>(c)) / static_cast<double>(a - c);
    w[a] = p;
  }
}

namespace {
/// out[c] = sum over the stencil's knots a of w[a] get(e[a])[c], c < N (the interpolation of one quantity).
template <int N, class Get>
inline void mix(const double* w, const EnvironmentSample* e, double* out, Get get) {
  double acc[N];
  const double* x0 = get(e[0]);
  for (int c = 0; c < N; ++c) acc[c] = w[0] * x0[c];
  for (long a = 1; a < EnvironmentStream::nodes; ++a) {
    const double* xa = get(e[a]);
    for (int c = 0; c < N; ++c) acc[c] += w[a] * xa[c];
  }
  for (int c = 0; c < N; ++c) out[c] = acc[c];
}
}  // namespace

void EnvironmentStream::interpolate(long k0, long k1, std::vector<EnvironmentSample>& out) const {
  const std::size_t n = static_cast<std::size_t>(std::max(0L, k1 - k0));
  out.resize(n);
  if (n == 0) return;
  // the exact samples (knots j: sample j every_) whose stencils (`nodes` knots, centred on the sample's
  // interval; at the ends the first or last `nodes`) cover [k0, k1)
  const long last = n_ / every_;  // the last knot: sample n_
  constexpr long P = nodes, back = P / 2 - 1;
  auto stencil = [&](long k) { return std::clamp(k / every_ - back, 0L, last - (P - 1)); };
  const long j0 = stencil(k0), j1 = std::min(last, stencil(k1 - 1) + P - 1);
  std::vector<double> tk(static_cast<std::size_t>(j1 - j0 + 1));
  for (std::size_t i = 0; i < tk.size(); ++i) tk[i] = static_cast<double>((j0 + static_cast<long>(i)) * every_) * dt_;
  std::vector<EnvironmentSample> knots(tk.size());
  env_.at_many(tk.data(), tk.size(), knots.data());
  const bool fixed_sun = env_.settings().sun_model == SunModel::fixed_at_epoch;  // constant: copied, not interpolated
  // what every sample needs (Reads): the shadow function needs the position; the rest only in complete samples
  const bool orbit = reads_.orbit || env_.settings().eclipse_model != EclipseModel::none;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const long k = k0 + static_cast<long>(i);
    if (k % every_ == 0) {  // a knot: exact
      out[i] = knots[static_cast<std::size_t>(k / every_ - j0)];
      continue;
    }
    const long s0 = stencil(k);  // knots s0 .. s0 + P - 1 (the constructor makes the run at least P - 1 intervals)
    const EnvironmentSample* e = &knots[static_cast<std::size_t>(s0 - j0)];
    const double* w = weights_[static_cast<std::size_t>(k - s0 * every_)].data();
    EnvironmentSample& o = out[i];
    const bool full = reads_.full_every > 0 && (k % reads_.full_every == 0 || k == n_);
    if (full || orbit) {
      mix<3>(w, e, o.orbit.r_i.data(), [](const EnvironmentSample& x) { return x.orbit.r_i.data(); });
      mix<3>(w, e, o.orbit.v_i.data(), [](const EnvironmentSample& x) { return x.orbit.v_i.data(); });
    } else {
      o.orbit.r_i.setConstant(nan);
      o.orbit.v_i.setConstant(nan);
    }
    mix<3>(w, e, o.b_i.data(), [](const EnvironmentSample& x) { return x.b_i.data(); });
    if (full || reads_.frame) mix<9>(w, e, o.D_e_i.data(), [](const EnvironmentSample& x) { return x.D_e_i.data(); });
    else o.D_e_i.setConstant(nan);
    if (full || reads_.density) mix<1>(w, e, &o.density, [](const EnvironmentSample& x) { return &x.density; });
    else o.density = nan;
    if (fixed_sun) {  // the weights sum to 1 only to rounding: a constant is copied
      o.s_i = e[0].s_i;
      o.sun_distance = e[0].sun_distance;
    } else {
      mix<3>(w, e, o.s_i.data(), [](const EnvironmentSample& x) { return x.s_i.data(); });
      mix<1>(w, e, &o.sun_distance, [](const EnvironmentSample& x) { return &x.sun_distance; });
      o.s_i.normalize();
    }
    o.orbit.nu = o.orbit.E = o.orbit.M = nan;
    o.anomalies_pending = true;
    o.true_anomaly_pending = false;
    o.sun_fraction = env_.shadow(o.orbit.r_i, o.s_i, o.sun_distance);
  }
}

}  // namespace adcs
