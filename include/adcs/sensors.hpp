// sensors.hpp — ideal sensors: what the flight software is allowed to see.
//
// References: the assignment ("sensores ideais": Sun sensors with a 4 pi sr field of view and no eclipse, gyro,
//   magnetometer). The wheel tachometers are taken as ideal too (the unloading law needs h_rw).
// Conventions: s_b unit vector; w_b_bi rad/s; b_b tesla; Omega_rw rad/s (wheel speed relative to the body).
#pragma once
#include "adcs/types.hpp"

namespace adcs {

struct SensorReadings {
  double t = 0;          // s since the epoch: the time of the readings
  bool sun_valid = true; // false: no Sun vector (in umbra, or no Sun sensor sees it); s_b is then zero
  bool sun_light = true; // some Sun sensor sees light (false in umbra): tells an eclipse from a Sun out of view
  Vec3 s_b;       // Sun unit vector, body frame
  Vec3 w_b_bi;    // body rate w.r.t. inertial, body frame, rad/s
  Vec3 b_b;       // magnetic field, body frame, T
  Vec3 Omega_rw;  // wheel speeds about body X, Y, Z, rad/s
};

/// Ideal readings from the true quantities: s_b = D_b_i s_i, b_b = D_b_i b_i, gyro and tachometers exact.
/// `sun_fraction` is the shadow function: in umbra (0) the Sun sensors see nothing (sun_valid false, s_b zero);
/// in penumbra the ideal sensors still give the direction.
SensorReadings ideal_sensors(const Mat3& D_b_i, const Vec3& s_i, const Vec3& b_i, const Vec3& w_b_bi,
                             const Vec3& Omega_rw, double sun_fraction = 1.0, double t = 0.0);
/// The same given the true direction s_b = (D_b_i s_i).normalized() (the run loop has it already): the same bits.
SensorReadings ideal_sensors_given_sun(const Vec3& s_b, const Mat3& D_b_i, const Vec3& b_i, const Vec3& w_b_bi,
                                       const Vec3& Omega_rw, double sun_fraction, double t);

}  // namespace adcs
