// sun_sensors.hpp — coarse Sun sensors (cosine photodiodes) and an optional fine Sun sensor on +X: truth in
// (the Sun direction in the body frame and the shadow function), readings out (each detector's output, the Sun
// vector the flight software gets and its validity).
//
// References: [1] Wertz (ed.), Spacecraft Attitude Determination and Control (1978), Sec. 6.1 (cosine detectors:
//   output proportional to the cosine of the angle of incidence); [2] Basilisk, module cssWlsEst (weighted
//   least-squares Sun heading from coarse Sun sensors: minimise sum_k w_k (n_k^T s - y_k)^2 over the detectors
//   above a use threshold, normal equations, normalised); [3] Bradford Space, Cosine Sun Sensor (CoSS) product
//   page: 160 deg full-cone field of view, "at least three sensors with different viewing directions" to
//   reconstitute the Sun vector, "typically eight to twelve CoSS per space platform"; [4] NewSpace Systems
//   NFSS-411 fine Sun sensor (cubesatshop.com product page): field of view 140 deg (+-70 deg), accuracy +-0.1 deg,
//   5 Hz.
// Conventions: body frame b, +X the axis pointed at the Sun and the fine sensor's boresight; s_b a unit vector;
//   angles in rad; detector outputs normalised (1 = the Sun on the normal, unshadowed, scale 1).
//   Every call draws the same number of normals from the stream whatever the geometry (one per detector, then two
//   for the fine sensor when it is fitted), so that a run's other draws do not shift with the Sun's direction.
#pragma once
#include <string>
#include <vector>

#include "adcs/random.hpp"
#include "adcs/types.hpp"

namespace adcs {

/// One cosine detector.
struct CssParams {
  Vec3 normal_b = Vec3::UnitX();  // unit normal, body frame (|n| = 1 within 1e-9)
  double fov_half_angle = 1.0;    // rad, in (0, pi/2]: no output when the Sun is farther than this from the normal
  double scale = 1;               // 1, > 0: output with the Sun on the normal (the flight software knows it)
  double noise_sigma = 0;         // 1, >= 0: white noise of the normalised output, per sample
};

struct SunSensorParams {
  std::vector<CssParams> css;         // the coarse detectors (may be empty when the fine sensor is fitted)
  int min_lit = 3;                    // >= 3: detectors above the threshold needed for a coarse Sun vector
  double lit_threshold = 0;           // 1, in [0, 1): a detector is used when its output exceeds this [2]
  bool fine = false;                  // a fine Sun sensor with boresight +X
  double fine_fov_half_angle = 1.2217304763960306;  // rad, in (0, pi/2] (70 deg, [4])
  double fine_noise_sigma = 0;        // rad, >= 0: angle noise per axis about the two axes perpendicular to +X
  /// Throws ConfigError naming the key under `path` (e.g. "sensors.sun.css[2].normal"), the value, the range.
  void validate(const std::string& path = "sensors.sun") const;
};

struct SunSensorOutput {
  std::vector<double> y;  // each detector's normalised output (>= 0), in the order of SunSensorParams::css
  int n_lit = 0;          // detectors whose output exceeds lit_threshold
  bool valid = false;     // a Sun vector is available
  bool from_fine = false; // it is the fine sensor's
  Vec3 s_b = Vec3::Zero();  // the measured Sun unit vector when valid, else zero
};

/// The readings [1], [2], [4]: for each detector y_k = scale_k max(0, n_k . s) nu + sigma_k e_k when the Sun is in
/// its field of view (n_k . s >= cos fov_k) and the satellite is not in umbra (nu = sun_fraction > 0), else 0
/// (dark current neglected); a noisy output is clipped at 0 (a photodiode current is not negative). The Sun
/// vector: the fine sensor's when it is fitted and the Sun is in its field of view (s_x >= cos fov, nu > 0): the
/// true direction turned by a rotation vector (0, sigma e_1, sigma e_2); else the coarse weighted least-squares
/// estimate css_wls_estimate(). `s_b_true` must be a unit vector, sun_fraction in [0, 1]; assumes valid parameters.
SunSensorOutput measure_sun(const SunSensorParams& p, const Vec3& s_b_true, double sun_fraction, RandomStream& rng);
/// The cosines of the fields of view that measure_sun compares with: one per coarse detector, then the fine
/// sensor's (computed once by a caller that reads at every step: SensorSuite).
std::vector<double> fov_cosines(const SunSensorParams& p);
/// measure_sun with the cosines of fov_cosines(p) given: the same readings bit for bit.
SunSensorOutput measure_sun(const SunSensorParams& p, const std::vector<double>& cos_fov, const Vec3& s_b_true,
                            double sun_fraction, RandomStream& rng);

/// The coarse estimate [2] from outputs y (one per detector of `css`): the detectors with y_k > lit_threshold
/// are used, each with weight 1 (all detectors of a set are alike: equal noise) and its output divided by its
/// known scale; s minimises sum_k (n_k^T s - y_k / scale_k)^2, i.e. solves (sum n_k n_k^T) s = sum n_k y_k/scale_k,
/// and is normalised (the dimming nu and any common factor drop out). False (s_b zero) with fewer than min_lit
/// detectors used or a singular geometry (smallest eigenvalue of sum n n^T below 1e-6 of the largest: the lit
/// normals are coplanar).
bool css_wls_estimate(const SunSensorParams& p, const std::vector<double>& y, Vec3& s_b, int* n_lit = nullptr);

/// A standard set covering 4 pi sr with at least 3 non-coplanar detectors lit in every direction: 12 detectors
/// with normals at the midpoints of a cube's edges, (+-1, +-1, 0)/sqrt 2 and its permutations (the vertices of
/// a cuboctahedron), each with a field-of-view half-angle of 80 deg ([3]'s 160 deg full cone). The fewest lit is 3,
/// along a cube diagonal (3 normals at 35.3 deg, the next at 90 deg); tests/test_sun_sensors.cpp checks the
/// count and the conditioning over the sphere.
std::vector<CssParams> standard_css_set(double fov_half_angle = 1.3962634015954636, double noise_sigma = 0,
                                        double scale = 1);

}  // namespace adcs
