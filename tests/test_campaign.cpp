// test_campaign.cpp — campaigns: the random streams, the dispersions, the statistics and the envelope against
// independent computations, and the `sunsim campaign` command through the real binary.
//
// 1. SplitMix64 quoted from its reference output (Vigna's splitmix64.c, seed 0: e220a8397b1dcdaf, 6e789e6aa1b965f4,
//    06c45d188009454f); uniform01 in [0, 1); normal's mean 0 and variance 1 over 200 000 deviates.
// 2. Dispersions: a uniform rotation has E[D] = 0 and E[D_ij^2] = 1/3 (the Haar measure); directions are unit and
//    centred; random_vector's magnitudes uniform; inertia symmetric, positive definite, physical; choice, truncnormal,
//    scale_uniform and epoch_uniform within their ranges.
// 3. Statistics: percentiles of a shuffled 1..100 (definition 7: P1 = 1.99, P5 = 5.95, P50 = 50.5, P95 = 95.05,
//    P99 = 99.01), mean 50.5, std sqrt(100 * 101 / 12); a Wilson interval against its definition solved by bisection.
// 4. The envelope's bands against sorting: within one histogram bin of the exact order statistic; order-free.
// 5. A case's values do not depend on which cases were drawn before; the environment computed inline equals the
//    one computed ahead, bit for bit.
// 6. CLI: case K alone (--case K --print-config, then `sunsim run`) gives exactly its row; --jobs 1 = --jobs 2;
//    shards + --merge (and `campaign merge DIR`) = the unsharded outputs, byte for byte; outputs.case_csv keeps
//    the CSV `sunsim run` writes for the case's config (every row, or decimated); initial_sun_angle_deg is the
//    run's pointing error at t = 0; a killed run (a journal cut mid-line) and a
//    SIGTERM-ed run resume to the same outputs; failed cases are recorded, not fatal; bad campaign files exit 3
//    naming the key path, before anything runs or is written; --emit-slurm's script.
#include <catch2/catch.hpp>
#include <dirent.h>
#include <sys/stat.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "adcs/attitude.hpp"
#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/dispersion.hpp"
#include "adcs/envelope.hpp"
#include "adcs/error.hpp"
#include "adcs/random.hpp"
#include "adcs/statistics.hpp"
#include "adcs/units.hpp"
#include "cli_util.hpp"
#include "source_dir.hpp"

using namespace adcs;
using namespace testutil;
using nlohmann::json;

namespace {
using testutil::src;
const std::string data_dir = src + "/data";

using testutil::list_dir;

/// A small campaign: the shipped one's dispersions around case4000, `cases` cases of `duration` s, in `dir`.
std::string small_campaign(const std::string& dir, int cases = 8, double duration = 600, const std::string& name = "small") {
  json c = json::parse(slurp(src + "/configs/campaign_acq4000.json"));
  json b = json::parse(slurp(src + "/configs/case4000.json"));
  b["duration_s"] = duration;
  c["base"] = b;
  c["cases"] = cases;
  c["name"] = name;
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << c.dump(1);
  return path;
}

Dispersion make(const std::string& key, DistKind k, std::vector<double> p, int rows = 0, int cols = 0,
                std::vector<double> base = {}) {
  Dispersion d;
  d.key = key;
  d.dist.kind = k;
  d.dist.p = std::move(p);
  d.rows = rows;
  d.cols = cols;
  d.base = std::move(base);
  return d;
}

std::vector<double> numbers(const std::string& json_text) {
  const json j = json::parse(json_text);
  std::vector<double> v;
  if (j.is_number()) v.push_back(j.get<double>());
  for (const auto& x : j) {
    if (x.is_array()) for (const auto& y : x) v.push_back(y.get<double>());
    else if (x.is_number()) v.push_back(x.get<double>());
  }
  return v;
}
}  // namespace

TEST_CASE("SplitMix64 and xoshiro256** streams", "[campaign]") {
  // splitmix64.c from seed 0: x += 0x9e3779b97f4a7c15, then the output function
  std::uint64_t x = 0;
  const std::uint64_t ref[3] = {0xe220a8397b1dcdafULL, 0x6e789e6aa1b965f4ULL, 0x06c45d188009454fULL};
  for (const auto r : ref) {
    x += 0x9e3779b97f4a7c15ULL;
    CHECK(mix64(x) == r);
  }
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 10; ++i) {
    const auto va = a.next();
    CHECK(va == b.next());
    CHECK(va != c.next());
  }
  Rng g(7);
  double sum = 0, sum2 = 0, umin = 1, umax = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = g.uniform01();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    const double z = g.normal();
    sum += z;
    sum2 += z * z;
  }
  CHECK(umin >= 0);
  CHECK(umax < 1);
  CHECK(std::fabs(sum / n) < 0.01);            // 4.5 standard errors (1 / sqrt(n) = 0.0022)
  CHECK(std::fabs(sum2 / n - 1) < 0.015);      // 4.7 standard errors (sqrt(2 / n) = 0.0032)
  // the stream of a key depends on (case seed, key) only
  CHECK(Rng::for_key(5, "a.b").next() == Rng::for_key(5, "a.b").next());
  CHECK(Rng::for_key(5, "a.b").next() != Rng::for_key(5, "a.c").next());
  CHECK(case_seed(1, 0) != case_seed(1, 1));
  CHECK(case_seed(1, 0) != case_seed(2, 0));
}

TEST_CASE("dispersions draw what they promise", "[campaign]") {
  const int n = 20000;
  SECTION("a uniform rotation: E[D] = 0, E[D_ij^2] = 1/3") {
    const Dispersion d = make("attitude", DistKind::random_attitude, {});
    Mat3 mean = Mat3::Zero(), sq = Mat3::Zero();
    for (int i = 0; i < n; ++i) {
      Rng r(static_cast<std::uint64_t>(i));
      const Draw dr = draw(d, r);
      REQUIRE(dr.set.size() == 3);
      CHECK(dr.set[1].key == "attitude.pitch_deg");
      EulerZYX e{units::deg_to_rad(std::stod(dr.set[0].json)), units::deg_to_rad(std::stod(dr.set[1].json)),
                 units::deg_to_rad(std::stod(dr.set[2].json))};
      REQUIRE(std::fabs(std::stod(dr.set[1].json)) <= 90);
      const Mat3 D = dcm_from_euler_zyx(e);
      mean += D / n;
      sq += D.cwiseProduct(D) / n;
    }
    CHECK(mean.cwiseAbs().maxCoeff() < 0.03);  // std of a mean of D_ij: sqrt(1/3 / n) = 0.0041
    CHECK((sq.array() - 1.0 / 3).abs().maxCoeff() < 0.02);
  }
  SECTION("directions and rate vectors") {
    Dispersion d = make("w", DistKind::random_vector, {}, 3);
    d.dist.magnitude = std::make_shared<Distribution>();
    d.dist.magnitude->kind = DistKind::uniform;
    d.dist.magnitude->p = {0, 0.03};
    Vec3 mean = Vec3::Zero();
    double mag = 0, magmax = 0;
    for (int i = 0; i < n; ++i) {
      Rng r(static_cast<std::uint64_t>(i));
      const auto v = numbers(draw(d, r).set.at(0).json);
      REQUIRE(v.size() == 3);
      const Vec3 w(v[0], v[1], v[2]);
      mean += w.normalized() / n;
      mag += w.norm() / n;
      magmax = std::max(magmax, w.norm());
    }
    CHECK(mean.norm() < 0.05);
    CHECK(mag == Approx(0.015).margin(0.0003));
    CHECK(magmax <= 0.03);
  }
  SECTION("inertia: symmetric, positive definite, physical, moments within the factors") {
    const std::vector<double> J0 = {310.0, 1.11, 1.01, 1.11, 360.0, -0.35, 1.01, -0.35, 530.7};
    const Dispersion d = make("spacecraft.inertia_kg_m2", DistKind::inertia, {0.9, 1.1, 1.0}, 3, 3, J0);
    for (int i = 0; i < 2000; ++i) {
      Rng r(static_cast<std::uint64_t>(i));
      const auto v = numbers(draw(d, r).set.at(0).json);
      Mat3 J;
      for (int k = 0; k < 9; ++k) J(k / 3, k % 3) = v[static_cast<std::size_t>(k)];
      REQUIRE(J == J.transpose());
      const Vec3 l = Eigen::SelfAdjointEigenSolver<Mat3>(J).eigenvalues();
      REQUIRE(l[0] > 0);
      REQUIRE(l[2] <= l[0] + l[1]);
      CHECK(J.trace() >= 0.9 * 1200.7 - 1e-9);
      CHECK(J.trace() <= 1.1 * 1200.7 + 1e-9);
    }
  }
  SECTION("choice, truncnormal, scale_uniform, epoch_uniform") {
    Dispersion c = make("integrator.method", DistKind::choice, {});
    c.dist.choices = {"\"rk4\"", "\"cvode_adams\"", "3"};
    std::set<std::string> seen;
    const Dispersion t = make("x", DistKind::truncnormal, {0, 1, -0.5, 2});
    const Dispersion s = make("v", DistKind::scale_uniform, {0.9, 1.1}, 2, 0, {10, -20});
    Dispersion e = make("epoch_utc", DistKind::epoch_uniform, {});
    e.dist.epoch_lo = utc_to_jd(parse_utc("2022-01-01T00:00:00"));
    e.dist.epoch_span = 86400 * 365.0;
    for (int i = 0; i < 3000; ++i) {
      Rng r(static_cast<std::uint64_t>(i));
      seen.insert(draw(c, r).set.at(0).json);
      const double x = std::stod(draw(t, r).set.at(0).json);
      REQUIRE(x >= -0.5);
      REQUIRE(x <= 2);
      const auto v = numbers(draw(s, r).set.at(0).json);
      REQUIRE(v[0] >= 9);
      REQUIRE(v[0] <= 11);
      REQUIRE(v[1] <= -18);
      REQUIRE(v[1] >= -22);
      const std::string ep = draw(e, r).columns.at(0);
      REQUIRE(ep.substr(0, 4) == "2022");
      REQUIRE(ep.substr(ep.size() - 5) == ".000Z");  // whole seconds
    }
    CHECK(seen == std::set<std::string>{"\"rk4\"", "\"cvode_adams\"", "3"});
  }
}

TEST_CASE("statistics against an independent computation", "[campaign]") {
  std::vector<double> v(100);
  std::iota(v.begin(), v.end(), 1.0);
  std::mt19937 shuffle(3);
  std::shuffle(v.begin(), v.end(), shuffle);
  const MetricStats s = metric_stats(v);
  CHECK(s.count == 100);
  CHECK(s.min == 1);
  CHECK(s.max == 100);
  CHECK(s.p1 == Approx(1.99).epsilon(1e-12));
  CHECK(s.p5 == Approx(5.95).epsilon(1e-12));
  CHECK(s.p50 == Approx(50.5).epsilon(1e-12));
  CHECK(s.p95 == Approx(95.05).epsilon(1e-12));
  CHECK(s.p99 == Approx(99.01).epsilon(1e-12));
  CHECK(s.mean == Approx(50.5).epsilon(1e-14));
  CHECK(s.std == Approx(std::sqrt(100.0 * 101 / 12)).epsilon(1e-12));
  // random data: percentiles against sorting and the type-7 formula written out here
  std::mt19937_64 g(11);
  std::vector<double> w(1237);
  for (auto& x : w) x = std::exp(std::normal_distribution<double>(0, 2)(g));  // any data will do
  std::vector<double> sorted = w;
  std::sort(sorted.begin(), sorted.end());
  const MetricStats t = metric_stats(w);
  for (const auto& [p, got] : {std::pair<double, double>{0.01, t.p1}, {0.05, t.p5}, {0.5, t.p50}, {0.95, t.p95},
                               {0.99, t.p99}}) {
    const double h = (sorted.size() - 1) * p;
    const std::size_t lo = static_cast<std::size_t>(h);
    CHECK(got == Approx(sorted[lo] + (h - lo) * (sorted[lo + 1] - sorted[lo])).epsilon(1e-13));
  }
  // Wilson: the bounds are the roots of |k/n - p| = z sqrt(p (1 - p) / n), found here by bisection
  for (const auto& [k, n] : {std::pair<long, long>{0, 10}, {7, 8}, {81, 263}, {1000, 1000}, {995, 1000}}) {
    const Proportion w95 = wilson_interval(k, n);
    const double ph = static_cast<double>(k) / n, z = 1.959963984540054;
    auto f = [&](double p) { return std::fabs(ph - p) - z * std::sqrt(p * (1 - p) / n); };
    auto root = [&](double a, double b) {  // f(a) > 0 >= f(b) or the reverse
      for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        ((f(m) > 0) == (f(a) > 0) ? a : b) = m;
      }
      return 0.5 * (a + b);
    };
    const double lo = k == 0 ? 0.0 : root(0, ph), hi = k == n ? 1.0 : root(1, ph);
    CHECK(w95.lo == Approx(lo).margin(1e-12));
    CHECK(w95.hi == Approx(hi).margin(1e-12));
  }
}

TEST_CASE("the envelope's bands against sorting", "[campaign]") {
  const int bins = 3, cases = 501;
  Envelope env(30, bins), env2(30, bins);
  std::mt19937_64 g(5);
  std::vector<std::vector<double>> all;
  for (int c = 0; c < cases; ++c) {
    std::vector<double> v(static_cast<std::size_t>(env_quantities * bins));
    for (auto& x : v) x = std::pow(10.0, std::uniform_real_distribution<double>(-9, 4)(g));
    all.push_back(v);
    env.add(v);
  }
  for (int c = cases; c-- > 0;) env2.add(all[static_cast<std::size_t>(c)]);
  const double ratio = std::pow(10.0, 1.0 / Envelope::per_decade);
  for (int q = 0; q < env_quantities; ++q)
    for (int b = 0; b < bins; ++b) {
      std::vector<double> col;
      for (const auto& v : all) col.push_back(v[static_cast<std::size_t>(q * bins + b)]);
      std::sort(col.begin(), col.end());
      const EnvelopeBand band = env.band(q, b), band2 = env2.band(q, b);
      CHECK(band.cases == cases);
      CHECK(band.min == col.front());
      CHECK(band.max == col.back());
      CHECK(band.p50 == band2.p50);  // the order of the cases does not matter
      for (const auto& [p, got] : {std::pair<double, double>{0.05, band.p5}, {0.5, band.p50}, {0.95, band.p95}}) {
        const double exact = col[static_cast<std::size_t>(std::ceil(p * cases)) - 1];  // nearest rank
        CHECK(got / exact < ratio);
        CHECK(exact / got < ratio);
      }
    }
}

TEST_CASE("a case's values are a function of (campaign, index) only", "[campaign]") {
  const std::string d = make_temp_dir();
  const Campaign c = load_campaign(small_campaign(d), data_dir);
  const CaseSpec a = case_spec(c, 5);
  for (long i = 0; i < 5; ++i) (void)case_spec(c, i);
  const CaseSpec b = case_spec(c, 5);
  CHECK(a.overrides == b.overrides);
  CHECK(a.columns == b.columns);
  CHECK(case_spec(c, 4).columns != a.columns);
  CHECK(case_columns(c).size() == a.columns.size());
  CHECK_THROWS_AS(case_spec(c, 8), ConfigError);
  // the environment inline (a campaign's workers) and ahead (sunsim run) give the same run, bit for bit
  RunConfig rc = case_config(c, a);
  rc.scenario.duration = 1000;  // more than one EnvironmentStream block (4096 samples)
  const IgrfModel igrf = IgrfModel::load(rc.igrf_coeffs);
  EnvelopeSink s1(rc.scenario.duration, 10), s2(rc.scenario.duration, 10);
  RunOptions ahead, inline_env;
  inline_env.environment_ahead = false;
  const Summary x = run_simulation(rc.scenario, igrf, s1, ahead), y = run_simulation(rc.scenario, igrf, s2, inline_env);
  CHECK(x.t_acq_1deg == y.t_acq_1deg);
  CHECK(x.final_point_err == y.final_point_err);
  CHECK(x.h_rw_norm_end == y.h_rw_norm_end);
  CHECK(s1.values() == s2.values());
}

TEST_CASE("cases run as a group give each the journal line it gets alone", "[campaign][lanes]") {
  const std::string d = make_temp_dir();
  IgrfCache igrf;
  RunOptions opt;
  opt.environment_ahead = false;  // as sunsim campaign runs its cases
  const auto alone_and_grouped = [&](const Campaign& c, const std::vector<long>& group) {
    const std::vector<CaseResult> g = run_case_group(c, group, igrf, opt);
    REQUIRE(g.size() == group.size());
    for (std::size_t j = 0; j < group.size(); ++j) {
      const CaseResult a = run_case(c, group[j], igrf, opt);
      CHECK(g[j].index == group[j]);
      CHECK(journal_line(g[j]) == journal_line(a));
    }
    return g;
  };
  const auto alone_and_paired = [&](const Campaign& c, long i, long j) { return alone_and_grouped(c, {i, j}); };
  SECTION("groups of 2 to 5 in lockstep to the end, through an acquisition at 4000 RPM") {
    const Campaign c = load_campaign(small_campaign(d, 5, 900), data_dir);
    for (const auto& g : std::vector<std::vector<long>>{{0, 3}, {4, 1, 2}, {0, 1, 2, 3}, {4, 3, 2, 1, 0}})
      for (const CaseResult& r : alone_and_grouped(c, g)) {
        CHECK(r.status == "ok");
        CHECK(r.metrics.size() > 10);
      }
  }
  SECTION("a group whose plants cannot all step together steps the others alone in lockstep") {
    json cj = json::parse(slurp(small_campaign(d, 4, 300, "mixed")));
    cj.erase("cases");
    cj["sweep"] = {{"integrator.method", {"rk4", "cvode_adams"}}, {"integrator.rk4_step_s", {0.1, 0.05}}};
    cj["repeat"] = 2;  // cases 0, 1: RK4 at 0.1 s; 2, 3: RK4 at 0.05 s; 4 to 7: CVODE
    std::ofstream(d + "/mixed.json") << cj.dump();
    const Campaign c = load_campaign(d + "/mixed.json", data_dir);
    REQUIRE(c.cases == 8);
    alone_and_paired(c, 0, 2);  // RK4 steps of 0.1 s and of 0.05 s
    alone_and_paired(c, 0, 4);  // RK4 and CVODE
    // 0 and 1 together in lanes, 2 (other steps) and 4 (CVODE) alone, in lockstep
    for (const CaseResult& r : alone_and_grouped(c, {0, 2, 1, 4})) CHECK(r.status == "ok");
  }
  SECTION("one fails in its run, the others go on in lockstep") {
    json cj = json::parse(slurp(small_campaign(d, 4, 300, "fails_in_run")));
    cj.erase("cases");
    cj.erase("dispersions");
    json b = json::parse(slurp(src + "/configs/case4000.json"));
    b["duration_s"] = 300;
    b["integrator"]["max_steps"] = 10;  // CVODE at rtol 1e-14 needs more within the first period: too much work
    b["integrator"]["rtol"] = 1e-14;
    cj["base"] = b;
    cj["sweep"] = {{"integrator.method", {"rk4", "cvode_adams"}}};
    cj["repeat"] = 2;  // 0, 1: RK4 (in lanes together); 2, 3: CVODE, failing
    std::ofstream(d + "/fails_in_run.json") << cj.dump();
    const Campaign c = load_campaign(d + "/fails_in_run.json", data_dir);
    const auto g = alone_and_grouped(c, {2, 0, 3, 1});
    CHECK(g[0].status == "numerical_error");
    CHECK(g[0].message.find("at t = ") != std::string::npos);
    CHECK(g[1].status == "ok");
    CHECK(g[3].status == "ok");
    // handed on as they end: the failures first, each case once
    std::vector<long> order;
    run_case_group(c, {2, 0, 3, 1}, igrf, opt, [&](CaseResult&& r) { order.push_back(r.index); });
    CHECK(order == std::vector<long>{2, 3, 0, 1});
  }
  SECTION("one fails before its first step") {
    json cj = json::parse(slurp(small_campaign(d, 8, 120, "fails")));
    cj["dispersions"] = {{"controller.kp_Nm_rad", "uniform(-1, 1)"}};  // kp <= 0 is refused by the run's gate
    std::ofstream(d + "/fails.json") << cj.dump();
    const Campaign c = load_campaign(d + "/fails.json", data_dir);
    std::vector<long> ok, bad;
    for (long i = 0; i < c.cases; ++i) (run_case(c, i, igrf, opt).status == "ok" ? ok : bad).push_back(i);
    REQUIRE(!ok.empty());
    REQUIRE(!bad.empty());
    const auto p = alone_and_paired(c, bad[0], ok[0]);
    CHECK(p[0].status == "config_error");
    alone_and_paired(c, ok[0], bad[0]);
    if (ok.size() >= 2) alone_and_grouped(c, {ok[0], bad[0], ok[1]});
  }
}

TEST_CASE("campaign CLI: case K alone gives its row, and --jobs does not matter", "[campaign][cli]") {
  const std::string d = make_temp_dir(), cfg = small_campaign(d);
  const CommandResult r1 = run_sunsim("campaign -q --config " + cfg + " --jobs 1 -o " + d + "/j1");
  INFO(r1.err);
  REQUIRE(r1.status == 0);
  CHECK(list_dir(d + "/j1") ==
        std::set<std::string>{"small.cases.csv", "small.campaign.json", "small.envelope.csv", "small.journal"});
  const CommandResult r2 = run_sunsim("campaign -q --config " + cfg + " --jobs 2 -o " + d + "/j2");
  REQUIRE(r2.status == 0);
  CHECK(slurp(d + "/j1/small.cases.csv") == slurp(d + "/j2/small.cases.csv"));
  CHECK(slurp(d + "/j1/small.campaign.json") == slurp(d + "/j2/small.campaign.json"));
  CHECK(slurp(d + "/j1/small.envelope.csv") == slurp(d + "/j2/small.envelope.csv"));

  // the row of case 6
  std::istringstream csv(slurp(d + "/j1/small.cases.csv"));
  std::string header, line, row6;
  std::getline(csv, header);
  while (std::getline(csv, line))
    if (line.rfind("6,", 0) == 0) row6 = line;
  REQUIRE(!row6.empty());
  auto fields = [](const std::string& s) {
    std::vector<std::string> f;
    std::string cur;
    bool q = false;
    for (const char ch : s) {
      if (ch == '"') q = !q;
      else if (ch == ',' && !q) f.push_back(cur), cur.clear();
      else cur += ch;
    }
    f.push_back(cur);
    return f;
  };
  const auto names = fields(header), values = fields(row6);
  REQUIRE(names.size() == values.size());
  const CommandResult pc = run_sunsim("campaign --config " + cfg + " --case 6 --print-config");
  REQUIRE(pc.status == 0);
  std::ofstream(d + "/case6.json") << pc.out;
  const CommandResult run = run_sunsim("run -q --config " + d + "/case6.json -o " + d + "/run6");
  INFO(run.err);
  REQUIRE(run.status == 0);
  const json sum = json::parse(slurp(d + "/run6/small_000006.summary.json"));
  int compared = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    const auto br = n.find('[');
    const std::string key = br == std::string::npos ? n : n.substr(0, br);
    if (!sum.contains(key) || key == "wall_s") continue;
    const json& v = br == std::string::npos ? sum[key] : sum[key][std::stoul(n.substr(br + 1))];
    INFO(n);
    CHECK(std::stod(values[i]) == v.get<double>());  // exactly
    ++compared;
  }
  CHECK(compared > 40);
  // initial_sun_angle_deg is the run's true pointing error at t = 0 (the CSV's first row, point_err_deg)
  const auto angle_col = std::find(names.begin(), names.end(), "initial_sun_angle_deg") - names.begin();
  REQUIRE(static_cast<std::size_t>(angle_col) < names.size());
  std::istringstream run_csv(slurp(d + "/run6/small_000006.csv"));
  std::string run_head, run_row0;
  while (std::getline(run_csv, run_head) && run_head.rfind("#", 0) == 0) {
  }
  std::getline(run_csv, run_row0);
  const auto rh = fields(run_head), r0 = fields(run_row0);
  const auto pe = std::find(rh.begin(), rh.end(), "point_err_deg") - rh.begin();
  REQUIRE(static_cast<std::size_t>(pe) < rh.size());
  REQUIRE(r0.size() == rh.size());
  CHECK(std::stod(r0.at(0)) == 0);
  // the summary uses the Euler angles' quaternion before the run renormalises it, and the CSV prints a rounded
  // value: 1e-9 deg is far below both the angles' spread (0-180 deg) and any physical meaning
  CHECK(std::stod(values[static_cast<std::size_t>(angle_col)]) ==
        Approx(std::stod(r0[static_cast<std::size_t>(pe)])).margin(1e-9));
  // the dispersed values are in the case's config
  const json c6 = json::parse(pc.out);
  const auto yaw = std::find(names.begin(), names.end(), "attitude.yaw_deg") - names.begin();
  CHECK(c6["attitude"]["yaw_deg"].get<double>() == std::stod(values[static_cast<std::size_t>(yaw)]));
}

TEST_CASE("campaign CLI: shards merged = the unsharded run, byte for byte", "[campaign][cli]") {
  const std::string d = make_temp_dir(), cfg = small_campaign(d, 7, 300);
  REQUIRE(run_sunsim("campaign -q --config " + cfg + " -o " + d + "/all").status == 0);
  for (int k = 1; k <= 3; ++k) {
    const CommandResult r = run_sunsim("campaign -q --config " + cfg + " --jobs 1 --shard " + std::to_string(k) +
                                       "/3 -o " + d + "/sh");
    INFO(r.err);
    REQUIRE(r.status == 0);
  }
  CHECK(!file_exists(d + "/sh/small.cases.csv"));  // a shard writes its journal only
  const CommandResult early = run_sunsim("campaign -q --config " + cfg + " --merge -o " + d + "/none");
  CHECK(early.status != 0);
  const CommandResult m = run_sunsim("campaign -q --config " + cfg + " --merge -o " + d + "/sh");
  INFO(m.err);
  REQUIRE(m.status == 0);
  for (const char* f : {"/small.cases.csv", "/small.campaign.json", "/small.envelope.csv"})
    CHECK(slurp(d + "/all" + f) == slurp(d + "/sh" + f));
  // the subcommand form, `sunsim campaign merge DIR --config FILE`, on a copy of the journals: the same bytes
  REQUIRE(::mkdir((d + "/sub").c_str(), 0755) == 0);
  for (int k = 1; k <= 3; ++k) {
    const std::string j = "/small.shard-" + std::to_string(k) + "-of-3.journal";
    std::ofstream(d + "/sub" + j, std::ios::binary) << slurp(d + "/sh" + j);
  }
  const CommandResult bare = run_sunsim("campaign -q merge " + d + "/sub");  // no campaign: a usage error
  CHECK(bare.status == 2);
  CHECK(bare.err.find("--config FILE") != std::string::npos);
  CHECK(!file_exists(d + "/sub/small.cases.csv"));
  const CommandResult other = run_sunsim("campaign -q merge " + d + "/sub --config " + cfg + " -o " + d + "/x");
  CHECK(other.status == 3);  // -o and DIR disagree: refused, nothing written
  CHECK(other.err.find("--output-dir") != std::string::npos);
  CHECK(!file_exists(d + "/x"));
  const CommandResult ms = run_sunsim("campaign -q merge " + d + "/sub --config " + cfg);
  INFO(ms.err);
  REQUIRE(ms.status == 0);
  for (const char* f : {"/small.cases.csv", "/small.campaign.json", "/small.envelope.csv"})
    CHECK(slurp(d + "/all" + f) == slurp(d + "/sub" + f));
  // a missing shard is named
  std::remove((d + "/sh/small.shard-2-of-3.journal").c_str());
  const CommandResult miss = run_sunsim("campaign -q --config " + cfg + " --merge -o " + d + "/sh");
  CHECK(miss.status == 4);
  CHECK(miss.err.find("shard 2 of 3 is missing") != std::string::npos);
}

TEST_CASE("campaign CLI: an interrupted campaign resumes to the same outputs", "[campaign][cli]") {
  const std::string d = make_temp_dir(), cfg = small_campaign(d, 8, 600);
  std::string ref = d + "/ref";
  REQUIRE(run_sunsim("campaign -q --config " + cfg + " -o " + ref).status == 0);
  SECTION("killed: the journal ends mid-line") {
    const std::string j = slurp(d + "/ref/small.journal");
    std::size_t cut = 0;
    for (int lines = 0; lines < 4; ++lines) cut = j.find('\n', cut) + 1;  // header + 3 cases
    REQUIRE(::mkdir((d + "/k").c_str(), 0755) == 0);
    std::ofstream(d + "/k/small.journal") << j.substr(0, cut + 40);      // and 40 bytes of the 4th
    const CommandResult r = run_sunsim("campaign --config " + cfg + " -o " + d + "/k");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("resuming: 3 cases done before, 5 to run") != std::string::npos);
  }
  SECTION("SIGTERM") {
    // a longer run so that the signal lands mid-campaign; if it ends first, the outputs are checked the same way
    const std::string cfg2 = small_campaign(d, 8, 7200, "small");
    ref = d + "/ref2";
    REQUIRE(run_sunsim("campaign -q --config " + cfg2 + " -o " + ref).status == 0);
    REQUIRE(::mkdir((d + "/k").c_str(), 0755) == 0);
    // --preserve-status: sunsim's own status (timeout's 124 would also cover a signal that lands after the
    // outputs are written, when the run ends complete with 0)
    const std::string cmd = "timeout --preserve-status -s TERM 0.5 \"" + std::string(SUNSIM_BINARY) +
                            "\" campaign -q --jobs 1 --config " + cfg2 + " -o " + d + "/k >/dev/null 2>&1";
    const int raw = std::system(cmd.c_str());
    const int st = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    CHECK((st == 143 || st == 0));
    if (st != 0) CHECK(!file_exists(d + "/k/small.cases.csv"));
    REQUIRE(run_sunsim("campaign -q --config " + cfg2 + " -o " + d + "/k").status == 0);
  }
  for (const char* f : {"/small.cases.csv", "/small.campaign.json", "/small.envelope.csv"})
    CHECK(slurp(ref + f) == slurp(d + "/k" + f));
}

TEST_CASE("campaign CLI: outputs.case_csv keeps for each case the CSV of sunsim run on its config", "[campaign][cli]") {
  const std::string d = make_temp_dir();
  json c = json::parse(slurp(small_campaign(d, 3, 120)));
  c["name"] = "kept";
  SECTION("every row") { c["outputs"] = {{"case_csv", true}}; }
  SECTION("decimated") { c["outputs"] = {{"case_csv", true}, {"case_csv_interval_s", 10}}; }
  std::ofstream(d + "/kept.json") << c.dump();
  const CommandResult r = run_sunsim("campaign -q --config " + d + "/kept.json -o " + d + "/o");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(list_dir(d + "/o/kept.cases") ==
        std::set<std::string>{"kept_000000.csv", "kept_000001.csv", "kept_000002.csv"});  // no temporaries left
  const bool every_row = !c["outputs"].contains("case_csv_interval_s");
  for (const int k : {0, 2}) {
    const std::string ks = std::to_string(k);
    const CommandResult pc = run_sunsim("campaign --config " + d + "/kept.json --case " + ks + " --print-config");
    REQUIRE(pc.status == 0);
    const std::string cfg_k = d + "/case" + ks + ".json";
    std::ofstream(cfg_k) << pc.out;
    const std::string run_dir = d + "/run" + ks + (every_row ? "a" : "b");
    const CommandResult run = run_sunsim("run -q --config " + cfg_k + " -o " + run_dir +
                                         (every_row ? "" : " --set output_interval_s=10"));
    INFO(run.err);
    REQUIRE(run.status == 0);
    const std::string kept = slurp(d + "/o/kept.cases/kept_00000" + ks + ".csv");
    const std::string alone = slurp(run_dir + "/kept_00000" + ks + ".csv");
    REQUIRE(!kept.empty());
    if (every_row) {
      CHECK(kept == alone);  // byte for byte
    } else {
      // every 10th sample of the 1-s grid: the same data rows as a run at output_interval_s = 10 (the header
      // comment states the run's interval, so the comment lines may differ)
      auto data_rows = [](const std::string& text) {
        std::vector<std::string> rows;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
          if (line.rfind("#", 0) != 0) rows.push_back(line);
        return rows;
      };
      const auto a = data_rows(kept), b = data_rows(alone);
      CHECK(a.size() == 1 + 120 / 10 + 1);  // header, t = 0, 10, ..., 120
      CHECK(a == b);
    }
  }
}

TEST_CASE("campaign CLI: failed cases are recorded, the campaign goes on", "[campaign][cli]") {
  const std::string d = make_temp_dir();
  json c = json::parse(slurp(small_campaign(d, 6, 60)));
  c["dispersions"] = {{"controller.kp_Nm_rad", "uniform(-1, 1)"}};  // kp <= 0 is refused by the run config's gate
  std::ofstream(d + "/f.json") << c.dump();
  const CommandResult r = run_sunsim("campaign -q --config " + d + "/f.json -o " + d + "/o");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string csv = slurp(d + "/o/small.cases.csv");
  CHECK(csv.find(",config_error,") != std::string::npos);
  CHECK(csv.find("controller.kp_Nm_rad: ") != std::string::npos);  // the message, in its column
  CHECK(csv.find(",ok,") != std::string::npos);
  const json s = json::parse(slurp(d + "/o/small.campaign.json"));
  CHECK(s["status"]["ok"].get<long>() + s["status"]["config_error"].get<long>() == 6);
}

TEST_CASE("campaign CLI: bad campaign files are refused with the key path, nothing written", "[campaign][cli]") {
  const std::string d = make_temp_dir();
  const json good = json::parse(slurp(small_campaign(d, 4, 60)));
  const std::vector<std::pair<json, std::string>> bad = {
      {{{"dispersions", {{"attitude.w_b_bi_rad_s", "lognormal(0, 1)"}}}}, "dispersions.attitude.w_b_bi_rad_s: lognormal"},
      {{{"dispersions", {{"controller.kp_Nm_rad", "normal(0.3, -0.1)"}}}}, "sigma -0.1 is not allowed"},
      {{{"dispersions", {{"controller.kp_gain", "normal(0.3, 0.1)"}}}}, "dispersions.controller.kp_gain: \"controller.kp_gain\" does not exist"},
      {{{"dispersions", {{"orbit.mean_anomaly_deg", {{"uniform", {10, 10}}}}}}}, "lo 10 >= hi 10"},
      {{{"dispersions", {{"controller.kp_Nm_rad", "truncnormal(0.3, 0.1, 5, 6)"}}}}, "must hold at least 1e-3"},
      {{{"dispersions", {{"spacecraft.inertia_kg_m2", "random_direction()"}}}}, "needs an array of 3 numbers"},
      {{{"dispersions", {{"duration_s", "uniform(60, 120)"}}}}, "dispersions.duration_s"},
      {{{"sweep", {{"controller.kp_Nm_rad", json::array()}}}}, "sweep.controller.kp_Nm_rad"},
      {{{"criteria", {{"fast", {{"t_acq_2deg_s", {"<", 1}}}}}}}, "criteria.fast.t_acq_2deg_s: unknown metric"},
      {{{"criteria", {{"fast", {{"t_acq_1deg_s", {"<<", 1}}}}}}}, "criteria.fast.t_acq_1deg_s"},
      {{{"casess", 3}}, "casess: unknown key; did you mean \"cases\"?"},
      {{{"seed", -1}}, "seed: -1"},
      {{{"set", {{"name", "x"}}}}, "set.name: \"x\" is not allowed; \"name\" cannot be set"},
      {{{"set", {{"orbit.mean_anomaly_deg", 10}}}}, "dispersions.orbit.mean_anomaly_deg: also set (set.orbit.mean_anomaly_deg)"},
      {{{"set", {{"environment_interval_s", 0.15}}}}, "set: "},
      {{{"set", {{"controller", {{"kp_Nm_rad", 0.5}}}}}}, "set.controller: {\"kp_Nm_rad\":0.5} is not allowed; must be one key's value"},
  };
  int i = 0;
  for (const auto& [patch, want] : bad) {
    json c = good;
    c.merge_patch(patch);
    const std::string f = d + "/bad" + std::to_string(i++) + ".json";
    std::ofstream(f) << c.dump();
    const CommandResult r = run_sunsim("campaign --config " + f + " -o " + d + "/out");
    INFO(want << "\n" << r.err);
    CHECK(r.status == 3);
    CHECK(r.err.find(want) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
    CHECK(!file_exists(d + "/out"));
  }
}

TEST_CASE("campaign CLI: the Slurm script and the shipped campaign files", "[campaign][cli]") {
  const std::string d = make_temp_dir(), cfg = small_campaign(d);
  const CommandResult r = run_sunsim("campaign --config " + cfg + " --emit-slurm --shards 3 --cpus-per-task 2 -o " + d);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("#SBATCH --array=1-3") != std::string::npos);
  CHECK(r.out.find("#SBATCH --cpus-per-task=2") != std::string::npos);
  CHECK(r.out.find("--dependency=afterok:") != std::string::npos);
  CHECK(r.out.find("--shard \"$SLURM_ARRAY_TASK_ID/3\" --jobs 2") != std::string::npos);
  CHECK(r.out.find("--merge") != std::string::npos);
  const Campaign acq = load_campaign(src + "/configs/campaign_acq4000.json", data_dir);
  CHECK(acq.cases == 1000);
  // its "set": the interpolated environment, first among every case's overrides and in the resolved base
  REQUIRE(acq.set == std::vector<std::string>{"environment_interval_s=5"});
  CHECK(case_spec(acq, 7).overrides.front() == "environment_interval_s=5");
  CHECK(case_config(acq, case_spec(acq, 7)).scenario.env_interval == 5.0);
  CHECK(acq.base.scenario.env_interval == 5.0);
  const Campaign sw = load_campaign(src + "/configs/sweep_gains.json", data_dir);
  CHECK(sw.cases == 128);
  // the grid: the last key (wheels.max_speed_rpm) varies fastest
  CHECK(case_spec(sw, 0).columns.back() == "4000");
  CHECK(case_spec(sw, 1).columns.back() == "6000");
  CHECK(case_spec(sw, 0).columns.front() == case_spec(sw, 15).columns.front());
  CHECK(case_spec(sw, 0).columns.front() != case_spec(sw, 16).columns.front());
}
