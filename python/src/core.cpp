// core.cpp — sunsim._core, the nanobind extension behind the Python package `sunsim` (python/sunsim/__init__.py
// is the documented API; this file is its thin C++ layer). Nothing physical: every number comes from the library.
//
// Conventions:
//   * The GIL is released while C++ runs (a run, the calculators' loops) and taken back only to call Python: the
//     progress callback, a Python controller's step(), and the signal check (PyErr_CheckSignals, through the
//     progress callback and each Python controller call). A Python exception there (KeyboardInterrupt from
//     Ctrl-C, or the user's own) sets RunOptions::stop; the run then throws adcs::Interrupted at its next step and
//     the Python exception is raised in its place.
//   * A campaign runs its cases (adcs::run_cases, one thread per case) on a C++ thread of its own while the calling
//     thread, GIL released, wakes every 50 ms to take the GIL, check the signals and show progress (run_watched):
//     the cases' runs have no progress callback of their own to do it. The tables are the library's
//     (adcs::campaign_files), the text the CLI writes.
//   * A run's arrays are the CSV's columns computed by adcs::csv_row, the function the CSV writer formats: the
//     same doubles, bit for bit.
//   * Library errors map to Python classes registered here (ConfigError(ValueError), DataError(ValueError),
//     NumericalError(RuntimeError), OutputError(OSError)); their message is the library's (the CLI's) text.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/config.hpp"
#include "adcs/controller.hpp"
#include "adcs/envelope.hpp"
#include "adcs/error.hpp"
#include "adcs/igrf.hpp"
#include "adcs/orbit.hpp"
#include "adcs/output.hpp"
#include "adcs/sgp4.hpp"
#include "adcs/simulation.hpp"
#include "adcs/sun.hpp"
#include "adcs/sun_erfa.hpp"
#include "adcs/time.hpp"
#include "adcs/tle.hpp"
#include "adcs/units.hpp"
#include "sunsim_version.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace {

using Array1 = nb::ndarray<nb::numpy, double, nb::ndim<1>>;
using Array2 = nb::ndarray<nb::numpy, double, nb::ndim<2>>;
using In1 = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

/// A NumPy array that owns `v` (moved in): no copy.
Array1 to_numpy(std::vector<double>&& v) {
  auto* owned = new std::vector<double>(std::move(v));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Array1(owned->data(), {owned->size()}, owner);
}

Array2 to_numpy(std::vector<double>&& v, std::size_t rows, std::size_t cols) {
  auto* owned = new std::vector<double>(std::move(v));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Array2(owned->data(), {rows, cols}, owner);
}

/// The run's output, one vector per CSV column (filled on the simulation thread, GIL released).
class ColumnSink final : public adcs::SampleSink {
 public:
  explicit ColumnSink(std::size_t rows_hint) : cols_(adcs::csv_column_count) {
    for (auto& c : cols_) c.reserve(rows_hint);
  }
  void on_sample(const adcs::Sample& s) override {
    double row[adcs::csv_column_count];
    adcs::csv_row(s, row);
    for (std::size_t k = 0; k < adcs::csv_column_count; ++k) cols_[k].push_back(row[k]);
  }
  std::vector<std::vector<double>>& columns() { return cols_; }

 private:
  std::vector<std::vector<double>> cols_;
};

/// What the Python side of a run shares with the C++ side: the stop flag, the first Python error, the callback.
struct RunControl {
  volatile std::sig_atomic_t stop = 0;
  std::optional<nb::python_error> error;  // the exception to raise instead of adcs::Interrupted
  nb::object progress;                    // callable(fraction, t_s) or None

  /// With the GIL held: records the active Python error and asks the run to stop.
  void fail(nb::python_error&& e) {
    if (!error) error.emplace(std::move(e));
    stop = 1;
  }
  /// With the GIL held: Ctrl-C (and any other Python signal handler) runs here.
  void check_signals() {
    if (PyErr_CheckSignals() != 0) fail(nb::python_error());
  }
};

void on_progress(double fraction, double t, void* user) {
  auto* ctl = static_cast<RunControl*>(user);
  nb::gil_scoped_acquire gil;
  if (ctl->stop) return;
  ctl->check_signals();
  if (ctl->stop || !ctl->progress.is_valid() || ctl->progress.is_none()) return;
  try {
    ctl->progress(fraction, t);
  } catch (nb::python_error& e) {
    ctl->fail(std::move(e));
  }
}

/// Sets the Python error `type` with `msg` and throws it as a C++ exception (nanobind raises it in Python).
[[noreturn]] void raise(PyObject* type, const std::string& msg) {
  PyErr_SetString(type, msg.c_str());
  throw nb::python_error();
}

/// A 3-vector from a NumPy array or a sequence of 3 numbers; ValueError naming `what` otherwise.
adcs::Vec3 vec3_from(nb::handle h, const char* what) {
  adcs::Vec3 v = adcs::Vec3::Zero();
  PyObject* seq = PySequence_Fast(h.ptr(), "");
  if (!seq) {
    PyErr_Clear();
    raise(PyExc_TypeError, std::string("controller: ") + what + " must be 3 numbers, got " +
                               nb::cast<std::string>(nb::repr(h)));
  }
  const Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
  if (n != 3) {
    Py_DECREF(seq);
    raise(PyExc_ValueError, std::string("controller: ") + what + " must have 3 components, got " + std::to_string(n));
  }
  for (Py_ssize_t k = 0; k < 3; ++k) {
    const double x = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, k));
    if (x == -1.0 && PyErr_Occurred()) {
      Py_DECREF(seq);
      throw nb::python_error();
    }
    if (!std::isfinite(x)) {
      Py_DECREF(seq);
      raise(PyExc_ValueError, std::string("controller: ") + what + "[" + std::to_string(k) + "] = " +
                                  adcs::format_double(x) + " is not finite");
    }
    v[k] = x;
  }
  Py_DECREF(seq);
  return v;
}

/// The readings handed to a Python controller (a copy; its vectors are NumPy arrays made on access).
struct Readings {
  adcs::SensorReadings y;
};

nb::object vec_to_numpy(const adcs::Vec3& v) {
  std::vector<double> c{v[0], v[1], v[2]};
  return nb::cast(to_numpy(std::move(c)));
}

/// Flight software written in Python: `step(readings)` returns a mapping or an object with tau_rw_b (N m, the
/// wheel torque command) and m_mtq_b (A m^2, the dipole command), each 3 numbers; a missing one is zero.
class PyController final : public adcs::AttitudeController {
 public:
  PyController(nb::object step, RunControl& ctl) : step_(std::move(step)), ctl_(ctl) {}
  adcs::Commands step(const adcs::SensorReadings& y) override {
    adcs::Commands out;
    nb::gil_scoped_acquire gil;
    if (ctl_.stop) return out;
    ++calls_;
    try {
      ctl_.check_signals();
      if (ctl_.stop) return out;
      nb::object r = step_(Readings{y});
      out.tau_rw_b = field(r, "tau_rw_b");
      out.m_mtq_b = field(r, "m_mtq_b");
    } catch (nb::python_error& e) {
      ctl_.fail(std::move(e));
      out = adcs::Commands{};
    }
    return out;
  }
  long calls() const { return calls_; }

 private:
  static adcs::Vec3 field(nb::handle r, const char* key) {
    if (r.is_none())
      raise(PyExc_TypeError, "controller: step() returned None; return {'tau_rw_b': ..., 'm_mtq_b': ...}");
    if (PyMapping_Check(r.ptr()) && !PySequence_Check(r.ptr())) {
      PyObject* v = PyMapping_GetItemString(r.ptr(), key);
      if (!v) {
        PyErr_Clear();
        return adcs::Vec3::Zero();
      }
      nb::object vo = nb::steal(v);
      return vec3_from(vo, key);
    }
    if (nb::hasattr(r, key)) return vec3_from(r.attr(key), key);
    raise(PyExc_TypeError, "controller: step() must return a mapping or an object with tau_rw_b and m_mtq_b, got " +
                               nb::cast<std::string>(nb::repr(nb::handle(r.type()))));
  }
  nb::object step_;
  RunControl& ctl_;
  long calls_ = 0;
};

nb::dict run(const adcs::RunConfig& rc, const adcs::IgrfModel& igrf, nb::object progress, nb::object controller) {
  const adcs::Scenario& sc = rc.scenario;
  RunControl ctl;
  ctl.progress = std::move(progress);
  adcs::RunOptions opt;
  opt.stop = &ctl.stop;
  opt.progress = on_progress;
  opt.progress_user = &ctl;
  std::unique_ptr<PyController> py;
  if (!controller.is_none()) py = std::make_unique<PyController>(controller, ctl);
  const double rows = std::floor(sc.duration / sc.output_dt) + 2;
  ColumnSink sink(rows > 0 && rows < 1e8 ? static_cast<std::size_t>(rows) : 0);
  adcs::Summary sum;
  try {
    nb::gil_scoped_release release;
    sum = adcs::run_simulation(sc, igrf, sink, opt, py.get());
  } catch (const adcs::Interrupted&) {
    if (ctl.error) throw std::move(*ctl.error);
    throw;
  }
  if (ctl.error) throw std::move(*ctl.error);  // a failure in the last step's callback
  nb::dict columns;
  auto& cols = sink.columns();
  for (std::size_t k = 0; k < adcs::csv_column_count; ++k)
    columns[adcs::csv_columns()[k]] = to_numpy(std::move(cols[k]));
  nb::dict out;
  out["columns"] = columns;
  out["summary_json"] = adcs::summary_to_json(sum, sc);
  out["controller_calls"] = py ? py->calls() : sum.control_steps;
  out["wall_s"] = sum.wall_s;
  return out;
}

/// igrf13syn over arrays of equal length (broadcast by the caller), GIL released; (n, 4) x, y, z, f.
Array2 igrf_eval(const adcs::IgrfModel& m, bool sv, int itype, In1 date, In1 alt_km, In1 colat_deg, In1 elong_deg) {
  const std::size_t n = date.shape(0);
  if (alt_km.shape(0) != n || colat_deg.shape(0) != n || elong_deg.shape(0) != n)
    throw adcs::ConfigError("igrf: the arrays must have the same length");
  if (itype != 1 && itype != 2)
    throw adcs::ConfigError("igrf: itype " + std::to_string(itype) + " is not 1 (geodetic) or 2 (geocentric)");
  std::vector<double> out(4 * n);
  {
    nb::gil_scoped_release release;
    const double *d = date.data(), *a = alt_km.data(), *c = colat_deg.data(), *e = elong_deg.data();
    for (std::size_t k = 0; k < n; ++k) {
      adcs::IgrfField b;
      try {
        b = m.synth(sv, d[k], itype, a[k], c[k], e[k]);
      } catch (const adcs::ConfigError& err) {
        throw adcs::ConfigError("igrf: element " + std::to_string(k) + " of the broadcast inputs: " + err.what());
      }
      out[4 * k] = b.x;
      out[4 * k + 1] = b.y;
      out[4 * k + 2] = b.z;
      out[4 * k + 3] = b.f;
    }
  }
  return to_numpy(std::move(out), n, 4);
}

/// The Sun at each UTC text (as `sunsim sun --utc`): (n, 3) s_i and (n,) dist_au.
nb::tuple sun_eval(const std::vector<std::string>& utc, const std::string& model) {
  if (model != "almanac" && model != "erfa")
    throw adcs::ConfigError("sun: model \"" + model + "\" is not allowed; allowed: \"almanac\", \"erfa\"");
  const std::size_t n = utc.size();
  std::vector<double> s(3 * n), d(n);
  {
    nb::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      adcs::UtcCalendar cal;
      try {
        cal = adcs::parse_utc(utc[k]);
      } catch (const adcs::ConfigError& e) {
        throw adcs::ConfigError("sun: utc element " + std::to_string(k) + ": " + e.what());
      }
      const adcs::JulianDate jd = adcs::utc_to_jd(cal);
      const adcs::SunVector v = model == "erfa" ? adcs::sun_vector_erfa(jd) : adcs::sun_vector(jd);
      for (int i = 0; i < 3; ++i) s[3 * k + i] = v.s_i[i];
      d[k] = v.dist_au;
    }
  }
  return nb::make_tuple(to_numpy(std::move(s), n, 3), to_numpy(std::move(d)));
}

/// Two-body states at t (s since the elements' epoch): (n, 3) r_i in m and v_i in m/s.
nb::tuple propagate_kepler(double a_km, double e, double i_deg, double raan_deg, double argp_deg, double anomaly_deg,
                           bool true_anomaly, In1 t) {
  using adcs::units::deg_to_rad;
  adcs::KeplerElements el;
  el.a = a_km * adcs::units::km;
  el.e = e;
  el.i = deg_to_rad(i_deg);
  el.raan = deg_to_rad(raan_deg);
  el.argp = deg_to_rad(argp_deg);
  el.anomaly = deg_to_rad(anomaly_deg);
  el.kind = true_anomaly ? adcs::AnomalyKind::true_anomaly : adcs::AnomalyKind::mean;
  const adcs::TwoBodyOrbit orbit(el);
  const std::size_t n = t.shape(0);
  std::vector<double> r(3 * n), v(3 * n);
  {
    nb::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const adcs::OrbitState st = orbit.at(t.data()[k]);
      for (int i = 0; i < 3; ++i) {
        r[3 * k + i] = st.r_i[i];
        v[3 * k + i] = st.v_i[i];
      }
    }
  }
  return nb::make_tuple(to_numpy(std::move(r), n, 3), to_numpy(std::move(v), n, 3));
}

/// SGP4 states at t (s since the TLE epoch); an SGP4 error raises NumericalError with t and the reason.
nb::tuple propagate_tle(const std::string& line1, const std::string& line2, In1 t) {
  const adcs::Sgp4 sgp4(adcs::parse_tle(line1, line2));
  const std::size_t n = t.shape(0);
  std::vector<double> r(3 * n), v(3 * n);
  {
    nb::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const adcs::Sgp4State st = sgp4.at(t.data()[k]);
      if (st.error != 0)
        throw adcs::NumericalError("propagate: SGP4 error " + std::to_string(st.error) + " at t = " +
                                   adcs::format_double(t.data()[k]) + " s: " + adcs::sgp4_error_message(st.error));
      for (int i = 0; i < 3; ++i) {
        r[3 * k + i] = st.r_i[i];
        v[3 * k + i] = st.v_i[i];
      }
    }
  }
  return nb::make_tuple(to_numpy(std::move(r), n, 3), to_numpy(std::move(v), n, 3));
}


// ---- campaigns --------------------------------------------------------------------------------------------------

/// What the Python thread shares with a campaign's C++ thread: the stop flag, progress counts, the first error.
struct CampaignControl {
  volatile std::sig_atomic_t stop = 0;
  std::mutex m;
  std::condition_variable cv;
  bool finished = false;  // the C++ thread has returned (or thrown)
  long done = 0, failed = 0;
  std::optional<nb::python_error> error;  // raised instead of adcs::Interrupted (KeyboardInterrupt, a callback's)
};

/// Runs `work` on a C++ thread while the calling thread, GIL released, wakes every 50 ms (or when a case ends) to
/// take the GIL, run Python's signal handlers (Ctrl-C: KeyboardInterrupt) and call `progress(done, failed)`. A
/// Python exception there sets the stop flag: the cases stop at their next step, `work` throws adcs::Interrupted,
/// and the Python exception is raised instead once the thread has joined. The thread never touches Python.
template <class Work>
void run_watched(CampaignControl& ctl, const nb::object& progress, Work&& work) {
  std::exception_ptr failure;
  std::thread th([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(ctl.m);
    ctl.finished = true;
    ctl.cv.notify_all();
  });
  long shown = -1;
  for (;;) {
    bool finished = false;
    long done = 0, failed = 0;
    {
      nb::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(ctl.m);
      ctl.cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return ctl.finished || ctl.done != shown; });
      finished = ctl.finished;
      done = ctl.done;
      failed = ctl.failed;
    }
    if (!ctl.stop && PyErr_CheckSignals() != 0) {
      ctl.error.emplace();
      ctl.stop = 1;
    }
    if (!ctl.stop && done != shown && progress.is_valid() && !progress.is_none()) {
      try {
        progress(done, failed);
      } catch (nb::python_error& e) {
        ctl.error.emplace(std::move(e));
        ctl.stop = 1;
      }
    }
    shown = done;
    if (finished) break;
  }
  {
    nb::gil_scoped_release release;
    th.join();
  }
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const adcs::Interrupted&) {
      if (ctl.error) throw std::move(*ctl.error);
      throw;
    }
  }
  if (ctl.error) throw std::move(*ctl.error);  // a Ctrl-C after the last case: still an interrupt
}

/// The cases' results gathered by the campaign's C++ thread (run_cases' `done`, on that thread).
struct Gathered {
  CampaignControl* ctl = nullptr;
  adcs::Envelope* env = nullptr;
  std::vector<adcs::CaseResult> results;
};

void on_case_done(adcs::CaseResult&& r, void* user) {
  auto* g = static_cast<Gathered*>(user);
  if (r.status == "ok") g->env->add(r.envelope);
  r.envelope.clear();
  r.envelope.shrink_to_fit();
  const bool ok = r.status == "ok";
  g->results.push_back(std::move(r));
  std::lock_guard<std::mutex> lock(g->ctl->m);
  ++g->ctl->done;
  if (!ok) ++g->ctl->failed;
  g->ctl->cv.notify_all();
}

nb::tuple files_tuple(const adcs::CampaignFiles& f) {
  return nb::make_tuple(f.cases_csv, f.campaign_json, f.envelope_csv);
}

/// Every case of `c` on `jobs` threads (one case per thread, as `sunsim campaign`): the three output files' text
/// (NAME.cases.csv, NAME.campaign.json, NAME.envelope.csv), byte for byte the CLI's.
nb::tuple run_campaign(const adcs::Campaign& c, int jobs, adcs::IgrfCache& igrf, nb::object progress,
                       const std::string& case_csv_dir) {
  if (jobs < 1 || jobs > 4096)  // sunsim.campaign checks it first; the CLI's (CLI11's) message
    throw adcs::ConfigError("--jobs: Value " + std::to_string(jobs) + " not in range 1 to 4096");
  CampaignControl ctl;
  adcs::Envelope env(c.base.scenario.duration, c.outputs.envelope_bins);
  Gathered g;
  g.ctl = &ctl;
  g.env = &env;
  std::vector<long> all(static_cast<std::size_t>(c.cases));
  for (long i = 0; i < c.cases; ++i) all[static_cast<std::size_t>(i)] = i;
  adcs::RunOptions opt;
  opt.stop = &ctl.stop;
  opt.environment_ahead = false;  // one thread per case, as `sunsim campaign`
  run_watched(ctl, progress, [&] { adcs::run_cases(c, all, jobs, igrf, opt, on_case_done, &g, case_csv_dir); });
  adcs::CampaignFiles f;
  {
    nb::gil_scoped_release release;
    f = adcs::campaign_files(c, std::move(g.results), env, SUNSIM_VERSION);
  }
  return files_tuple(f);
}

/// Case i alone (what one worker of a distributed campaign runs): its result, with its envelope values.
adcs::CaseResult run_one_case(const adcs::Campaign& c, long i, adcs::IgrfCache& igrf) {
  (void)adcs::case_spec(c, i);  // ConfigError for i outside [0, cases), before a thread starts
  CampaignControl ctl;
  adcs::RunOptions opt;
  opt.stop = &ctl.stop;
  opt.environment_ahead = false;
  adcs::CaseResult r;
  run_watched(ctl, nb::none(), [&] { r = adcs::run_case(c, i, igrf, opt); });
  return r;
}

/// The output files' text from every case's result (gathered from anywhere, any order), as the CLI's.
nb::tuple gathered_files(const adcs::Campaign& c, const std::vector<const adcs::CaseResult*>& results) {
  adcs::Envelope env(c.base.scenario.duration, c.outputs.envelope_bins);
  std::vector<adcs::CaseResult> copy;
  copy.reserve(results.size());
  for (const adcs::CaseResult* r : results) {
    if (!r) throw adcs::DataError("campaign \"" + c.name + "\": a result is None");
    if (r->status == "ok") {
      if (r->metrics.size() != c.metric_names.size() || r->envelope.empty())
        throw adcs::DataError("campaign \"" + c.name + "\": the result of case " + std::to_string(r->index) +
                              " is not one of this campaign's (" + std::to_string(r->metrics.size()) +
                              " metrics, expected " + std::to_string(c.metric_names.size()) + ")");
      env.add(r->envelope);
    }
    adcs::CaseResult k = *r;
    k.envelope.clear();
    copy.push_back(std::move(k));
  }
  return files_tuple(adcs::campaign_files(c, std::move(copy), env, SUNSIM_VERSION));
}

/// Writes files together: every temporary first, then the renames (as `sunsim campaign`'s outputs).
void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<adcs::AtomicFile>> open;
  for (const auto& [path, text] : files) {
    open.push_back(std::make_unique<adcs::AtomicFile>(path));
    open.back()->write(text);
  }
  for (auto& f : open) f->commit();
}

using CaseState = std::tuple<long, std::string, std::string, std::vector<std::string>, std::vector<double>,
                             std::vector<int>, std::vector<double>>;

CaseState case_state(const adcs::CaseResult& r) {
  CaseState s{r.index, r.status, r.message, {}, {}, {}, r.envelope};
  for (const auto& m : r.metrics) {
    std::get<3>(s).push_back(m.name);
    std::get<4>(s).push_back(m.value);
    std::get<5>(s).push_back(m.happened);
  }
  return s;
}

adcs::CaseResult case_from_state(const CaseState& s) {
  adcs::CaseResult r;
  r.index = std::get<0>(s);
  r.status = std::get<1>(s);
  r.message = std::get<2>(s);
  const auto& names = std::get<3>(s);
  const auto& values = std::get<4>(s);
  const auto& happened = std::get<5>(s);
  if (values.size() != names.size() || happened.size() != names.size())
    throw adcs::DataError("CaseResult: a state of " + std::to_string(names.size()) + " metric names, " +
                          std::to_string(values.size()) + " values and " + std::to_string(happened.size()) +
                          " flags");
  for (std::size_t k = 0; k < names.size(); ++k) r.metrics.push_back({names[k], values[k], happened[k] != 0});
  r.envelope = std::get<6>(s);
  return r;
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "sunsim's C++ core (use the package `sunsim`, not this module)";
  m.attr("__version__") = SUNSIM_VERSION;
  m.attr("csv_columns") = [] {
    nb::list l;
    for (const char* c : adcs::csv_columns()) l.append(c);
    return nb::tuple(l);
  }();

  nb::exception<adcs::ConfigError>(m, "ConfigError", PyExc_ValueError);
  nb::exception<adcs::DataError>(m, "DataError", PyExc_ValueError);
  nb::exception<adcs::NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  nb::exception<adcs::IoError>(m, "OutputError", PyExc_OSError);
  nb::exception<adcs::Interrupted>(m, "Interrupted", PyExc_KeyboardInterrupt);

  nb::class_<adcs::RunConfig>(m, "RunConfig")
      .def_prop_ro("name", [](const adcs::RunConfig& rc) { return rc.scenario.name; })
      .def_prop_ro("duration_s", [](const adcs::RunConfig& rc) { return rc.scenario.duration; })
      .def_prop_ro("output_interval_s", [](const adcs::RunConfig& rc) { return rc.scenario.output_dt; })
      .def_prop_ro("igrf_coeffs", [](const adcs::RunConfig& rc) { return rc.igrf_coeffs; })
      .def_prop_ro("resolved_json", [](const adcs::RunConfig& rc) { return rc.resolved_json; });
  m.def("parse_run_config", &adcs::parse_run_config, "text"_a, "origin"_a, "overrides"_a, "data_dir"_a);
  m.def("load_run_config", &adcs::load_run_config, "path"_a, "overrides"_a, "data_dir"_a);
  m.def("check_run_dates", &adcs::check_run_dates, "config"_a, "igrf"_a, "origin"_a);

  nb::class_<adcs::IgrfModel>(m, "IgrfModel")
      .def_static("load", &adcs::IgrfModel::load, "path"_a)
      .def_prop_ro("source", &adcs::IgrfModel::source)
      .def_prop_ro("first_epoch", &adcs::IgrfModel::first_epoch)
      .def_prop_ro("last_epoch", &adcs::IgrfModel::last_epoch)
      .def_prop_ro("sv_end", &adcs::IgrfModel::sv_end)
      .def_prop_ro("max_date", &adcs::IgrfModel::max_date)
      .def_prop_ro("max_degree", &adcs::IgrfModel::max_degree);
  m.def("igrf", &igrf_eval, "model"_a, "sv"_a, "itype"_a, "date"_a, "alt_km"_a, "colat_deg"_a, "elong_deg"_a);
  m.def("sun", &sun_eval, "utc"_a, "model"_a);
  m.def("propagate_kepler", &propagate_kepler, "a_km"_a, "e"_a, "i_deg"_a, "raan_deg"_a, "argp_deg"_a,
        "anomaly_deg"_a, "true_anomaly"_a, "t"_a);
  m.def("propagate_tle", &propagate_tle, "line1"_a, "line2"_a, "t"_a);

  nb::class_<Readings>(m, "Readings", "The sensor readings of one control sample (SI: s, unit, rad/s, T, rad/s).")
      .def_prop_ro("t", [](const Readings& r) { return r.y.t; })
      .def_prop_ro("sun_valid", [](const Readings& r) { return r.y.sun_valid; })
      .def_prop_ro("s_b", [](const Readings& r) { return vec_to_numpy(r.y.s_b); })
      .def_prop_ro("w_b_bi", [](const Readings& r) { return vec_to_numpy(r.y.w_b_bi); })
      .def_prop_ro("b_b", [](const Readings& r) { return vec_to_numpy(r.y.b_b); })
      .def_prop_ro("Omega_rw", [](const Readings& r) { return vec_to_numpy(r.y.Omega_rw); })
      .def("__repr__", [](const Readings& r) {
        return "Readings(t=" + adcs::format_double(r.y.t) + ", sun_valid=" + (r.y.sun_valid ? "True" : "False") +
               ")";
      });
  m.def("run", &run, "config"_a, "igrf"_a, "progress"_a.none(), "controller"_a.none());

  nb::class_<adcs::Campaign>(m, "Campaign")
      .def_ro("name", &adcs::Campaign::name)
      .def_ro("origin", &adcs::Campaign::origin)
      .def_ro("text", &adcs::Campaign::text)
      .def_ro("base_origin", &adcs::Campaign::base_origin)
      .def_ro("output_dir", &adcs::Campaign::output_dir)
      .def_ro("cases", &adcs::Campaign::cases)
      .def_ro("metric_names", &adcs::Campaign::metric_names)
      .def_prop_ro("seed", [](const adcs::Campaign& c) { return c.seed; })
      .def_prop_ro("case_csv", [](const adcs::Campaign& c) { return c.outputs.case_csv; })
      .def_prop_ro("base_resolved_json", [](const adcs::Campaign& c) { return c.base.resolved_json; })
      .def_prop_ro("case_columns", [](const adcs::Campaign& c) { return adcs::case_columns(c); });
  m.def("parse_campaign", &adcs::parse_campaign, "text"_a, "origin"_a, "data_dir"_a);
  m.def("load_campaign", &adcs::load_campaign, "path"_a, "data_dir"_a);
  m.def("case_config", [](const adcs::Campaign& c, long i) { return adcs::case_config(c, adcs::case_spec(c, i)); },
        "campaign"_a, "index"_a);
  nb::class_<adcs::IgrfCache>(m, "IgrfCache").def(nb::init<>());
  nb::class_<adcs::CaseResult>(m, "CaseResult", "One case's result: status, message, summary metrics, envelope.")
      .def_ro("index", &adcs::CaseResult::index)
      .def_ro("status", &adcs::CaseResult::status)
      .def_ro("message", &adcs::CaseResult::message)
      .def_prop_ro("metrics",
                   [](const adcs::CaseResult& r) {
                     nb::dict d;
                     for (const auto& x : r.metrics) d[x.name.c_str()] = x.value;
                     return d;
                   })
      .def("__getstate__", &case_state)
      .def("__setstate__",
           [](adcs::CaseResult& r, const CaseState& s) {
             adcs::CaseResult tmp = case_from_state(s);
             new (&r) adcs::CaseResult(std::move(tmp));
           })
      .def("__repr__", [](const adcs::CaseResult& r) {
        return "<sunsim CaseResult " + std::to_string(r.index) + ": " + r.status + ">";
      });
  m.def("run_campaign", &run_campaign, "campaign"_a, "jobs"_a, "igrf"_a, "progress"_a.none(), "case_csv_dir"_a);
  m.def("run_case", &run_one_case, "campaign"_a, "index"_a, "igrf"_a);
  m.def("campaign_files", &gathered_files, "campaign"_a, "results"_a);
  m.def("write_files_atomic", &write_files_atomic, "files"_a);
}
