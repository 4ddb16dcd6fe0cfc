// frames.cpp — TEME -> PEF (GMST only) and ECEF -> local north-east-down.
//
// References:
//   [1] The assignment's appendix, eci_to_ecef: D_e_i = [[c, s, 0], [-s, c, 0], [0, 0, 1]] of GMST.
//   [2] Vallado (2013), Sec. 3.7 and Eq. 3-90: r_PEF = ROT3(theta_GMST) r_TEME.
//   [3] Farrell, J. A. (2008). Aided Navigation. McGraw-Hill. Eq. 2.30: the rows of D_n_e are the north, east
//       and down unit vectors of the geodetic point, in ECEF components.
#include "adcs/frames.hpp"

#include <cmath>

#include "adcs/attitude.hpp"

namespace adcs {

Mat3 dcm_pef_from_teme(double gmst) { return rot3(gmst); }  // [1], [2]: the same matrix

Mat3 dcm_ned_from_ecef(double lat, double lon) {
  return dcm_ned_from_ecef(std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon));
}

Mat3 dcm_ned_from_ecef(double sl, double cl, double so, double co) {
  Mat3 D_n_e;
  D_n_e << -sl * co, -sl * so, cl,  // north: d(up)/d(lat), tangent to the meridian
      -so, co, 0.0,                 // east: d(up)/d(lon) / cos(lat), tangent to the parallel
      -cl * co, -cl * so, -sl;      // down: minus the ellipsoid normal [3, Eq. 2.30]
  return D_n_e;
}

}  // namespace adcs
