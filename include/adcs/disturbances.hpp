// disturbances.hpp — the external disturbance torques on the body, each a model of its own file, summed into the
// plant's right-hand side (STYLE.md step 5): gravity gradient, residual magnetic dipole, aerodynamic drag and
// solar radiation pressure. Every one is off by default (the assignment flies none).
//
// References: the models' headers (gravity_gradient.hpp, residual_dipole.hpp, aero_drag.hpp, srp.hpp,
//   surface.hpp, atmosphere.hpp); Markley & Crassidis (2014) Sec. 3.3.6 (the disturbance torques of a LEO craft).
// Conventions: the environment of one control period is taken at its start t0 (inertial components) and, for the
//   satellite's position, followed linearly to the next sample (as the field is); inside the step the attitude
//   moves and every torque follows it (the inertial vectors are rotated to the body at each right-hand side).
//   Torques in N m, body frame.
#pragma once
#include <vector>

#include "adcs/aero_drag.hpp"
#include "adcs/residual_dipole.hpp"
#include "adcs/surface.hpp"
#include "adcs/types.hpp"

namespace adcs {

struct DisturbanceParams {
  bool gravity_gradient = false;    // disturbances.gravity_gradient
  bool residual_dipole = false;     // disturbances.residual_dipole.enabled
  ResidualDipoleParams rmd;         // its dipole, A m^2, body frame
  AeroParams aero;                  // disturbances.aero: enabled, drag coefficient
  bool srp = false;                 // disturbances.srp.enabled
  std::vector<Face> faces;          // disturbances.faces: the outer surface (drag and SRP)
  bool any() const { return gravity_gradient || residual_dipole || aero.enabled || srp; }
  void validate() const;            // throws ConfigError with the key path (faces needed by drag and SRP)
};

/// The environment the disturbances need over one control period, inertial components.
struct DisturbanceEnvironment {
  Vec3 r_i = Vec3::Zero();       // m, the satellite's position at t0
  Vec3 r_i_rate = Vec3::Zero();  // m/s, (r_i(t1) - r_i(t0)) / (t1 - t0): r_i(t) = r_i + (t - t0) r_i_rate
  Vec3 v_rel_i = Vec3::Zero();   // m/s, velocity relative to the co-rotating atmosphere
  double density = 0;            // kg/m^3
  Vec3 s_i = Vec3::UnitX();      // unit, satellite -> Sun
  double pressure = 0;           // N/m^2, solar radiation pressure at the satellite (distance and shadow in)
};

struct DisturbanceTorques {
  Vec3 gg = Vec3::Zero(), rmd = Vec3::Zero(), aero = Vec3::Zero(), srp = Vec3::Zero();  // N m, body frame
  Vec3 sum() const { return gg + rmd + aero + srp; }
};

/// The torques with the body at attitude q_b_i (a unit quaternion) in the true field b_b (T), dt after t0.
/// Assumes valid parameters (validate()) and a finite environment.
DisturbanceTorques disturbance_torques(const DisturbanceParams& p, const Mat3& J_b, const Quat& q_b_i,
                                       const Vec3& b_b, const DisturbanceEnvironment& e, double dt);

/// The parameters as the scalar torques below read them, prepared once (a run's, a test's; it keeps a reference
/// to p, which must outlive it): the constants of each face's radiation term that would otherwise be computed at
/// every call (1 - c_spec, c_diff / 3: the same operations, so the same bits) and, for a normal along a body axis
/// (one component +-1, the others exact zeros: a box's faces), that axis. Such a normal's dot product with a
/// finite vector v, ((n0 v0 + n1 v1) + n2 v2) as Eigen forms it, is +-v_axis exactly where that is not zero (the
/// other products are zeros, which change no sum) and a zero where it is; the faces' test cos <= 0 reads every
/// zero alike, so the component is taken for the product.
struct DisturbanceTerms {
  explicit DisturbanceTerms(const DisturbanceParams& p);
  DisturbanceTerms(DisturbanceParams&&) = delete;  // p must outlive the terms, unchanged (its switches are read)
  struct FaceTerms {
    double area, n[3], cp[3];
    double c_spec, one_minus_spec, diff_third;  // c_spec, 1 - c_spec, c_diff / 3
    int axis;                                   // 0, 1, 2: n = +-e_axis exactly; -1: any other normal
    bool negative;                              // n = -e_axis
  };
  const DisturbanceParams& params;
  std::vector<FaceTerms> faces;
};

/// disturbance_torques(p, J_b, q_b_i, b_b, e, dt).sum() written out in scalars, with Eigen's order of operations
/// kept, so the same bits (test_disturbances compares them over random bodies, faces and environments) without
/// its temporaries: the plants' right-hand sides call it four times per control period. p = terms.params;
/// c = (w, x, y, z) of q_b_i.conjugate() (the rotation of inertial components into body ones); sum_b in N m,
/// body frame.
void disturbance_torque_sum(const DisturbanceTerms& terms, const Mat3& J_b, const double c[4], const double b_b[3],
                            const DisturbanceEnvironment& e, double dt, double sum_b[3]);
/// The parts of the same, each with the bits of disturbance_torques(...)'s (the run's per-sample torques).
struct DisturbanceParts {
  double gg[3], rmd[3], aero[3], srp[3];  // N m, body frame
  /// Their sum, disturbance_torque_sum's (the parts added in DisturbanceTorques::sum()'s order).
  void sum(double sum_b[3]) const {
    for (int k = 0; k < 3; ++k) sum_b[k] = ((gg[k] + rmd[k]) + aero[k]) + srp[k];
  }
};
void disturbance_torque_parts(const DisturbanceTerms& terms, const Mat3& J_b, const double c[4],
                              const double b_b[3], const DisturbanceEnvironment& e, double dt, DisturbanceParts& parts);

}  // namespace adcs
