// sgp4.cpp — see sgp4.hpp. Written from the equations of [1] as corrected and restructured in [2]; the
// internal units are those of the theory: Earth radii, minutes, radians ("canonical" units with xke), and
// km, km/s at the output of the kernel, converted to SI once in Sgp4::at_minutes.
//
// The variable names follow [2] where a reader will want to compare (cc1, d2201, xlcof, ...), so that each
// expression can be checked against the paper; the structure is this file's own: a Record of everything fixed at
// initialisation, and pure functions of (Record, time).
#include "adcs/sgp4.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/remainder.hpp"
#include "adcs/units.hpp"
#include "lanes/vectors.hpp"
#include "small_rotation.hpp"

namespace adcs {

#if defined(__GNUC__)
#define SGP4_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SGP4_ALWAYS_INLINE inline
#endif

namespace {

constexpr double pi = units::pi;
constexpr double two_pi = units::two_pi;
constexpr double x2o3 = 2.0 / 3.0;

// WGS-72 [2, getgravconst "wgs72"].
namespace wgs72 {
constexpr double mu = 398600.8;         // km^3/s^2
constexpr double radius = 6378.135;     // km
constexpr double j2 = 0.001082616;
constexpr double j3 = -0.00000253881;
constexpr double j4 = -0.00000165597;
constexpr double j3oj2 = j3 / j2;
}  // namespace wgs72

// sqrt(mu / R^3) in 1/min (the "ke" of [1]), computed as the reference does; kept in the Record.
double xke() { return 60.0 / std::sqrt(wgs72::radius * wgs72::radius * wgs72::radius / wgs72::mu); }

// IAU-82 GMST [3, Eq. 3-47] of a single-double UT1 Julian date, as the reference's gstime [2].
double gstime(double jdut1) {
  const double tut1 = (jdut1 - 2451545.0) / 36525.0;
  double temp = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 +
                (876600.0 * 3600.0 + 8640184.812866) * tut1 + 67310.54841;  // s
  temp = fmod_exact(temp * (pi / 180.0) / 240.0, two_pi);  // 360 deg / 86400 s = 1/240 deg/s
  if (temp < 0.0) temp += two_pi;
  return temp;
}

}  // namespace

namespace sgp4_detail {

// Everything fixed by sgp4init [2]: mean elements, secular rates, drag coefficients, deep-space constants.
struct Record {
  double xke = 0;
  // Mean elements at epoch (rad, rad/min: `no` is the un-Kozai'd mean motion of [2, initl]).
  double ecco = 0, inclo = 0, nodeo = 0, argpo = 0, mo = 0, no = 0, bstar = 0;
  bool deep = false;  // method 'd'
  bool isimp = false;
  // Near-Earth secular and drag terms [2, sgp4init].
  double aycof = 0, con41 = 0, cc1 = 0, cc4 = 0, cc5 = 0, d2 = 0, d3 = 0, d4 = 0, delmo = 0, eta = 0;
  double argpdot = 0, omgcof = 0, sinmao = 0, t2cof = 0, t3cof = 0, t4cof = 0, t5cof = 0;
  double x1mth2 = 0, x7thm1 = 0, mdot = 0, nodedot = 0, xlcof = 0, xmcof = 0, nodecf = 0;
  // Near-Earth, where the secular inclination and mean motion stay inclo and no: sin, cos of inclo and
  // pow(xke / no, 2/3), once (the values the secular step computed at every instant).
  double sin_inclo = 0, cos_inclo = 1, no_pow_x2o3 = 0;
  // Deep space: lunar-solar periodic coefficients [2, dscom] ...
  double e3 = 0, ee2 = 0, peo = 0, pgho = 0, pho = 0, pinco = 0, plo = 0;
  double se2 = 0, se3 = 0, sgh2 = 0, sgh3 = 0, sgh4 = 0, sh2 = 0, sh3 = 0, si2 = 0, si3 = 0, sl2 = 0, sl3 = 0,
         sl4 = 0;
  double xgh2 = 0, xgh3 = 0, xgh4 = 0, xh2 = 0, xh3 = 0, xi2 = 0, xi3 = 0, xl2 = 0, xl3 = 0, xl4 = 0;
  double zmol = 0, zmos = 0;
  double gsto = 0;
  // ... and secular rates and resonance terms [2, dsinit].
  int irez = 0;  // 0 none, 1 synchronous (24 h), 2 half-day (12 h)
  double dedt = 0, didt = 0, dmdt = 0, dnodt = 0, domdt = 0;
  double d2201 = 0, d2211 = 0, d3210 = 0, d3222 = 0, d4410 = 0, d4422 = 0, d5220 = 0, d5232 = 0, d5421 = 0,
         d5433 = 0;
  double del1 = 0, del2 = 0, del3 = 0, xfact = 0, xlamo = 0;
};

}  // namespace sgp4_detail

namespace {

using sgp4_detail::Record;

// ---- dscom [2]: deep-space common terms (lunar and solar) ------------------------------------------------------
struct Dscom {
  double snodm, cnodm, sinim, cosim, sinomm, cosomm, day, em, emsq, gam, rtemsq, nm;
  double s1, s2, s3, s4, s5, s6, s7, ss1, ss2, ss3, ss4, ss5, ss6, ss7;
  double sz1, sz2, sz3, sz11, sz12, sz13, sz21, sz22, sz23, sz31, sz32, sz33;
  double z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
};

Dscom dscom(double epoch, double ep, double argpp, double tc, double inclp, double nodep, double np, Record& rec) {
  constexpr double zes = 0.01675, zel = 0.05490;
  constexpr double c1ss = 2.9864797e-6, c1l = 4.7968065e-7;
  constexpr double zsinis = 0.39785416, zcosis = 0.91744867;
  constexpr double zcosgs = 0.1945905, zsings = -0.98088458;

  Dscom d{};
  d.nm = np;
  d.em = ep;
  d.snodm = std::sin(nodep);
  d.cnodm = std::cos(nodep);
  d.sinomm = std::sin(argpp);
  d.cosomm = std::cos(argpp);
  d.sinim = std::sin(inclp);
  d.cosim = std::cos(inclp);
  d.emsq = d.em * d.em;
  const double betasq = 1.0 - d.emsq;
  d.rtemsq = std::sqrt(betasq);

  // Initialise the lunar and solar terms.
  rec.peo = rec.pinco = rec.plo = rec.pgho = rec.pho = 0.0;
  d.day = epoch + 18261.5 + tc / 1440.0;  // days from 1900 Jan 0.5
  const double xnodce = fmod_exact(4.5236020 - 9.2422029e-4 * d.day, two_pi);
  const double stem = std::sin(xnodce), ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  d.gam = 5.8351514 + 0.0019443680 * d.day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = d.gam + zx - xnodce;
  const double zcosgl = std::cos(zx), zsingl = std::sin(zx);

  // Solar terms first (lsflg 1), then lunar (lsflg 2).
  double zcosg = zcosgs, zsing = zsings, zcosi = zcosis, zsini = zsinis, zcosh = d.cnodm, zsinh = d.snodm;
  double cc = c1ss;
  const double xnoi = 1.0 / d.nm;
  for (int lsflg = 1; lsflg <= 2; ++lsflg) {
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = d.cosim * a7 + d.sinim * a8;
    const double a4 = d.cosim * a9 + d.sinim * a10;
    const double a5 = -d.sinim * a7 + d.cosim * a8;
    const double a6 = -d.sinim * a9 + d.cosim * a10;

    const double x1 = a1 * d.cosomm + a2 * d.sinomm;
    const double x2 = a3 * d.cosomm + a4 * d.sinomm;
    const double x3 = -a1 * d.sinomm + a2 * d.cosomm;
    const double x4 = -a3 * d.sinomm + a4 * d.cosomm;
    const double x5 = a5 * d.sinomm;
    const double x6 = a6 * d.sinomm;
    const double x7 = a5 * d.cosomm;
    const double x8 = a6 * d.cosomm;

    d.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    d.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    d.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    d.z1 = 3.0 * (a1 * a1 + a2 * a2) + d.z31 * d.emsq;
    d.z2 = 6.0 * (a1 * a3 + a2 * a4) + d.z32 * d.emsq;
    d.z3 = 3.0 * (a3 * a3 + a4 * a4) + d.z33 * d.emsq;
    d.z11 = -6.0 * a1 * a5 + d.emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    d.z12 = -6.0 * (a1 * a6 + a3 * a5) + d.emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    d.z13 = -6.0 * a3 * a6 + d.emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    d.z21 = 6.0 * a2 * a5 + d.emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    d.z22 = 6.0 * (a4 * a5 + a2 * a6) + d.emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    d.z23 = 6.0 * a4 * a6 + d.emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    d.z1 = d.z1 + d.z1 + betasq * d.z31;
    d.z2 = d.z2 + d.z2 + betasq * d.z32;
    d.z3 = d.z3 + d.z3 + betasq * d.z33;
    d.s3 = cc * xnoi;
    d.s2 = -0.5 * d.s3 / d.rtemsq;
    d.s4 = d.s3 * d.rtemsq;
    d.s1 = -15.0 * d.em * d.s4;
    d.s5 = x1 * x3 + x2 * x4;
    d.s6 = x2 * x3 + x1 * x4;
    d.s7 = x2 * x4 - x1 * x3;

    if (lsflg == 1) {  // keep the solar terms, set up the lunar ones
      d.ss1 = d.s1; d.ss2 = d.s2; d.ss3 = d.s3; d.ss4 = d.s4; d.ss5 = d.s5; d.ss6 = d.s6; d.ss7 = d.s7;
      d.sz1 = d.z1; d.sz2 = d.z2; d.sz3 = d.z3;
      d.sz11 = d.z11; d.sz12 = d.z12; d.sz13 = d.z13;
      d.sz21 = d.z21; d.sz22 = d.z22; d.sz23 = d.z23;
      d.sz31 = d.z31; d.sz32 = d.z32; d.sz33 = d.z33;
      zcosg = zcosgl;
      zsing = zsingl;
      zcosi = zcosil;
      zsini = zsinil;
      zcosh = zcoshl * d.cnodm + zsinhl * d.snodm;
      zsinh = d.snodm * zcoshl - d.cnodm * zsinhl;
      cc = c1l;
    }
  }

  rec.zmol = fmod_exact(4.7199672 + 0.22997150 * d.day - d.gam, two_pi);
  rec.zmos = fmod_exact(6.2565837 + 0.017201977 * d.day, two_pi);

  // Solar periodic coefficients.
  rec.se2 = 2.0 * d.ss1 * d.ss6;
  rec.se3 = 2.0 * d.ss1 * d.ss7;
  rec.si2 = 2.0 * d.ss2 * d.sz12;
  rec.si3 = 2.0 * d.ss2 * (d.sz13 - d.sz11);
  rec.sl2 = -2.0 * d.ss3 * d.sz2;
  rec.sl3 = -2.0 * d.ss3 * (d.sz3 - d.sz1);
  rec.sl4 = -2.0 * d.ss3 * (-21.0 - 9.0 * d.emsq) * zes;
  rec.sgh2 = 2.0 * d.ss4 * d.sz32;
  rec.sgh3 = 2.0 * d.ss4 * (d.sz33 - d.sz31);
  rec.sgh4 = -18.0 * d.ss4 * zes;
  rec.sh2 = -2.0 * d.ss2 * d.sz22;
  rec.sh3 = -2.0 * d.ss2 * (d.sz23 - d.sz21);
  // Lunar periodic coefficients.
  rec.ee2 = 2.0 * d.s1 * d.s6;
  rec.e3 = 2.0 * d.s1 * d.s7;
  rec.xi2 = 2.0 * d.s2 * d.z12;
  rec.xi3 = 2.0 * d.s2 * (d.z13 - d.z11);
  rec.xl2 = -2.0 * d.s3 * d.z2;
  rec.xl3 = -2.0 * d.s3 * (d.z3 - d.z1);
  rec.xl4 = -2.0 * d.s3 * (-21.0 - 9.0 * d.emsq) * zel;
  rec.xgh2 = 2.0 * d.s4 * d.z32;
  rec.xgh3 = 2.0 * d.s4 * (d.z33 - d.z31);
  rec.xgh4 = -18.0 * d.s4 * zel;
  rec.xh2 = -2.0 * d.s2 * d.z22;
  rec.xh3 = -2.0 * d.s2 * (d.z23 - d.z21);
  return d;
}

// ---- dsinit [2]: deep-space secular rates and the resonance terms -----------------------------------------------
void dsinit(const Dscom& d, double tc, double eccsq, Record& rec) {
  constexpr double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7;
  constexpr double root22 = 1.7891679e-6, root44 = 7.3636953e-9, root54 = 2.1765803e-9;
  constexpr double rptim = 4.37526908801129966e-3;  // Earth rotation, rad/min
  constexpr double root32 = 3.7393792e-7, root52 = 1.1428639e-7;
  constexpr double znl = 1.5835218e-4, zns = 1.19459e-5;

  const double nm = d.nm, em = d.em, inclm = rec.inclo, cosim = d.cosim, sinim = d.sinim;
  double emsq = d.emsq;

  rec.irez = 0;
  if (nm < 0.0052359877 && nm > 0.0034906585) rec.irez = 1;
  if (nm >= 8.26e-3 && nm <= 9.24e-3 && em >= 0.5) rec.irez = 2;

  // Solar secular terms.
  const double ses = d.ss1 * zns * d.ss5;
  const double sis = d.ss2 * zns * (d.sz11 + d.sz13);
  const double sls = -zns * d.ss3 * (d.sz1 + d.sz3 - 14.0 - 6.0 * emsq);
  const double sghs = d.ss4 * zns * (d.sz31 + d.sz33 - 6.0);
  double shs = -zns * d.ss2 * (d.sz21 + d.sz23);
  const bool near_equatorial = inclm < 5.2359877e-2 || inclm > pi - 5.2359877e-2;  // 3 deg
  if (near_equatorial) shs = 0.0;
  if (sinim != 0.0) shs = shs / sinim;
  const double sgs = sghs - cosim * shs;

  // Lunar secular terms.
  rec.dedt = ses + d.s1 * znl * d.s5;
  rec.didt = sis + d.s2 * znl * (d.z11 + d.z13);
  rec.dmdt = sls - znl * d.s3 * (d.z1 + d.z3 - 14.0 - 6.0 * emsq);
  const double sghl = d.s4 * znl * (d.z31 + d.z33 - 6.0);
  double shll = -znl * d.s2 * (d.z21 + d.z23);
  if (near_equatorial) shll = 0.0;
  rec.domdt = sgs + sghl;
  rec.dnodt = shs;
  if (sinim != 0.0) {
    rec.domdt = rec.domdt - cosim / sinim * shll;
    rec.dnodt = rec.dnodt + shll / sinim;
  }

  // Resonances. (The reference also advances em, inclm, ... by the rates times t here; at t = 0 that is nil.)
  const double theta = fmod_exact(rec.gsto + tc * rptim, two_pi);
  if (rec.irez == 0) return;
  const double aonv = std::pow(nm / rec.xke, x2o3);

  if (rec.irez == 2) {  // geopotential resonance of 12-hour orbits
    const double cosisq = cosim * cosim;
    const double e = rec.ecco;
    emsq = eccsq;
    const double eoc = e * emsq;
    const double g201 = -0.306 - (e - 0.64) * 0.440;
    double g211, g310, g322, g410, g422, g520, g521, g532, g533;
    if (e <= 0.65) {
      g211 = 3.616 - 13.2470 * e + 16.2900 * emsq;
      g310 = -19.302 + 117.3900 * e - 228.4190 * emsq + 156.5910 * eoc;
      g322 = -18.9068 + 109.7927 * e - 214.6334 * emsq + 146.5816 * eoc;
      g410 = -41.122 + 242.6940 * e - 471.0940 * emsq + 313.9530 * eoc;
      g422 = -146.407 + 841.8800 * e - 1629.014 * emsq + 1083.4350 * eoc;
      g520 = -532.114 + 3017.977 * e - 5740.032 * emsq + 3708.2760 * eoc;
    } else {
      g211 = -72.099 + 331.819 * e - 508.738 * emsq + 266.724 * eoc;
      g310 = -346.844 + 1582.851 * e - 2415.925 * emsq + 1246.113 * eoc;
      g322 = -342.585 + 1554.908 * e - 2366.899 * emsq + 1215.972 * eoc;
      g410 = -1052.797 + 4758.686 * e - 7193.992 * emsq + 3651.957 * eoc;
      g422 = -3581.690 + 16178.110 * e - 24462.770 * emsq + 12422.520 * eoc;
      if (e > 0.715)
        g520 = -5149.66 + 29936.92 * e - 54087.36 * emsq + 31324.56 * eoc;
      else
        g520 = 1464.74 - 4664.75 * e + 3763.64 * emsq;
    }
    if (e < 0.7) {
      g533 = -919.22770 + 4988.6100 * e - 9064.7700 * emsq + 5542.21 * eoc;
      g521 = -822.71072 + 4568.6173 * e - 8491.4146 * emsq + 5337.524 * eoc;
      g532 = -853.66600 + 4690.2500 * e - 8624.7700 * emsq + 5341.4 * eoc;
    } else {
      g533 = -37995.780 + 161616.52 * e - 229838.20 * emsq + 109377.94 * eoc;
      g521 = -51752.104 + 218913.95 * e - 309468.16 * emsq + 146349.42 * eoc;
      g532 = -40023.880 + 170470.89 * e - 242699.48 * emsq + 115605.82 * eoc;
    }
    const double sini2 = sinim * sinim;
    const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
    const double f221 = 1.5 * sini2;
    const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
    const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
    const double f441 = 35.0 * sini2 * f220;
    const double f442 = 39.3750 * sini2 * sini2;
    const double f522 =
        9.84375 * sinim * (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) + 0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
    const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
    const double f542 = 29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
    const double f543 = 29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
    const double xno2 = nm * nm;
    const double ainv2 = aonv * aonv;
    double temp1 = 3.0 * xno2 * ainv2;
    double temp = temp1 * root22;
    rec.d2201 = temp * f220 * g201;
    rec.d2211 = temp * f221 * g211;
    temp1 = temp1 * aonv;
    temp = temp1 * root32;
    rec.d3210 = temp * f321 * g310;
    rec.d3222 = temp * f322 * g322;
    temp1 = temp1 * aonv;
    temp = 2.0 * temp1 * root44;
    rec.d4410 = temp * f441 * g410;
    rec.d4422 = temp * f442 * g422;
    temp1 = temp1 * aonv;
    temp = temp1 * root52;
    rec.d5220 = temp * f522 * g520;
    rec.d5232 = temp * f523 * g532;
    temp = 2.0 * temp1 * root54;
    rec.d5421 = temp * f542 * g521;
    rec.d5433 = temp * f543 * g533;
    rec.xlamo = fmod_exact(rec.mo + rec.nodeo + rec.nodeo - theta - theta, two_pi);
    rec.xfact = rec.mdot + rec.dmdt + 2.0 * (rec.nodedot + rec.dnodt - rptim) - rec.no;
  }

  if (rec.irez == 1) {  // synchronous resonance
    const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
    const double g310 = 1.0 + 2.0 * emsq;
    const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
    const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
    const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
    double f330 = 1.0 + cosim;
    f330 = 1.875 * f330 * f330 * f330;
    rec.del1 = 3.0 * nm * nm * aonv * aonv;
    rec.del2 = 2.0 * rec.del1 * f220 * g200 * q22;
    rec.del3 = 3.0 * rec.del1 * f330 * g300 * q33 * aonv;
    rec.del1 = rec.del1 * f311 * g310 * q31 * aonv;
    rec.xlamo = fmod_exact(rec.mo + rec.nodeo + rec.argpo - theta, two_pi);
    const double xpidot = rec.argpdot + rec.nodedot;
    rec.xfact = rec.mdot + xpidot - rptim + rec.dmdt + rec.domdt + rec.dnodt - rec.no;
  }
}

// ---- dspace [2]: deep-space secular effects and the resonance integration --------------------------------------
struct MeanElements {
  double em, argpm, inclm, mm, nodem, nm;
};

// Adds the deep-space secular rates over t and, for a resonant orbit, integrates the resonance from the epoch
// (restarted every call: see sgp4.hpp). `m` holds the near-Earth secular elements on entry.
void dspace(const Record& rec, double t, MeanElements& m) {
  constexpr double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087;
  constexpr double g22 = 5.7686396, g32 = 0.95240898, g44 = 1.8014998, g52 = 1.0508330, g54 = 4.4108898;
  constexpr double rptim = 4.37526908801129966e-3;
  constexpr double stepp = 720.0, stepn = -720.0, step2 = 259200.0;

  const double theta = fmod_exact(rec.gsto + t * rptim, two_pi);
  m.em += rec.dedt * t;
  m.inclm += rec.didt * t;
  m.argpm += rec.domdt * t;
  m.nodem += rec.dnodt * t;
  m.mm += rec.dmdt * t;
  if (rec.irez == 0) return;

  // Euler-Maclaurin steps of 720 min from the epoch towards t, then a Taylor step of the remainder ft.
  double atime = 0.0, xni = rec.no, xli = rec.xlamo;
  const double delt = t > 0.0 ? stepp : stepn;
  double ft = 0.0, xndt = 0.0, xldot = 0.0, xnddt = 0.0;
  while (true) {
    if (rec.irez != 2) {  // near-synchronous
      xndt = rec.del1 * std::sin(xli - fasx2) + rec.del2 * std::sin(2.0 * (xli - fasx4)) +
             rec.del3 * std::sin(3.0 * (xli - fasx6));
      xldot = xni + rec.xfact;
      xnddt = rec.del1 * std::cos(xli - fasx2) + 2.0 * rec.del2 * std::cos(2.0 * (xli - fasx4)) +
              3.0 * rec.del3 * std::cos(3.0 * (xli - fasx6));
      xnddt = xnddt * xldot;
    } else {  // near half-day
      const double xomi = rec.argpo + rec.argpdot * atime;
      const double x2omi = xomi + xomi;
      const double x2li = xli + xli;
      xndt = rec.d2201 * std::sin(x2omi + xli - g22) + rec.d2211 * std::sin(xli - g22) +
             rec.d3210 * std::sin(xomi + xli - g32) + rec.d3222 * std::sin(-xomi + xli - g32) +
             rec.d4410 * std::sin(x2omi + x2li - g44) + rec.d4422 * std::sin(x2li - g44) +
             rec.d5220 * std::sin(xomi + xli - g52) + rec.d5232 * std::sin(-xomi + xli - g52) +
             rec.d5421 * std::sin(xomi + x2li - g54) + rec.d5433 * std::sin(-xomi + x2li - g54);
      xldot = xni + rec.xfact;
      xnddt = rec.d2201 * std::cos(x2omi + xli - g22) + rec.d2211 * std::cos(xli - g22) +
              rec.d3210 * std::cos(xomi + xli - g32) + rec.d3222 * std::cos(-xomi + xli - g32) +
              rec.d5220 * std::cos(xomi + xli - g52) + rec.d5232 * std::cos(-xomi + xli - g52) +
              2.0 * (rec.d4410 * std::cos(x2omi + x2li - g44) + rec.d4422 * std::cos(x2li - g44) +
                     rec.d5421 * std::cos(xomi + x2li - g54) + rec.d5433 * std::cos(-xomi + x2li - g54));
      xnddt = xnddt * xldot;
    }
    if (std::abs(t - atime) >= stepp) {
      xli = xli + xldot * delt + xndt * step2;
      xni = xni + xndt * delt + xnddt * step2;
      atime = atime + delt;
    } else {
      ft = t - atime;
      break;
    }
  }
  m.nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
  const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
  if (rec.irez != 1)
    m.mm = xl - 2.0 * m.nodem + 2.0 * theta;
  else
    m.mm = xl - m.nodem - m.argpm + theta;
}

// ---- dpper [2]: lunar-solar periodics (applied, init = 'n'), opsmode 'i' --------------------------------------
void dpper(const Record& rec, double t, double& ep, double& inclp, double& nodep, double& argpp, double& mp) {
  constexpr double zns = 1.19459e-5, zes = 0.01675, znl = 1.5835218e-4, zel = 0.05490;

  // Solar.
  double zm = rec.zmos + zns * t;
  double zf = zm + 2.0 * zes * std::sin(zm);
  double sinzf = std::sin(zf);
  double f2 = 0.5 * sinzf * sinzf - 0.25;
  double f3 = -0.5 * sinzf * std::cos(zf);
  const double ses = rec.se2 * f2 + rec.se3 * f3;
  const double sis = rec.si2 * f2 + rec.si3 * f3;
  const double sls = rec.sl2 * f2 + rec.sl3 * f3 + rec.sl4 * sinzf;
  const double sghs = rec.sgh2 * f2 + rec.sgh3 * f3 + rec.sgh4 * sinzf;
  const double shs = rec.sh2 * f2 + rec.sh3 * f3;
  // Lunar.
  zm = rec.zmol + znl * t;
  zf = zm + 2.0 * zel * std::sin(zm);
  sinzf = std::sin(zf);
  f2 = 0.5 * sinzf * sinzf - 0.25;
  f3 = -0.5 * sinzf * std::cos(zf);
  const double sel = rec.ee2 * f2 + rec.e3 * f3;
  const double sil = rec.xi2 * f2 + rec.xi3 * f3;
  const double sll = rec.xl2 * f2 + rec.xl3 * f3 + rec.xl4 * sinzf;
  const double sghl = rec.xgh2 * f2 + rec.xgh3 * f3 + rec.xgh4 * sinzf;
  const double shll = rec.xh2 * f2 + rec.xh3 * f3;

  const double pe = ses + sel - rec.peo;
  const double pinc = sis + sil - rec.pinco;
  const double pl = sls + sll - rec.plo;
  double pgh = sghs + sghl - rec.pgho;
  double ph = shs + shll - rec.pho;

  inclp = inclp + pinc;
  ep = ep + pe;
  const double sinip = std::sin(inclp), cosip = std::cos(inclp);
  if (inclp >= 0.2) {  // apply the periodics directly
    ph = ph / sinip;
    pgh = pgh - cosip * ph;
    argpp = argpp + pgh;
    nodep = nodep + ph;
    mp = mp + pl;
  } else {  // Lyddane's modification for small inclinations [2]
    const double sinop = std::sin(nodep), cosop = std::cos(nodep);
    double alfdp = sinip * sinop;
    double betdp = sinip * cosop;
    const double dalf = ph * cosop + pinc * cosip * sinop;
    const double dbet = -ph * sinop + pinc * cosip * cosop;
    alfdp = alfdp + dalf;
    betdp = betdp + dbet;
    nodep = fmod_exact(nodep, two_pi);  // opsmode 'i': no shift of a negative node into [0, 2 pi)
    double xls = mp + argpp + cosip * nodep;
    const double dls = pl + pgh - pinc * nodep * sinip;
    xls = xls + dls;
    const double xnoh = nodep;
    nodep = std::atan2(alfdp, betdp);
    if (std::abs(xnoh - nodep) > pi) nodep = nodep < xnoh ? nodep + two_pi : nodep - two_pi;
    mp = mp + pl;
    argpp = xls - mp - cosip * nodep;
  }
}

// ---- sgp4 [2]: the propagation kernel, km and km/s out ----------------------------------------------------------
struct KernelOut {
  int error;
  double r[3], v[3];
};

// propagate() in three phases (the secular and long-period part, Kepler's equation, the short-period part and
// the orientation), each for a batch of instants before the next (propagate_many): the instants are independent
// chains of libm calls and divisions, and side by side the core overlaps them. Each instant gets the same
// operations as alone, so the same bits; an instant that fails in a phase keeps its error and skips the rest.
struct Phase {  // one instant between the phases
  double t, am, nm, ep, xincp, nodep, sinip, cosip, con41, x1mth2, x7thm1, axnl, aynl, u;
  double eo1, tem5, sineo1, coseo1;
  double sin_eo1, cos_eo1;  // of eo1, carried through the Newton steps (small_rotation.hpp)
};

bool secular_and_long_period(const Record& rec, double t, Phase& ph, KernelOut& out) {
  constexpr double temp4 = 1.5e-12;
  const double xke = rec.xke;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out = KernelOut{0, {nan, nan, nan}, {nan, nan, nan}};
  ph.t = t;

  // Secular gravity and atmospheric drag.
  const double xmdf = rec.mo + rec.mdot * t;
  const double argpdf = rec.argpo + rec.argpdot * t;
  const double nodedf = rec.nodeo + rec.nodedot * t;
  const double t2 = t * t;
  MeanElements m{rec.ecco, argpdf, rec.inclo, xmdf, nodedf + rec.nodecf * t2, rec.no};
  double tempa = 1.0 - rec.cc1 * t;
  double tempe = rec.bstar * rec.cc4 * t;
  double templ = rec.t2cof * t2;
  if (!rec.isimp) {
    const double delomg = rec.omgcof * t;
    double sin_mm, cos_mm;  // of xmdf, reduced to one turn (detail::sincos_by_table)
    detail::sincos_by_table(fmod_exact(xmdf, two_pi), sin_mm, cos_mm);
    const double delmtemp = 1.0 + rec.eta * cos_mm;
    const double delm = rec.xmcof * (delmtemp * delmtemp * delmtemp - rec.delmo);
    const double temp = delomg + delm;
    m.mm = xmdf + temp;
    m.argpm = argpdf - temp;
    const double t3 = t2 * t, t4 = t3 * t;
    tempa = tempa - rec.d2 * t2 - rec.d3 * t3 - rec.d4 * t4;
    // sin(mm): xmdf's turned by the small drag term (libm's where it is not small)
    if (std::abs(temp) <= detail::small_turn_max) {
      detail::turn_by_small_angle(sin_mm, cos_mm, temp);
    } else {
      sin_mm = std::sin(m.mm);
    }
    tempe = tempe + rec.bstar * rec.cc5 * (sin_mm - rec.sinmao);
    templ = templ + rec.t3cof * t3 + t4 * (rec.t4cof + t * rec.t5cof);
  }
  if (rec.deep) dspace(rec, t, m);

  if (m.nm <= 0.0) {
    out.error = 2;
    return false;
  }
  const double am = (rec.deep ? std::pow(xke / m.nm, x2o3) : rec.no_pow_x2o3) * tempa * tempa;
  m.nm = xke / (am * std::sqrt(am));  // am^1.5
  m.em = m.em - tempe;
  if (m.em >= 1.0 || m.em < -0.001 || am < 0.95) {
    out.error = 1;
    return false;
  }
  if (m.em < 1.0e-6) m.em = 1.0e-6;
  m.mm = m.mm + rec.no * templ;
  double xlm = m.mm + m.argpm + m.nodem;
  m.nodem = fmod_exact(m.nodem, two_pi);
  m.argpm = fmod_exact(m.argpm, two_pi);
  xlm = fmod_exact(xlm, two_pi);
  m.mm = fmod_exact(xlm - m.argpm - m.nodem, two_pi);

  // Lunar-solar periodics.
  double ep = m.em, xincp = m.inclm, argpp = m.argpm, nodep = m.nodem, mp = m.mm;
  double sinip = rec.deep ? std::sin(m.inclm) : rec.sin_inclo, cosip = rec.deep ? std::cos(m.inclm) : rec.cos_inclo;
  double aycof = rec.aycof, xlcof = rec.xlcof;
  if (rec.deep) {
    dpper(rec, t, ep, xincp, nodep, argpp, mp);
    if (xincp < 0.0) {
      xincp = -xincp;
      nodep = nodep + pi;
      argpp = argpp - pi;
    }
    if (ep < 0.0 || ep > 1.0) {
      out.error = 3;
      return false;
    }
    // Long-period coefficients at the perturbed inclination.
    sinip = std::sin(xincp);
    cosip = std::cos(xincp);
    aycof = -0.5 * wgs72::j3oj2 * sinip;
    const double den = std::abs(cosip + 1.0) > 1.5e-12 ? 1.0 + cosip : temp4;
    xlcof = -0.25 * wgs72::j3oj2 * sinip * (3.0 + 5.0 * cosip) / den;
  }

  // Long-period periodics.
  double sin_argpp, cos_argpp;
  detail::sincos_by_table(argpp, sin_argpp, cos_argpp);
  const double axnl = ep * cos_argpp;
  const double temp = 1.0 / (am * (1.0 - ep * ep));
  const double aynl = ep * sin_argpp + temp * aycof;
  const double xl = mp + argpp + nodep + temp * xlcof * axnl;

  ph.am = am;
  ph.nm = m.nm;
  ph.ep = ep;
  ph.xincp = xincp;
  ph.nodep = nodep;
  ph.sinip = sinip;
  ph.cosip = cosip;
  ph.con41 = rec.con41;
  ph.x1mth2 = rec.x1mth2;
  ph.x7thm1 = rec.x7thm1;
  ph.axnl = axnl;
  ph.aynl = aynl;
  ph.u = fmod_exact(xl - nodep, two_pi);
  // Kepler's equation in the equinoctial form (at most 10 Newton steps, each limited to 0.95 rad): its start.
  ph.eo1 = ph.u;
  ph.tem5 = 9999.9;
  ph.sineo1 = ph.coseo1 = 0.0;
  detail::sincos_by_table(ph.u, ph.sin_eo1, ph.cos_eo1);
  return true;
}

// One Newton step of Kepler's equation (the loop's body): sineo1, coseo1 are those of eo1 at the step's start, as
// in [2]; the pair is then turned by the step for the next (libm's of the new eo1 after a step above 1/64 rad).
inline void kepler_step(Phase& ph) {
  ph.sineo1 = ph.sin_eo1;
  ph.coseo1 = ph.cos_eo1;
  double tem5 = 1.0 - ph.coseo1 * ph.axnl - ph.sineo1 * ph.aynl;
  tem5 = (ph.u - ph.aynl * ph.coseo1 + ph.axnl * ph.sineo1 - ph.eo1) / tem5;
  if (std::abs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
  ph.tem5 = tem5;
  ph.eo1 = ph.eo1 + tem5;
  if (std::abs(tem5) <= detail::small_turn_max) {
    detail::turn_by_small_angle(ph.sin_eo1, ph.cos_eo1, tem5);
  } else {
    ph.sin_eo1 = std::sin(ph.eo1);
    ph.cos_eo1 = std::cos(ph.eo1);
  }
}

// The short-period part's straight-line statements, for one instant (T = double: short_period) or for W
// instants in SIMD lanes (T = a vector: lanes_propagate), one source for both, so that the lanes keep the
// scalar operations. The caller takes the square roots (std::sqrt, or lane by lane).
template <class T>
struct ShortPeriodTerms {
  T rl, rdotl, rvdotl, betal, sinu, cosu, sin2u, cos2u, temp1, temp2;
};
template <class T>
SGP4_ALWAYS_INLINE void short_period_terms(const T& am, const T& pl, const T& ecose, const T& esine, const T& axnl,
                                           const T& aynl, const T& sineo1, const T& coseo1, const T& sqrt_am,
                                           const T& sqrt_pl, const T& betal, ShortPeriodTerms<T>& o) {
  o.rl = am * (1.0 - ecose);
  o.rdotl = sqrt_am * esine / o.rl;
  o.rvdotl = sqrt_pl / o.rl;
  o.betal = betal;
  T temp = esine / (1.0 + betal);
  o.sinu = am / o.rl * (sineo1 - aynl - axnl * temp);
  o.cosu = am / o.rl * (coseo1 - axnl + aynl * temp);
  o.sin2u = (o.cosu + o.cosu) * o.sinu;
  o.cos2u = 1.0 - 2.0 * o.sinu * o.sinu;
  temp = 1.0 / pl;
  o.temp1 = 0.5 * wgs72::j2 * temp;
  o.temp2 = o.temp1 * temp;
}
// The short-period periodics: mrt, su's and the inclination's corrections dsu and dinc, the node, mvt, rvdot.
template <class T>
SGP4_ALWAYS_INLINE void short_period_periodics(const ShortPeriodTerms<T>& p, const T& nodep, const T& nm,
                                               double cosip, double sinip, double con41, double x1mth2,
                                               double x7thm1, double xke, T& mrt, T& dsu, T& xnode, T& dinc,
                                               T& mvt, T& rvdot) {
  mrt = p.rl * (1.0 - 1.5 * p.temp2 * p.betal * con41) + 0.5 * p.temp1 * x1mth2 * p.cos2u;
  dsu = -0.25 * p.temp2 * x7thm1 * p.sin2u;  // su = atan2(sinu, cosu) + dsu
  xnode = nodep + 1.5 * p.temp2 * cosip * p.sin2u;
  dinc = 1.5 * p.temp2 * cosip * sinip * p.cos2u;  // xinc = xincp + dinc
  mvt = p.rdotl - nm * p.temp1 * x1mth2 * p.sin2u / xke;
  rvdot = p.rvdotl + nm * p.temp1 * (x1mth2 * p.cos2u + 1.5 * con41) / xke;
}
// The orientation vectors, then r (km) and v (km/s).
template <class T>
SGP4_ALWAYS_INLINE void short_period_state(const T& mrt, const T& mvt, const T& rvdot, const T& sinsu,
                                           const T& cossu, const T& sini, const T& cosi, const T& snod,
                                           const T& cnod, double vkmpersec, T* r, T* v) {
  const T xmx = -snod * cosi, xmy = cnod * cosi;
  const T ux = xmx * sinsu + cnod * cossu;
  const T uy = xmy * sinsu + snod * cossu;
  const T uz = sini * sinsu;
  const T vx = xmx * cossu - cnod * sinsu;
  const T vy = xmy * cossu - snod * sinsu;
  const T vz = sini * cossu;
  r[0] = mrt * ux * wgs72::radius;
  r[1] = mrt * uy * wgs72::radius;
  r[2] = mrt * uz * wgs72::radius;
  v[0] = (mvt * ux + rvdot * vx) * vkmpersec;
  v[1] = (mvt * uy + rvdot * vy) * vkmpersec;
  v[2] = (mvt * uz + rvdot * vz) * vkmpersec;
}

void short_period(const Record& rec, const Phase& ph, KernelOut& out) {
  const double xke = rec.xke;
  const double vkmpersec = wgs72::radius * xke / 60.0;
  const double am = ph.am, axnl = ph.axnl, aynl = ph.aynl, sineo1 = ph.sineo1, coseo1 = ph.coseo1;
  const double cosip = ph.cosip, sinip = ph.sinip;
  double con41 = ph.con41, x1mth2 = ph.x1mth2, x7thm1 = ph.x7thm1;

  // Short-period preliminary quantities.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (pl < 0.0) {
    out.error = 4;
    return;
  }
  ShortPeriodTerms<double> p;
  short_period_terms(am, pl, ecose, esine, axnl, aynl, sineo1, coseo1, std::sqrt(am), std::sqrt(pl),
                     std::sqrt(1.0 - el2), p);
  const double sinu = p.sinu, cosu = p.cosu;

  // Short-period periodics.
  if (rec.deep) {
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }
  double mrt, dsu, xnode, dinc, mvt, rvdot;
  short_period_periodics(p, ph.nodep, ph.nm, cosip, sinip, con41, x1mth2, x7thm1, xke, mrt, dsu, xnode, dinc, mvt,
                         rvdot);

  // Orientation vectors.
  // The sines and cosines of su and xinc: those of the angles they correct, (sinu, cosu) normalised and (sinip,
  // cosip) = those of xincp, turned by the small corrections (libm's of the angles where one is not small).
  double sinsu, cossu, sini, cosi;
  if (std::abs(dsu) <= detail::small_turn_max && std::abs(dinc) <= detail::small_turn_max) {
    const double ru = std::sqrt(sinu * sinu + cosu * cosu);
    sinsu = sinu / ru;
    cossu = cosu / ru;
    detail::turn_by_small_angle(sinsu, cossu, dsu);
    sini = sinip;
    cosi = cosip;
    detail::turn_by_small_angle(sini, cosi, dinc);
  } else {
    const double su = std::atan2(sinu, cosu) + dsu, xinc = ph.xincp + dinc;
    sinsu = std::sin(su);
    cossu = std::cos(su);
    sini = std::sin(xinc);
    cosi = std::cos(xinc);
  }
  double snod, cnod;
  detail::sincos_by_table(xnode, snod, cnod);
  short_period_state(mrt, mvt, rvdot, sinsu, cossu, sini, cosi, snod, cnod, vkmpersec, out.r, out.v);
  if (mrt < 1.0) out.error = 6;  // decayed: the state is still returned [2]
}

constexpr std::size_t propagate_batch = 16;

/// propagate(rec, t[i]) into out[i], i < n <= propagate_batch.
void propagate_many(const Record& rec, const double* t, std::size_t n, KernelOut* out) {
  Phase ph[propagate_batch];
  bool going[propagate_batch];
  for (std::size_t i = 0; i < n; ++i) going[i] = secular_and_long_period(rec, t[i], ph[i], out[i]);
  for (int ktr = 1; ktr <= 10; ++ktr) {  // the loop `for (ktr = 1; |tem5| >= 1e-12 && ktr <= 10; ++ktr)` of each
    bool any = false;
    for (std::size_t i = 0; i < n; ++i)
      if (going[i] && std::abs(ph[i].tem5) >= 1.0e-12) {
        kepler_step(ph[i]);
        any = true;
      }
    if (!any) break;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (going[i]) short_period(rec, ph[i], out[i]);
}

KernelOut propagate(const Record& rec, double t) {
  KernelOut out;
  propagate_many(rec, &t, 1, &out);
  return out;
}

// ---- the near-Earth kernel in SIMD lanes ---------------------------------------------------------------------------
// propagate_many's three phases for W instants at once, one per lane of a vector (AVX2 + FMA: 4, AVX-512F: 8),
// each lane doing the scalar statements above operation for operation (this file's -ffp-contract=off keeps
// every product and sum separate; fmod_exact's one fma is an fma in both), so the same bits. Its domain is the
// common path: a near-Earth orbit (not deep space), every lane's Newton steps and corrections small enough to be
// turned (small_rotation.hpp), its angles within the sine table, and no error code but 6. If a lane leaves it,
// lanes_propagate returns false before writing anything and the instants are propagated one by one instead.
#if defined(__GNUC__) && defined(__x86_64__)
#define SUNSIM_SGP4_LANES 1
#define SUNSIM_SGP4_INLINE inline __attribute__((always_inline))

// sincos_by_table's values (libm's at k / 64), made before main (lanes_propagate runs only after the lanes'
// flags below, which are initialised after it, are set)
const detail::SinCosTable lanes_table;

template <int W>
struct Lanes : LaneOps<W> {  // lanes/vectors.hpp: all, any, abs, sqrt
  using typename LaneOps<W>::V;
  using typename LaneOps<W>::M;
  using LaneOps<W>::all;
  using LaneOps<W>::abs;
  // fmod_exact(x, two_pi); false where a lane is outside its fast path (a large quotient, inf, NaN).
  static SUNSIM_SGP4_INLINE bool fmod_2pi(const V& x, V& out) {
    V ax;
    abs(x, ax);
    if (!all(ax < two_pi * 0x1p40)) return false;
    const V q = ax / two_pi;
    // std::trunc(q) for 0 <= q < 2^40, exactly: q rounded to an integer by adding 2^52, then one less where
    // that rounded up
    V k = (q + 0x1p52) - 0x1p52, r;
    k = k > q ? k - 1.0 : k;
    const V mk = -k;
    for (int l = 0; l < W; ++l) r[l] = std::fma(mk[l], two_pi, ax[l]);
    r = r < 0.0 ? r + two_pi : (r >= two_pi ? r - two_pi : r);
    M rb, xb;
    std::memcpy(&rb, &r, sizeof rb);
    std::memcpy(&xb, &x, sizeof xb);
    rb = (rb & static_cast<long long>(0x7fffffffffffffffULL)) | (xb & static_cast<long long>(0x8000000000000000ULL));
    std::memcpy(&out, &rb, sizeof out);  // std::copysign(r, x)
    return true;
  }
  // sincos_by_table(x); false where a lane is beyond the table (or NaN).
  static SUNSIM_SGP4_INLINE bool sincos(const V& x, V& s, V& c) {
    V ax;
    abs(x, ax);
    if (!all(ax <= detail::sincos_table_max)) return false;
    const detail::SinCosTable& t = lanes_table;
    V sk, ck, kd;
    for (int l = 0; l < W; ++l) {
      const int k = static_cast<int>(ax[l] * 64.0 + 0.5);
      sk[l] = t.s[k];
      ck[l] = t.c[k];
      kd[l] = k / 64.0;
    }
    detail::turn_by_small_angle(sk, ck, V(ax - kd));
    M xb;
    std::memcpy(&xb, &x, sizeof xb);
    s = xb < 0 ? -sk : sk;  // std::signbit(x) ? -sk : sk
    c = ck;
    return true;
  }
};

template <int W>
SUNSIM_SGP4_INLINE bool lanes_propagate(const Record& rec, const double* t_in, KernelOut* out) {
  using L = Lanes<W>;
  using V = typename L::V;
  using M = typename L::M;
  constexpr double small = detail::small_turn_max;
  if (rec.deep || !(rec.no > 0.0)) return false;  // deep space; error 2 (m.nm <= 0)
  const double xke = rec.xke;
  V t;
  L::load(t_in, t);
  const V zero = {};  // +0 in every lane: zero + c is the constant c in every lane

  // secular_and_long_period
  const V xmdf = rec.mo + rec.mdot * t;
  const V argpdf = rec.argpo + rec.argpdot * t;
  const V nodedf = rec.nodeo + rec.nodedot * t;
  const V t2 = t * t;
  V em = zero + rec.ecco, argpm = argpdf, mm = xmdf, nodem = nodedf + rec.nodecf * t2;
  V tempa = 1.0 - rec.cc1 * t;
  V tempe = rec.bstar * rec.cc4 * t;
  V templ = rec.t2cof * t2;
  if (!rec.isimp) {
    const V delomg = rec.omgcof * t;
    V xr, sin_mm, cos_mm;
    if (!L::fmod_2pi(xmdf, xr) || !L::sincos(xr, sin_mm, cos_mm)) return false;
    const V delmtemp = 1.0 + rec.eta * cos_mm;
    const V delm = rec.xmcof * (delmtemp * delmtemp * delmtemp - rec.delmo);
    const V temp = delomg + delm;
    mm = xmdf + temp;
    argpm = argpdf - temp;
    const V t3 = t2 * t, t4 = t3 * t;
    tempa = tempa - rec.d2 * t2 - rec.d3 * t3 - rec.d4 * t4;
    V at;
    L::abs(temp, at);
    if (!L::all(at <= small)) return false;
    detail::turn_by_small_angle(sin_mm, cos_mm, temp);
    tempe = tempe + rec.bstar * rec.cc5 * (sin_mm - rec.sinmao);
    templ = templ + rec.t3cof * t3 + t4 * (rec.t4cof + t * rec.t5cof);
  }
  const V am = rec.no_pow_x2o3 * tempa * tempa;
  V sqrt_am;
  L::sqrt(am, sqrt_am);
  const V nm = xke / (am * sqrt_am);
  em = em - tempe;
  if (L::any((em >= 1.0) | (em < -0.001) | (am < 0.95))) return false;  // error 1
  em = em < 1.0e-6 ? zero + 1.0e-6 : em;
  mm = mm + rec.no * templ;
  V xlm = mm + argpm + nodem;
  if (!L::fmod_2pi(nodem, nodem) || !L::fmod_2pi(argpm, argpm) || !L::fmod_2pi(xlm, xlm)) return false;
  if (!L::fmod_2pi(xlm - argpm - nodem, mm)) return false;
  const V ep = em, argpp = argpm, nodep = nodem, mp = mm;
  const double sinip = rec.sin_inclo, cosip = rec.cos_inclo;
  V sin_argpp, cos_argpp;
  if (!L::sincos(argpp, sin_argpp, cos_argpp)) return false;
  const V axnl = ep * cos_argpp;
  const V temp0 = 1.0 / (am * (1.0 - ep * ep));
  const V aynl = ep * sin_argpp + temp0 * rec.aycof;
  const V xl = mp + argpp + nodep + temp0 * rec.xlcof * axnl;
  V u;
  if (!L::fmod_2pi(xl - nodep, u)) return false;

  // Kepler's equation: each lane's Newton steps while its own |tem5| >= 1e-12, at most 10
  V eo1 = u, tem5 = zero + 9999.9, sineo1 = zero, coseo1 = zero, sin_eo1, cos_eo1;
  if (!L::sincos(u, sin_eo1, cos_eo1)) return false;
  for (int ktr = 1; ktr <= 10; ++ktr) {
    V at5;
    L::abs(tem5, at5);
    const M going = at5 >= 1.0e-12;
    if (!L::any(going)) break;
    V d = 1.0 - cos_eo1 * axnl - sin_eo1 * aynl;
    d = (u - aynl * cos_eo1 + axnl * sin_eo1 - eo1) / d;
    V ad;
    L::abs(d, ad);
    d = ad >= 0.95 ? (d > 0.0 ? zero + 0.95 : zero - 0.95) : d;
    L::abs(d, ad);
    if (L::any(going & ~(ad <= small))) return false;  // libm's sine and cosine of the new eo1
    V s1 = sin_eo1, c1 = cos_eo1;
    detail::turn_by_small_angle(s1, c1, d);
    sineo1 = going ? sin_eo1 : sineo1;
    coseo1 = going ? cos_eo1 : coseo1;
    tem5 = going ? d : tem5;
    eo1 = going ? eo1 + d : eo1;
    sin_eo1 = going ? s1 : sin_eo1;
    cos_eo1 = going ? c1 : cos_eo1;
  }

  // short_period
  const double vkmpersec = wgs72::radius * xke / 60.0;
  const V ecose = axnl * coseo1 + aynl * sineo1;
  const V esine = axnl * sineo1 - aynl * coseo1;
  const V el2 = axnl * axnl + aynl * aynl;
  const V pl = am * (1.0 - el2);
  if (L::any(pl < 0.0)) return false;  // error 4
  V sqrt_pl, betal;
  L::sqrt(pl, sqrt_pl);
  L::sqrt(1.0 - el2, betal);
  ShortPeriodTerms<V> p;
  short_period_terms(am, pl, ecose, esine, axnl, aynl, sineo1, coseo1, sqrt_am, sqrt_pl, betal, p);
  const V sinu = p.sinu, cosu = p.cosu;
  V mrt, dsu, xnode, dinc, mvt, rvdot;
  short_period_periodics(p, nodep, nm, cosip, sinip, rec.con41, rec.x1mth2, rec.x7thm1, xke, mrt, dsu, xnode, dinc,
                         mvt, rvdot);
  V adsu, adinc;
  L::abs(dsu, adsu);
  L::abs(dinc, adinc);
  if (!L::all((adsu <= small) & (adinc <= small))) return false;  // atan2 and libm's sines
  V ru;
  L::sqrt(sinu * sinu + cosu * cosu, ru);
  V sinsu = sinu / ru, cossu = cosu / ru;
  detail::turn_by_small_angle(sinsu, cossu, dsu);
  V sini = zero + sinip, cosi = zero + cosip;
  detail::turn_by_small_angle(sini, cosi, dinc);
  V snod, cnod;
  if (!L::sincos(xnode, snod, cnod)) return false;
  V r[3], v[3];
  short_period_state(mrt, mvt, rvdot, sinsu, cossu, sini, cosi, snod, cnod, vkmpersec, r, v);
  for (int l = 0; l < W; ++l) {
    KernelOut& o = out[l];
    for (int k = 0; k < 3; ++k) {
      o.r[k] = r[k][l];
      o.v[k] = v[k][l];
    }
    o.error = mrt[l] < 1.0 ? 6 : 0;  // decayed: the state is still returned [2]
  }
  return true;
}

__attribute__((target("avx2,fma"))) bool lanes_propagate4(const Record& rec, const double* t, KernelOut* out) {
  return lanes_propagate<4>(rec, t, out);
}
__attribute__((target("avx512f"))) bool lanes_propagate8(const Record& rec, const double* t, KernelOut* out) {
  return lanes_propagate<8>(rec, t, out);
}
// Read once at start-up (a call before these initialisers run takes the scalar kernel: the same bits).
const bool sgp4_lanes4_ok = cpu_runs_lanes(4);  // lanes/vectors.hpp
const bool sgp4_lanes8_ok = cpu_runs_lanes(8);
const int sgp4_lanes = cpu_lanes();
#else
#define SUNSIM_SGP4_LANES 0
#endif

// ---- initl and sgp4init [2] ---------------------------------------------------------------------------------------
std::shared_ptr<const Record> sgp4init(const Tle& tle) {
  auto rec = std::make_shared<Record>();
  Record& r = *rec;
  r.xke = xke();
  r.bstar = tle.bstar;
  r.ecco = tle.eccentricity;
  r.argpo = tle.arg_perigee;
  r.inclo = tle.inclination;
  r.mo = tle.mean_anomaly;
  r.nodeo = tle.raan;
  const double no_kozai = tle.mean_motion;
  // Days since 1949 Dec 31 00:00 UT, the reference's epoch argument.
  // The reference forms it from the single-double JD (resolution 4.7e-10 day), and the verification set
  // depends on that at the 1e-6 km level in its most eccentric deep-space case (23333): do the same.
  const double epoch = (tle.epoch_utc.day + tle.epoch_utc.frac) - 2433281.5;

  constexpr double temp4 = 1.5e-12;
  const double ss = 78.0 / wgs72::radius + 1.0;
  const double qzms2ttemp = (120.0 - 78.0) / wgs72::radius;
  const double qzms2t = qzms2ttemp * qzms2ttemp * qzms2ttemp * qzms2ttemp;

  // initl: un-Kozai the mean motion (Brouwer's), and the auxiliary quantities.
  const double eccsq = r.ecco * r.ecco;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  const double cosio = std::cos(r.inclo);
  const double cosio2 = cosio * cosio;
  const double ak = std::pow(r.xke / no_kozai, x2o3);
  const double d1 = 0.75 * wgs72::j2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  r.no = no_kozai / (1.0 + del);
  const double ao = std::pow(r.xke / r.no, x2o3);
  const double sinio = std::sin(r.inclo);
  r.no_pow_x2o3 = ao;
  r.sin_inclo = sinio;
  r.cos_inclo = std::cos(r.inclo);
  const double po = ao * omeosq;
  const double con42 = 1.0 - 5.0 * cosio2;
  r.con41 = -con42 - cosio2 - cosio2;
  const double posq = po * po;
  const double rp = ao * (1.0 - r.ecco);
  r.gsto = gstime(epoch + 2433281.5);  // opsmode 'i'

  // sgp4init proper.
  r.isimp = rp < (220.0 / wgs72::radius + 1.0);
  double sfour = ss, qzms24 = qzms2t;
  const double perige = (rp - 1.0) * wgs72::radius;
  if (perige < 156.0) {  // perigee below 156 km: adjust s and q0 - s [1]
    sfour = perige - 78.0;
    if (perige < 98.0) sfour = 20.0;
    const double qzms24temp = (120.0 - sfour) / wgs72::radius;
    qzms24 = qzms24temp * qzms24temp * qzms24temp * qzms24temp;
    sfour = sfour / wgs72::radius + 1.0;
  }
  const double pinvsq = 1.0 / posq;
  const double tsi = 1.0 / (ao - sfour);
  r.eta = ao * r.ecco * tsi;
  const double etasq = r.eta * r.eta;
  const double eeta = r.ecco * r.eta;
  const double psisq = std::abs(1.0 - etasq);
  const double coef = qzms24 * tsi * tsi * tsi * tsi;
  const double coef1 = coef / std::pow(psisq, 3.5);
  const double cc2 = coef1 * r.no *
                     (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * wgs72::j2 * tsi / psisq * r.con41 * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  r.cc1 = r.bstar * cc2;
  double cc3 = 0.0;
  if (r.ecco > 1.0e-4) cc3 = -2.0 * coef * tsi * wgs72::j3oj2 * r.no * sinio / r.ecco;
  r.x1mth2 = 1.0 - cosio2;
  r.cc4 = 2.0 * r.no * coef1 * ao * omeosq *
          (r.eta * (2.0 + 0.5 * etasq) + r.ecco * (0.5 + 2.0 * etasq) -
           wgs72::j2 * tsi / (ao * psisq) *
               (-3.0 * r.con41 * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
                0.75 * r.x1mth2 * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * r.argpo)));
  r.cc5 = 2.0 * coef1 * ao * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
  const double cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * wgs72::j2 * pinvsq * r.no;
  const double temp2 = 0.5 * temp1 * wgs72::j2 * pinvsq;
  const double temp3 = -0.46875 * wgs72::j4 * pinvsq * pinvsq * r.no;
  r.mdot = r.no + 0.5 * temp1 * rteosq * r.con41 + 0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  r.argpdot = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
              temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio;
  r.nodedot = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio;
  r.omgcof = r.bstar * cc3 * std::cos(r.argpo);
  r.xmcof = 0.0;
  if (r.ecco > 1.0e-4) r.xmcof = -x2o3 * coef * r.bstar / eeta;
  r.nodecf = 3.5 * omeosq * xhdot1 * r.cc1;
  r.t2cof = 1.5 * r.cc1;
  const double den = std::abs(cosio + 1.0) > 1.5e-12 ? 1.0 + cosio : temp4;
  r.xlcof = -0.25 * wgs72::j3oj2 * sinio * (3.0 + 5.0 * cosio) / den;
  r.aycof = -0.5 * wgs72::j3oj2 * sinio;
  const double delmotemp = 1.0 + r.eta * std::cos(r.mo);
  r.delmo = delmotemp * delmotemp * delmotemp;
  r.sinmao = std::sin(r.mo);
  r.x7thm1 = 7.0 * cosio2 - 1.0;

  if (two_pi / r.no >= 225.0) {  // deep space: period of 225 min or more
    r.deep = true;
    r.isimp = true;
    const double tc = 0.0;
    const Dscom d = dscom(epoch, r.ecco, r.argpo, tc, r.inclo, r.nodeo, r.no, r);
    // (dpper with init = 'y' has no effect on the elements [2]; nothing to call.)
    dsinit(d, tc, eccsq, r);
  }

  if (!r.isimp) {
    const double cc1sq = r.cc1 * r.cc1;
    r.d2 = 4.0 * ao * tsi * cc1sq;
    const double temp = r.d2 * tsi * r.cc1 / 3.0;
    r.d3 = (17.0 * ao + sfour) * temp;
    r.d4 = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * r.cc1;
    r.t3cof = r.d2 + 2.0 * cc1sq;
    r.t4cof = 0.25 * (3.0 * r.d3 + r.cc1 * (12.0 * r.d2 + 10.0 * cc1sq));
    r.t5cof = 0.2 * (3.0 * r.d4 + 12.0 * r.cc1 * r.d3 + 6.0 * r.d2 * r.d2 + 15.0 * cc1sq * (2.0 * r.d2 + cc1sq));
  }
  return rec;
}

}  // namespace

const char* sgp4_error_message(int code) {
  switch (code) {
    case 0: return "ok";
    case 1: return "mean eccentricity outside [-0.001, 1) or mean semi-major axis below 0.95 Earth radii";
    case 2: return "mean motion is zero or negative";
    case 3: return "perturbed eccentricity outside [0, 1]";
    case 4: return "semi-latus rectum is negative";
    case 5: return "epoch elements are sub-orbital";
    case 6: return "satellite has decayed (radius below 1 Earth radius)";
    default: return "unknown SGP4 error code";
  }
}

Sgp4::Sgp4(const Tle& tle) : tle_(tle) {
  for (double x : {tle.bstar, tle.inclination, tle.raan, tle.eccentricity, tle.arg_perigee, tle.mean_anomaly,
                   tle.mean_motion, tle.epoch_utc.day, tle.epoch_utc.frac}) {
    if (!std::isfinite(x)) throw ConfigError("Sgp4: the TLE of catalogue number " + std::to_string(tle.catalog_number) +
                                             " has a non-finite element");
  }
  if (!(tle.mean_motion > 0.0))
    throw ConfigError("Sgp4: mean_motion " + std::to_string(tle.mean_motion) + " rad/min is not > 0");
  if (!(tle.eccentricity >= 0.0 && tle.eccentricity < 1.0))
    throw ConfigError("Sgp4: eccentricity " + std::to_string(tle.eccentricity) + " is outside [0, 1)");
  rec_ = sgp4init(tle);
  init_error_ = propagate(*rec_, 0.0).error;  // sgp4init ends with sgp4 at t = 0 [2]
}

bool Sgp4::deep_space() const { return rec_->deep; }

Sgp4State Sgp4::at_minutes(double tsince_min) const {
  Sgp4State s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (init_error_ != 0 && init_error_ != 6) {
    s.error = init_error_;
    s.r_i = s.v_i = Vec3::Constant(nan);
    return s;
  }
  const KernelOut k = propagate(*rec_, tsince_min);
  s.error = k.error;
  s.r_i = Vec3(k.r[0], k.r[1], k.r[2]) * units::km;
  s.v_i = Vec3(k.v[0], k.v[1], k.v[2]) * units::km;
  return s;
}

void Sgp4::at_many_minutes(const double* tsince_min, std::size_t n, Sgp4State* out) const {
  at_many_minutes(tsince_min, n, out, -1);
}

int Sgp4::lanes_chosen() {
#if SUNSIM_SGP4_LANES
  return sgp4_lanes;
#else
  return 0;
#endif
}

std::size_t Sgp4::at_many_minutes(const double* tsince_min, std::size_t n, Sgp4State* out, int lanes) const {
  if (lanes == -1) lanes = lanes_chosen();
  if (lanes != 0 && lanes != 4 && lanes != 8)
    throw ConfigError("sgp4: lanes " + std::to_string(lanes) + " is not allowed; allowed: -1 (automatic), 0, 4, 8");
#if SUNSIM_SGP4_LANES
  const bool ok4 = sgp4_lanes4_ok, ok8 = sgp4_lanes8_ok;
#else
  const bool ok4 = false, ok8 = false;
#endif
  if ((lanes == 4 && !ok4) || (lanes == 8 && !ok8))
    throw ConfigError("sgp4: lanes " + std::to_string(lanes) + " forced on a CPU without " +
                      (lanes == 8 ? "AVX-512F" : "AVX2 and FMA") + "; allowed here: -1, 0" + (ok4 ? ", 4" : "") +
                      (ok8 ? ", 8" : ""));
  std::size_t in_lanes = 0;
  if (init_error_ != 0 && init_error_ != 6) {
    for (std::size_t i = 0; i < n; ++i) out[i] = at_minutes(tsince_min[i]);
    return in_lanes;
  }
  KernelOut k[propagate_batch];
  for (std::size_t i0 = 0; i0 < n; i0 += propagate_batch) {
    const std::size_t m = std::min(propagate_batch, n - i0);
#if SUNSIM_SGP4_LANES
    if (m == propagate_batch && lanes != 0) {  // the group's lanes of `lanes` instants, each alone where it fails
      bool all_in_lanes = true;
      for (std::size_t j = 0; j < m; j += static_cast<std::size_t>(lanes)) {
        const bool in = lanes == 8 ? lanes_propagate8(*rec_, tsince_min + i0 + j, k + j)
                                   : lanes_propagate4(*rec_, tsince_min + i0 + j, k + j);
        if (!in) propagate_many(*rec_, tsince_min + i0 + j, static_cast<std::size_t>(lanes), k + j);
        all_in_lanes = all_in_lanes && in;
      }
      in_lanes += all_in_lanes;
    } else
#endif
    {
      propagate_many(*rec_, tsince_min + i0, m, k);
    }
    for (std::size_t i = 0; i < m; ++i) {
      Sgp4State& s = out[i0 + i];
      s.error = k[i].error;
      s.r_i = Vec3(k[i].r[0], k[i].r[1], k[i].r[2]) * units::km;
      s.v_i = Vec3(k[i].v[0], k[i].v[1], k[i].v[2]) * units::km;
    }
  }
  return in_lanes;
}

}  // namespace adcs

// ---- fit_tle ------------------------------------------------------------------------------------------------------
namespace adcs {
namespace {

constexpr double mu_wgs72 = wgs72::mu * 1e9;  // m^3/s^2

// The fitted parameters: non-singular for e -> 0 (the mean longitude and the eccentricity vector in the node
// frame); the node is singular for i -> 0, which the minimum-norm solve below tolerates.
// [0] n rad/min (the TLE's Kozai mean motion), [1] e cos(argp), [2] e sin(argp), [3] i rad, [4] node rad,
// [5] M + argp rad.
using FitParams = std::array<double, 6>;

double wrap_2pi(double x) {
  x = fmod_exact(x, two_pi);
  if (x < 0.0) x += two_pi;
  return x >= two_pi ? 0.0 : x;
}

// The parameters into a TLE (inclination folded into [0, pi] with R3(node) R1(-i) R3(w) = R3(node + pi) R1(i)
// R3(w + pi)). False if they leave the elliptic domain.
bool set_elements(const FitParams& p, Tle& t) {
  double ex = p[1], ey = p[2], i = fmod_exact(p[3], two_pi), node = p[4], lam = p[5];
  if (i < 0.0) i += two_pi;
  if (i > pi) {  // i in (pi, 2 pi) is -(2 pi - i)
    i = two_pi - i;
    node += pi;
    ex = -ex;
    ey = -ey;
    lam += pi;
  }
  const double e = std::hypot(ex, ey);
  if (!(p[0] > 0.0) || !(e < 1.0) || !std::isfinite(e + i + node + lam)) return false;
  const double argp = e > 0.0 ? std::atan2(ey, ex) : 0.0;
  t.mean_motion = p[0];
  t.eccentricity = e;
  t.inclination = i;
  t.raan = wrap_2pi(node);
  t.arg_perigee = wrap_2pi(argp);
  t.mean_anomaly = wrap_2pi(lam - argp);
  return true;
}

// The SGP4 state at t = 0 as a 6-vector (m, m/s); false on an SGP4 error.
bool state_at_epoch(const Tle& t, Eigen::Matrix<double, 6, 1>& x) {
  const Sgp4 sat(t);
  const Sgp4State s = sat.at_minutes(0.0);
  if (s.error != 0) return false;
  x << s.r_i, s.v_i;
  return true;
}

std::string g17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

Tle fit_tle(const Vec3& r_i, const Vec3& v_i, const JulianDate& epoch_utc, double bstar, int catalog_number,
            const std::string& name, const std::string& intl_designator, char classification) {
  if (!r_i.allFinite() || !v_i.allFinite()) throw ConfigError("fit_tle: r_i and v_i must be finite");
  if (!std::isfinite(bstar)) throw ConfigError("fit_tle: bstar must be finite");
  if (catalog_number < 0 || catalog_number > 99999)
    throw ConfigError("fit_tle: catalog_number " + std::to_string(catalog_number) + " is outside 0 .. 99999");
  if (!std::isfinite(epoch_utc.day + epoch_utc.frac)) throw ConfigError("fit_tle: epoch_utc must be finite");

  Tle t;
  t.name = name;
  t.catalog_number = catalog_number;
  t.classification = classification;
  t.intl_designator = intl_designator;
  t.bstar = bstar;
  t.element_number = 999;

  // The epoch on the format's grid of 1e-8 day, and the target carried to it along the two-body orbit.
  const UtcCalendar cal = jd_to_utc(epoch_utc);
  int year = cal.year;
  double jan1 = utc_to_jd(UtcCalendar{year, 1, 1, 0, 0, 0.0}).day;
  long long ticks = std::llround(((epoch_utc.day - jan1) + epoch_utc.frac) * 1e8);
  long long iday = ticks / 100000000LL;  // 0-based day of year
  const long long frac_ticks = ticks % 100000000LL;
  const int days = is_leap_year(year) ? 366 : 365;
  if (iday >= days) {
    iday -= days;
    ++year;
    jan1 = utc_to_jd(UtcCalendar{year, 1, 1, 0, 0, 0.0}).day;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%lld.%08lld", iday + 1, frac_ticks);
  t.epoch_year = year;
  t.epoch_day = std::strtod(text, nullptr);  // the value parse_tle reads back from the text
  t.epoch_utc.day = jan1 + static_cast<double>(iday);
  t.epoch_utc.frac = static_cast<double>(frac_ticks) / 1e8;
  const double dt = ((t.epoch_utc.day - epoch_utc.day) + (t.epoch_utc.frac - epoch_utc.frac)) * units::seconds_per_day;
  // Two-body plus J2 acceleration (WGS-72): over 0.432 ms the carry's error is below 1e-9 m and 1e-8 m/s
  // (the J2 term alone moves the velocity by up to 7e-6 m/s there, more than the fit's tolerance).
  const double rn = r_i.norm(), zr2 = (r_i.z() / rn) * (r_i.z() / rn);
  const double k2 = 1.5 * wgs72::j2 * (wgs72::radius * 1e3 / rn) * (wgs72::radius * 1e3 / rn);
  const Vec3 a_i = -mu_wgs72 / (rn * rn * rn) *
                   Vec3(r_i.x() * (1.0 + k2 * (1.0 - 5.0 * zr2)), r_i.y() * (1.0 + k2 * (1.0 - 5.0 * zr2)),
                        r_i.z() * (1.0 + k2 * (3.0 - 5.0 * zr2)));
  Eigen::Matrix<double, 6, 1> target;
  target << r_i + v_i * dt + 0.5 * a_i * dt * dt, v_i + a_i * dt;

  // Start: the osculating elements [3, Alg. 9] with the WGS-72 mu.
  const KeplerElements k = kepler_from_rv(target.head<3>(), target.tail<3>(), mu_wgs72);
  const double M0 = mean_from_eccentric(eccentric_from_true(k.anomaly, k.e), k.e);
  FitParams p{std::sqrt(mu_wgs72 / (k.a * k.a * k.a)) * 60.0, k.e * std::cos(k.argp), k.e * std::sin(k.argp), k.i,
              k.raan, M0 + k.argp};
  const double time_scale = 60.0 / p[0];  // s per rad of mean motion: velocity residuals weighted into metres

  Eigen::Matrix<double, 6, 1> x;
  for (int pass = 0; pass < 30; ++pass) {
    if (!set_elements(p, t) || !state_at_epoch(t, x))
      throw NumericalError("fit_tle: the iteration left the elements SGP4 accepts (pass " + std::to_string(pass) + ")");
    const Eigen::Matrix<double, 6, 1> res = target - x;
    if (res.head<3>().norm() < 1e-3 && res.tail<3>().norm() < 1e-6) return t;
    // Newton step with a central-difference Jacobian of the state in the parameters.
    Eigen::Matrix<double, 6, 6> J;
    const FitParams steps{1e-7 * p[0], 1e-7, 1e-7, 1e-7, 1e-7, 1e-7};
    for (std::size_t j = 0; j < 6; ++j) {
      FitParams hi = p, lo = p;
      hi[j] += steps[j];
      lo[j] -= steps[j];
      Tle th = t, tl = t;
      Eigen::Matrix<double, 6, 1> xh, xl;
      if (!set_elements(hi, th) || !set_elements(lo, tl) || !state_at_epoch(th, xh) || !state_at_epoch(tl, xl))
        throw NumericalError("fit_tle: SGP4 failed next to the current elements (pass " + std::to_string(pass) + ")");
      J.col(static_cast<Eigen::Index>(j)) = (xh - xl) / (2.0 * steps[j]);
    }
    Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Ones();
    w.tail<3>().setConstant(time_scale);
    const Eigen::Matrix<double, 6, 1> dp = (w.asDiagonal() * J).completeOrthogonalDecomposition().solve(
        (w.asDiagonal() * res).eval());
    for (std::size_t j = 0; j < 6; ++j) p[j] += dp[static_cast<Eigen::Index>(j)];
  }
  const Eigen::Matrix<double, 6, 1> res = target - x;
  throw NumericalError("fit_tle: no convergence in 30 passes (|dr| = " + g17(res.head<3>().norm()) +
                       " m, |dv| = " + g17(res.tail<3>().norm()) + " m/s)");
}

}  // namespace adcs
