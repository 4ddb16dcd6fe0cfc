// campaign/cases.cpp — a campaign's cases: their values (pure functions of the campaign and the index), their
// run configs, one case's run, and the worker threads that run many (campaign.hpp, campaign_run.hpp).
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <thread>

#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/error.hpp"
#include "adcs/output.hpp"

namespace adcs {

std::vector<std::string> case_columns(const Campaign& c) {
  std::vector<std::string> out;
  for (const auto& a : c.sweep) out.push_back(a.key);
  for (const auto& d : c.dispersions)
    for (auto& col : dispersion_columns(d)) out.push_back(std::move(col));
  return out;
}

CaseSpec case_spec(const Campaign& c, long i) {
  if (i < 0 || i >= c.cases)
    throw ConfigError("case " + std::to_string(i) + " is not allowed; the campaign \"" + c.name + "\" has cases 0 to " +
                      std::to_string(c.cases - 1));
  CaseSpec s;
  s.index = i;
  s.seed = case_seed(c.seed, static_cast<std::uint64_t>(i));
  char name[32];
  std::snprintf(name, sizeof name, "_%06ld", i);
  s.overrides = c.set;  // the fixed overrides first
  s.overrides.push_back("name=\"" + c.name + name + "\"");
  // the grid point: the last sweep key varies fastest
  long g = i / c.repeat;
  std::vector<std::string> sweep_values(c.sweep.size());
  for (std::size_t a = c.sweep.size(); a-- > 0;) {
    const long n = static_cast<long>(c.sweep[a].values.size());
    sweep_values[a] = c.sweep[a].values[static_cast<std::size_t>(g % n)];
    g /= n;
  }
  for (std::size_t a = 0; a < c.sweep.size(); ++a) {
    s.overrides.push_back(c.sweep[a].key + "=" + sweep_values[a]);
    s.columns.push_back(sweep_values[a]);
  }
  for (const auto& d : c.dispersions) {
    Rng rng = Rng::for_key(s.seed, d.key);
    Draw dr = draw(d, rng);
    for (const auto& a : dr.set) s.overrides.push_back(a.key + "=" + a.json);
    for (auto& col : dr.columns) s.columns.push_back(std::move(col));
  }
  return s;
}

RunConfig case_config(const Campaign& c, const CaseSpec& spec) {
  return parse_run_config(c.base_text, c.base_origin, spec.overrides, c.data_dir);
}

const IgrfModel& IgrfCache::get(const std::string& path) {
  std::lock_guard<std::mutex> lock(m_);
  auto& slot = models_[path];
  if (!slot) slot = std::make_unique<IgrfModel>(IgrfModel::load(path));
  return *slot;
}

namespace {

/// Keeps the envelope's maxima and, for outputs.case_csv, every `every`-th sample in a CSV.
class CaseSink : public SampleSink {
 public:
  CaseSink(EnvelopeSink& env, CsvWriter* csv, long every) : env_(env), csv_(csv), every_(every) {}
  void on_sample(const Sample& s) override {
    env_.on_sample(s);
    if (csv_ && n_++ % every_ == 0) csv_->on_sample(s);
  }
  Content content() const override { return csv_ ? csv_->content() : env_.content(); }

 private:
  EnvelopeSink& env_;
  CsvWriter* csv_;
  long every_, n_ = 0;
};

}  // namespace

CaseResult run_case(const Campaign& c, long i, IgrfCache& igrf, const RunOptions& opt,
                    const std::string& case_csv_dir) {
  CaseResult r;
  r.index = i;
  try {
    const CaseSpec spec = case_spec(c, i);
    const RunConfig rc = case_config(c, spec);
    const Scenario& sc = rc.scenario;
    const IgrfModel& model = igrf.get(rc.igrf_coeffs);
    EnvelopeSink env(sc.duration, c.outputs.envelope_bins);
    std::unique_ptr<CsvWriter> csv;
    long every = 1;
    if (!case_csv_dir.empty()) {
      csv = std::make_unique<CsvWriter>(case_csv_dir + "/" + sc.name + ".csv", sc, sun_direction(sc));
      if (c.outputs.case_csv_interval_s > 0) every = std::lround(c.outputs.case_csv_interval_s / sc.output_dt);
    }
    CaseSink sink(env, csv.get(), every);
    const Summary sum = run_simulation(sc, model, sink, opt);
    if (csv) csv->commit();
    r.metrics = summary_metrics(sum, sc);
    r.envelope = env.values();
  } catch (const Interrupted&) {
    throw;
  } catch (const ConfigError& e) {
    r.status = "config_error";
    r.message = e.what();
  } catch (const DataError& e) {
    r.status = "data_error";
    r.message = e.what();
  } catch (const NumericalError& e) {
    r.status = "numerical_error";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = "error";
    r.message = e.what();
  }
  return r;
}

void run_cases(const Campaign& c, const std::vector<long>& indices, int jobs, IgrfCache& igrf,
               const RunOptions& opt, CaseDone done, void* user, const std::string& case_csv_dir) {
  std::mutex m;
  std::condition_variable cv;
  std::deque<CaseResult> ready;
  std::atomic<std::size_t> next{0};
  int running = std::max(1, std::min<int>(jobs, static_cast<int>(indices.size())));
  bool interrupted = false;
  std::exception_ptr failure;
  RunOptions inner;  // no per-run progress
  inner.stop = opt.stop;
  inner.environment_ahead = opt.environment_ahead;
  auto worker = [&] {
    try {
      for (;;) {
        if (opt.stop && *opt.stop) throw Interrupted("stopped");
        const std::size_t k = next.fetch_add(1);
        if (k >= indices.size()) break;
        CaseResult r = run_case(c, indices[k], igrf, inner, case_csv_dir);
        std::lock_guard<std::mutex> lock(m);
        ready.push_back(std::move(r));
        cv.notify_one();
      }
    } catch (const Interrupted&) {
      std::lock_guard<std::mutex> lock(m);
      interrupted = true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      if (!failure) failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(m);
    --running;
    cv.notify_one();
  };
  std::vector<std::thread> threads;
  const int n_threads = running;
  for (int t = 0; t < n_threads; ++t) threads.emplace_back(worker);
  std::exception_ptr callback_failure;
  for (;;) {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return !ready.empty() || running == 0; });
    if (ready.empty() && running == 0) break;
    CaseResult r = std::move(ready.front());
    ready.pop_front();
    lock.unlock();
    if (callback_failure) continue;
    try {
      done(std::move(r), user);
    } catch (...) {  // e.g. the journal cannot be written: stop the workers, rethrow after they join
      callback_failure = std::current_exception();
      next.store(indices.size());
    }
  }
  for (auto& t : threads) t.join();
  if (callback_failure) std::rethrow_exception(callback_failure);
  if (failure) std::rethrow_exception(failure);
  if (interrupted) throw Interrupted("interrupted");
}

std::vector<long> shard_cases(const Campaign& c, int k, int n) {
  if (n < 1 || k < 1 || k > n)
    throw ConfigError("--shard " + std::to_string(k) + "/" + std::to_string(n) +
                      " is not allowed; must be K/N with 1 <= K <= N");
  const long lo = static_cast<long>(static_cast<long double>(k - 1) * c.cases / n);
  const long hi = static_cast<long>(static_cast<long double>(k) * c.cases / n);
  std::vector<long> out;
  for (long i = lo; i < hi; ++i) out.push_back(i);
  return out;
}

}  // namespace adcs
