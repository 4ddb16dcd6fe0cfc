// disturbances.cpp — the sum of the disturbance torques (see disturbances.hpp).
#include "adcs/disturbances.hpp"

#include <cmath>

#include "adcs/error.hpp"
#include "adcs/gravity_gradient.hpp"
#include "adcs/srp.hpp"

namespace adcs {

void DisturbanceParams::validate() const {
  if (residual_dipole) rmd.validate();
  if (aero.enabled) aero.validate();
  if ((aero.enabled || srp) && faces.empty())
    throw ConfigError("disturbances.faces: [] is not allowed; drag and radiation pressure need the spacecraft's "
                      "faces (at least one)");
  validate_faces(faces, "disturbances.faces");
}

DisturbanceTorques disturbance_torques(const DisturbanceParams& p, const Mat3& J_b, const Quat& q_b_i,
                                       const Vec3& b_b, const DisturbanceEnvironment& e, double dt) {
  DisturbanceTorques tau;
  const Quat q_to_b = q_b_i.conjugate();  // rotates inertial components into body ones (D_b_i)
  if (p.gravity_gradient) tau.gg = gravity_gradient_torque(q_to_b * (e.r_i + dt * e.r_i_rate), J_b);
  if (p.residual_dipole) tau.rmd = residual_dipole_torque(p.rmd.m_b, b_b);
  if (p.aero.enabled) tau.aero = aero_drag(p.faces, p.aero.cd, e.density, q_to_b * e.v_rel_i).torque_b;
  if (p.srp) tau.srp = srp_load(p.faces, q_to_b * e.s_i, e.pressure).torque_b;
  return tau;
}

namespace {
// The scalar statements of disturbance_torque_sum, each the Eigen expression it replaces (Eigen 3.4, SSE2):
// q* v as v + w uv + u x uv with uv = 2 u x v (Quaternion::_transformVector); a dot product or squared norm of
// 3-vectors ((a0 + a1) + a2); a 3x3 matrix times a vector ((a0 + a1) + a2) in rows 0 and 1 and a0 + (a1 + a2) in
// row 2 (as dynamics.cpp's scalar right-hand side); a product of scalars and a vector left to right, the scalars
// first; sums of vectors and a face loop's accumulator (from +0) lane by lane.
inline void rotate(const double c[4], const double* v, double* out) {
  const double cw = c[0], cx = c[1], cy = c[2], cz = c[3];
  double ux = cy * v[2] - cz * v[1], uy = cz * v[0] - cx * v[2], uz = cx * v[1] - cy * v[0];
  ux += ux;
  uy += uy;
  uz += uz;
  out[0] = (v[0] + cw * ux) + (cy * uz - cz * uy);
  out[1] = (v[1] + cw * uy) + (cz * ux - cx * uz);
  out[2] = (v[2] + cw * uz) + (cx * uy - cy * ux);
}
inline double dot3(const double* a, const double* b) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }
inline void add_cross(const double* a, const double* b, double* acc) {  // acc += a x b
  acc[0] += a[1] * b[2] - a[2] * b[1];
  acc[1] += a[2] * b[0] - a[0] * b[2];
  acc[2] += a[0] * b[1] - a[1] * b[0];
}
}  // namespace

DisturbanceTerms::DisturbanceTerms(const DisturbanceParams& p) : params(p) {
  faces.reserve(p.faces.size());
  for (const Face& f : p.faces) {
    FaceTerms t{};
    t.area = f.area;
    for (int k = 0; k < 3; ++k) {
      t.n[k] = f.normal_b[k];
      t.cp[k] = f.cp_b[k];
    }
    t.c_spec = f.c_spec;
    t.one_minus_spec = 1.0 - f.c_spec;
    t.diff_third = f.c_diff / 3.0;
    t.axis = -1;
    t.negative = false;
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      if ((t.n[k] == 1.0 || t.n[k] == -1.0) && t.n[i] == 0.0 && t.n[j] == 0.0) {
        t.axis = k;
        t.negative = t.n[k] < 0;
      }
    }
    faces.push_back(t);
  }
}

namespace {
// dot3(f.n, v), the face's cosine: its axis' component where the normal is one (see DisturbanceTerms).
inline double face_cos(const DisturbanceTerms::FaceTerms& f, const double* v) {
  if (f.axis < 0) return dot3(f.n, v);
  return f.negative ? -v[f.axis] : v[f.axis];
}
}  // namespace

void disturbance_torque_parts(const DisturbanceTerms& terms, const Mat3& J_b, const double c[4],
                              const double b_b[3], const DisturbanceEnvironment& e, double dt,
                              DisturbanceParts& parts) {
  const DisturbanceParams& p = terms.params;
  double* const gg = parts.gg;
  double* const rmd = parts.rmd;
  double* const aero = parts.aero;
  double* const srp = parts.srp;
  for (int k = 0; k < 3; ++k) gg[k] = rmd[k] = aero[k] = srp[k] = 0.0;
  if (p.gravity_gradient) {  // gravity_gradient_torque(D_b_i r_i(t), J_b)
    const double r_i[3] = {e.r_i[0] + dt * e.r_i_rate[0], e.r_i[1] + dt * e.r_i_rate[1],
                           e.r_i[2] + dt * e.r_i_rate[2]};
    double r_b[3];
    rotate(c, r_i, r_b);
    const double r = std::sqrt(dot3(r_b, r_b));
    if (!(std::isfinite(r) && r >= 1.0)) gravity_gradient_torque(Vec3(r_b[0], r_b[1], r_b[2]), J_b);  // throws
    const double u[3] = {r_b[0] / r, r_b[1] / r, r_b[2] / r};
    const double Ju[3] = {(J_b(0, 0) * u[0] + J_b(0, 1) * u[1]) + J_b(0, 2) * u[2],
                          (J_b(1, 0) * u[0] + J_b(1, 1) * u[1]) + J_b(1, 2) * u[2],
                          J_b(2, 0) * u[0] + (J_b(2, 1) * u[1] + J_b(2, 2) * u[2])};
    const double s = 3.0 * earth::mu / (r * r * r);
    gg[0] = s * (u[1] * Ju[2] - u[2] * Ju[1]);
    gg[1] = s * (u[2] * Ju[0] - u[0] * Ju[2]);
    gg[2] = s * (u[0] * Ju[1] - u[1] * Ju[0]);
  }
  if (p.residual_dipole) {  // residual_dipole_torque(m_b, b_b)
    const Vec3& m = p.rmd.m_b;
    rmd[0] = m[1] * b_b[2] - m[2] * b_b[1];
    rmd[1] = m[2] * b_b[0] - m[0] * b_b[2];
    rmd[2] = m[0] * b_b[1] - m[1] * b_b[0];
  }
  if (p.aero.enabled) {  // aero_drag(faces, cd, density, D_b_i v_rel_i).torque_b
    double v_b[3];
    rotate(c, e.v_rel_i.data(), v_b);
    const double v = std::sqrt(dot3(v_b, v_b));
    if (v != 0) {
      const double v_hat[3] = {v_b[0] / v, v_b[1] / v, v_b[2] / v};
      const double q = 0.5 * e.density * p.aero.cd * v * v;
      for (const DisturbanceTerms::FaceTerms& f : terms.faces) {
        const double cos_t = face_cos(f, v_hat);
        if (cos_t <= 0) continue;
        const double s = -q * f.area * cos_t;
        const double F[3] = {s * v_hat[0], s * v_hat[1], s * v_hat[2]};
        add_cross(f.cp, F, aero);
      }
    }
  }
  // srp_load(faces, D_b_i s_i, pressure).torque_b; in the umbra (no pressure) every face's force is a zero, and
  // adding the zeros' cross products leaves srp at +0, the value it starts with: the loop is skipped
  if (p.srp && e.pressure != 0) {
    double s_b[3];
    rotate(c, e.s_i.data(), s_b);
    for (const DisturbanceTerms::FaceTerms& f : terms.faces) {
      const double* n = f.n;
      const double cos_t = face_cos(f, s_b);
      if (cos_t <= 0) continue;
      const double s = -e.pressure * f.area * cos_t;
      const double a = f.one_minus_spec, b = 2.0 * (f.c_spec * cos_t + f.diff_third);
      const double F[3] = {s * (a * s_b[0] + b * n[0]), s * (a * s_b[1] + b * n[1]), s * (a * s_b[2] + b * n[2])};
      add_cross(f.cp, F, srp);
    }
  }
}

void disturbance_torque_sum(const DisturbanceTerms& terms, const Mat3& J_b, const double c[4], const double b_b[3],
                            const DisturbanceEnvironment& e, double dt, double sum_b[3]) {
  DisturbanceParts d;
  disturbance_torque_parts(terms, J_b, c, b_b, e, dt, d);
  d.sum(sum_b);
}

}  // namespace adcs
