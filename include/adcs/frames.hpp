// frames.hpp — TEME -> PEF rotation (GMST only) and the local north-east-down frame.
//
// References: [1] the assignment's appendix (eci_to_ecef); [2] Vallado (2013) Sec. 3.7, Eq. 3-90;
//   [3] NIMA TR8350.2 / Farrell, "Aided Navigation" (2008), Eq. 2.30 (NED <-> ECEF).
// Conventions: `i` TEME, `e` PEF, `n` NED at a geodetic point (lat geodetic, lon east, rad).
#pragma once
#include "adcs/types.hpp"

namespace adcs {

/// D_e_i = [[c, s, 0], [-s, c, 0], [0, 0, 1]] with c, s of GMST [1]: r_e = D_e_i r_i.
Mat3 dcm_pef_from_teme(double gmst);
/// D_n_e at geodetic latitude `lat` and east longitude `lon` [rad]: x_n = D_n_e x_e [3].
/// Rows are the north, east, down unit vectors expressed in ECEF.
Mat3 dcm_ned_from_ecef(double lat, double lon);
/// The same from the sines and cosines of latitude and longitude (when the caller has them: no trigonometry).
Mat3 dcm_ned_from_ecef(double sin_lat, double cos_lat, double sin_lon, double cos_lon);

}  // namespace adcs
