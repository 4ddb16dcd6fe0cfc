// geodesy.hpp — WGS84 ellipsoid: ECEF <-> geodetic latitude, longitude, height.
//
// References: [1] NIMA TR8350.2 (2000), Table 3.1 (a, 1/f); [2] Vallado (2013) Alg. 12 (p. 172) and
//   Ex. 3-3; the inverse is an iteration converged to < 1e-6 m and < 1e-11 rad from 100 km below the ellipsoid
//   to 100 000 km above it, poles included (see geodesy.cpp for the method).
#pragma once
#include "adcs/types.hpp"

namespace adcs {

namespace wgs84 {
inline constexpr double a = 6378137.0;              // m, semi-major axis [1]
inline constexpr double f = 1.0 / 298.257223563;    // flattening [1]
inline constexpr double b = a * (1.0 - f);          // m, semi-minor axis
inline constexpr double e2 = f * (2.0 - f);         // first eccentricity squared
}  // namespace wgs84

struct Geodetic {
  double lat = 0;  // rad, geodetic latitude, [-pi/2, pi/2]
  double lon = 0;  // rad, east longitude, (-pi, pi]
  double h = 0;    // m, height above the ellipsoid along its normal
};

Vec3 geodetic_to_ecef(const Geodetic& g);
Geodetic ecef_to_geodetic(const Vec3& r_e);

/// What the field model needs of a point, without the longitude's angle: ecef_to_geodetic's latitude and height
/// (the same bits), the latitude's sine and cosine, and p = hypot(x, y) (the longitude's are y / p and x / p).
struct GeodeticPoint {
  double lat = 0, h = 0;           // rad, m: as Geodetic (lat NaN where not asked for)
  double sin_lat = 0, cos_lat = 1;  // of lat
  double p = 0;                     // m, distance from the polar axis
};
GeodeticPoint ecef_to_geodetic_point(const Vec3& r_e);
/// ecef_to_geodetic_point(r_e[i]) into out[i], i < n (that is this of one point): each step for the points side
/// by side. Without `latitude` the angle lat is not computed (NaN); its sine and cosine always are.
void ecef_to_geodetic_points(const Vec3* r_e, std::size_t n, GeodeticPoint* out, bool latitude = true);

}  // namespace adcs
