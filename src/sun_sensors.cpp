// sun_sensors.cpp — cosine detectors, the weighted least-squares Sun vector, the fine sensor (see sun_sensors.hpp).
#include "adcs/sun_sensors.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "adcs/units.hpp"
#include "sensor_check.hpp"

namespace adcs {

using sensor_check::refuse;

void SunSensorParams::validate(const std::string& path) const {
  for (std::size_t k = 0; k < css.size(); ++k) {
    const CssParams& c = css[k];
    const std::string at = path + ".css[" + std::to_string(k) + "]";
    const double n = c.normal_b.norm();
    if (!(std::isfinite(n) && std::fabs(n - 1) <= 1e-9))
      refuse(at + ".normal", n, "must be a unit vector (its norm is shown; |n| = 1 within 1e-9)");
    sensor_check::within(at + ".fov_deg", c.fov_half_angle, 0, 90, units::deg, "deg, half-angle", true);
    sensor_check::within(at + ".scale", c.scale, 0, 10, 1.0, "1", true);
    sensor_check::within(at + ".noise", c.noise_sigma, 0, 1, 1.0, "1, of the normalised output");
  }
  if (min_lit < 3 || min_lit > 64) refuse(path + ".min_lit", min_lit, "must be an integer in [3, 64]");
  if (!(std::isfinite(lit_threshold) && lit_threshold >= 0 && lit_threshold < 1))
    refuse(path + ".lit_threshold", lit_threshold, "must be in [0, 1) (1, normalised output)");
  sensor_check::within(path + ".fine_fov_deg", fine_fov_half_angle, 0, 90, units::deg, "deg, half-angle", true);
  sensor_check::within(path + ".fine_noise_deg", fine_noise_sigma, 0, 10, units::deg, "deg, per axis");
  if (css.empty() && !fine)
    throw ConfigError(path + ": no Sun sensor (css is empty and fine is false); give detectors or the fine sensor");
}

bool css_wls_estimate(const SunSensorParams& p, const std::vector<double>& y, Vec3& s_b, int* n_lit) {
  Mat3 A = Mat3::Zero();  // sum w_k n_k n_k^T, w_k = 1 [2]
  Vec3 rhs = Vec3::Zero();  // sum w_k n_k y_k / scale_k
  int lit = 0;
  for (std::size_t k = 0; k < p.css.size() && k < y.size(); ++k) {
    if (!(y[k] > p.lit_threshold)) continue;
    const Vec3& n = p.css[k].normal_b;
    A += n * n.transpose();
    rhs += n * (y[k] / p.css[k].scale);
    ++lit;
  }
  if (n_lit) *n_lit = lit;
  s_b = Vec3::Zero();
  if (lit < p.min_lit) return false;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(A, Eigen::EigenvaluesOnly);
  const Vec3 lambda = eig.eigenvalues();  // ascending
  if (!(lambda[0] > 1e-6 * lambda[2])) return false;  // coplanar lit normals: s is not determined
  const Vec3 s = A.ldlt().solve(rhs);
  const double norm = s.norm();
  if (!(norm > 0) || !std::isfinite(norm)) return false;
  s_b = s / norm;
  return true;
}

std::vector<double> fov_cosines(const SunSensorParams& p) {
  std::vector<double> c;
  c.reserve(p.css.size() + 1);
  for (const CssParams& d : p.css) c.push_back(std::cos(d.fov_half_angle));
  c.push_back(std::cos(p.fine_fov_half_angle));
  return c;
}

SunSensorOutput measure_sun(const SunSensorParams& p, const Vec3& s_b_true, double sun_fraction, RandomStream& rng) {
  return measure_sun(p, fov_cosines(p), s_b_true, sun_fraction, rng);
}

SunSensorOutput measure_sun(const SunSensorParams& p, const std::vector<double>& cos_fov, const Vec3& s_b_true,
                            double sun_fraction, RandomStream& rng) {
  SunSensorOutput out;
  out.y.resize(p.css.size());
  const bool sunlit = sun_fraction > 0;
  for (std::size_t k = 0; k < p.css.size(); ++k) {
    const CssParams& c = p.css[k];
    const double e = rng.normal();  // drawn whatever the geometry (header)
    const double cos_inc = c.normal_b.dot(s_b_true);
    const bool in_fov = cos_inc >= cos_fov[k] && cos_inc > 0;
    out.y[k] = sunlit && in_fov ? std::max(0.0, c.scale * cos_inc * sun_fraction + c.noise_sigma * e) : 0.0;  // [1]
  }
  if (p.fine) {
    const double e1 = rng.normal(), e2 = rng.normal();
    if (sunlit && s_b_true.x() >= cos_fov[p.css.size()]) {
      // Angle noise about body Y and Z (the axes perpendicular to the boresight +X) [4].
      const Vec3 phi(0.0, p.fine_noise_sigma * e1, p.fine_noise_sigma * e2);
      const double a = phi.norm();
      const Vec3 s = a > 0 ? Vec3(Eigen::AngleAxisd(a, phi / a) * s_b_true) : s_b_true;
      out.s_b = s.normalized();
      out.valid = true;
      out.from_fine = true;
      // The coarse detectors' count is still reported.
      for (std::size_t k = 0; k < p.css.size(); ++k) out.n_lit += out.y[k] > p.lit_threshold;
      return out;
    }
  }
  out.valid = css_wls_estimate(p, out.y, out.s_b, &out.n_lit);
  return out;
}

std::vector<CssParams> standard_css_set(double fov_half_angle, double noise_sigma, double scale) {
  std::vector<CssParams> set;
  const double r = 1.0 / std::sqrt(2.0);
  for (int zero = 0; zero < 3; ++zero)  // the axis with the zero component
    for (const double a : {1.0, -1.0})
      for (const double b : {1.0, -1.0}) {
        Vec3 n = Vec3::Zero();
        n[(zero + 1) % 3] = a * r;
        n[(zero + 2) % 3] = b * r;
        set.push_back({n.normalized(), fov_half_angle, scale, noise_sigma});
      }
  return set;
}

}  // namespace adcs
