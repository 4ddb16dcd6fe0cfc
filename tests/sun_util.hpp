// sun_util.hpp — helpers of the Sun models' tests: a UTC calendar date as a Julian date, the angle of two vectors.
#pragma once
#include <cmath>

#include "adcs/time.hpp"
#include "adcs/types.hpp"

namespace testutil {

inline adcs::JulianDate jd_of(int y, int mo, int d, int h = 0, int mi = 0, double s = 0.0) {
  return adcs::utc_to_jd(adcs::UtcCalendar{y, mo, d, h, mi, s});
}

/// The angle between a and b (rad), accurate at every angle (atan2 of |a x b| and a . b).
inline double angle_between(const adcs::Vec3& a, const adcs::Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace testutil
