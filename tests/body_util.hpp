// body_util.hpp — the assignment's spacecraft in the dynamics tests: its inertia, and a tumbling state of it.
#pragma once
#include "adcs/attitude.hpp"
#include "adcs/types.hpp"

namespace testutil {

/// The assignment's inertia (kg m^2, its table).
inline adcs::Mat3 mission_inertia() {
  adcs::Mat3 J;
  J << 310.0, 1.11, 1.01, 1.11, 360.0, -0.35, 1.01, -0.35, 530.7;
  return J;
}

/// A tumbling state of 10 (q_b_i; w_b_bi, rad/s; Omega_rw, rad/s), the wheels spinning.
inline void initial_state(double* x) {
  const adcs::Vec4 q = adcs::quat_to_wxyz(adcs::quat_from_euler_zyx({0.3, -0.2, 1.1}));
  const double s[10] = {q[0], q[1], q[2], q[3], 0.01, -0.02, 0.024, 150.0, -80.0, 300.0};
  for (int i = 0; i < 10; ++i) x[i] = s[i];
}

}  // namespace testutil
