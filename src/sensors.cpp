// sensors.cpp — ideal sensors (see sensors.hpp).
#include "adcs/sensors.hpp"

namespace adcs {

SensorReadings ideal_sensors(const Mat3& D_b_i, const Vec3& s_i, const Vec3& b_i, const Vec3& w_b_bi,
                             const Vec3& Omega_rw, double sun_fraction, double t) {
  return ideal_sensors_given_sun(sun_fraction > 0 ? Vec3((D_b_i * s_i).normalized()) : Vec3::Zero(), D_b_i, b_i,
                                 w_b_bi, Omega_rw, sun_fraction, t);
}

SensorReadings ideal_sensors_given_sun(const Vec3& s_b, const Mat3& D_b_i, const Vec3& b_i, const Vec3& w_b_bi,
                                       const Vec3& Omega_rw, double sun_fraction, double t) {
  SensorReadings y;
  y.t = t;
  y.sun_valid = sun_fraction > 0;
  y.sun_light = sun_fraction > 0;
  y.s_b = y.sun_valid ? s_b : Vec3::Zero();
  y.b_b = D_b_i * b_i;
  y.w_b_bi = w_b_bi;
  y.Omega_rw = Omega_rw;
  return y;
}

}  // namespace adcs
