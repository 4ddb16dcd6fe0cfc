// campaign/cases.cpp — a campaign's cases: their values (pure functions of the campaign and the index), their
// run configs, one case's run, and the worker threads that run many (campaign.hpp, campaign_run.hpp).
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <thread>

#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/error.hpp"
#include "adcs/output.hpp"
#include "adcs/plant_lanes.hpp"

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

namespace {

/// A case in progress, a control step at a time (RunLoop): what run_case does, so that a worker can run several
/// in lockstep (run_case_group). Every error but Interrupted ends it with its status.
class CaseRun {
 public:
  CaseRun(const Campaign& c, long i, IgrfCache& igrf, const RunOptions& opt, const std::string& case_csv_dir) {
    r_.index = i;
    const IgrfModel* model = nullptr;
    guard([&] {
      const CaseSpec spec = case_spec(c, i);
      rc_ = std::make_unique<RunConfig>(case_config(c, spec));
      const Scenario& sc = rc_->scenario;
      model = &igrf.get(rc_->igrf_coeffs);
      env_ = std::make_unique<EnvelopeSink>(sc.duration, c.outputs.envelope_bins);
      long every = 1;
      if (!case_csv_dir.empty()) {
        csv_ = std::make_unique<CsvWriter>(case_csv_dir + "/" + sc.name + ".csv", sc, sun_direction(sc));
        if (c.outputs.case_csv_interval_s > 0) every = std::lround(c.outputs.case_csv_interval_s / sc.output_dt);
      }
      sink_ = std::make_unique<CaseSink>(*env_, csv_.get(), every);
    });
    model_ = model;
    opt_ = opt;
  }
  /// The run's loop (its construction computes the first environment block and checks the scenario, as
  /// run_simulation does under the caller's SubnormalMode(flush)).
  void start() {
    if (model_) guard([&] { loop_ = std::make_unique<RunLoop>(rc_->scenario, *model_, *sink_, opt_); });
    model_ = nullptr;
  }
  bool running() const { return static_cast<bool>(loop_); }
  /// RunLoop::sample(); false when the case has ended (its last sample, or an error)
  bool sample() {
    if (!sense()) return false;
    loop_->attitude();
    loop_->sun();
    return act();
  }
  /// RunLoop::sense() and act(), the first and last of sample()'s stages: false when the case has failed or
  /// ended
  bool sense() {
    guard([&] { loop_->sense(); });
    return running();
  }
  bool act() {
    bool more = false;
    guard([&] { more = loop_->act(); });
    if (!more && loop_) end();
    return more;
  }
  void advance() {
    guard([&] { loop_->advance(); });
  }
  RunLoop* loop() { return loop_.get(); }
  CaseResult result() && { return std::move(r_); }

 private:
  template <class F>
  void guard(F&& f) {
    try {
      f();
      return;
    } catch (const Interrupted&) {
      throw;
    } catch (const ConfigError& e) {
      fail("config_error", e.what());
    } catch (const DataError& e) {
      fail("data_error", e.what());
    } catch (const NumericalError& e) {
      fail("numerical_error", e.what());
    } catch (const std::exception& e) {
      fail("error", e.what());
    }
  }
  void fail(const char* status, const char* message) {
    r_.status = status;
    r_.message = message;
    loop_.reset();
    csv_.reset();  // removes its temporary file
  }
  void end() {
    guard([&] {
      const Summary sum = loop_->finish();  // in the run's mode, as run_simulation
      loop_.reset();
      const SubnormalMode usual(SubnormalMode::keep);  // what follows the run, as after run_simulation
      if (csv_) csv_->commit();
      r_.metrics = summary_metrics(sum, rc_->scenario);
      r_.envelope = env_->values();
    });
  }

  CaseResult r_;
  const IgrfModel* model_ = nullptr;  // set: the config is ready and start() not yet called
  RunOptions opt_;
  std::unique_ptr<RunConfig> rc_;
  std::unique_ptr<EnvelopeSink> env_;
  std::unique_ptr<CsvWriter> csv_;
  std::unique_ptr<CaseSink> sink_;
  std::unique_ptr<RunLoop> loop_;
};

}  // namespace

CaseResult run_case(const Campaign& c, long i, IgrfCache& igrf, const RunOptions& opt,
                    const std::string& case_csv_dir) {
  CaseRun run(c, i, igrf, opt, case_csv_dir);
  {
    const SubnormalMode ftz(SubnormalMode::flush);  // what run_simulation holds over a run
    run.start();
    while (run.running() && run.sample()) run.advance();
  }
  return std::move(run).result();
}

namespace {
/// run_case_group's loop: ended(j, result of indices[j]) as each case ends.
template <class Ended>
void run_group(const Campaign& c, const std::vector<long>& indices, IgrfCache& igrf, const RunOptions& opt,
               const std::string& case_csv_dir, Ended&& ended) {
  std::vector<std::unique_ptr<CaseRun>> runs;
  for (long i : indices) runs.push_back(std::make_unique<CaseRun>(c, i, igrf, opt, case_csv_dir));
  std::vector<bool> delivered(runs.size(), false);
  const auto deliver_ended = [&] {  // each case as it ends (its last sample or an error), in the group's order
    for (std::size_t j = 0; j < runs.size(); ++j)
      if (!delivered[j] && !runs[j]->running()) {
        delivered[j] = true;
        const SubnormalMode usual(SubnormalMode::keep);
        ended(j, std::move(*runs[j]).result());
      }
  };
  const SubnormalMode ftz(SubnormalMode::flush);  // what run_simulation holds over a run
  for (auto& r : runs) r->start();
  // in lockstep: each running case's sample, then their plants' periods in SIMD lanes by fours (those that can
  // take them together), each other's advance() alone
  std::vector<CaseRun*> sensed, live;
  std::vector<RunLoop*> loops;
  std::size_t running = runs.size() + 1;  // forces the first hand-on (cases refused before their first step)
  for (;;) {
    live.clear();
    std::size_t now_running = 0;
    for (auto& r : runs) now_running += r->running();
    if (now_running != running) deliver_ended();
    running = now_running;
    // each running case's sample in stages, each stage of every case before the next (RunLoop::sense)
    sensed.clear();
    for (auto& r : runs)
      if (r->running() && r->sense()) sensed.push_back(r.get());
    for (CaseRun* r : sensed) r->loop()->attitude();
    for (CaseRun* r : sensed) r->loop()->sun();
    for (CaseRun* r : sensed)
      if (r->act()) live.push_back(r);
    if (live.empty()) break;
    for (std::size_t g = 0; g < live.size(); g += max_plant_lanes) {
      const int n = static_cast<int>(std::min<std::size_t>(max_plant_lanes, live.size() - g));
      loops.clear();
      for (int j = 0; j < n; ++j) loops.push_back(live[g + j]->loop());
      bool advanced[max_plant_lanes];
      RunLoop::advance_lanes(loops.data(), n, advanced);
      for (int j = 0; j < n; ++j)
        if (!advanced[j]) live[g + j]->advance();
    }
  }
  deliver_ended();
}
}  // namespace

void run_case_group(const Campaign& c, const std::vector<long>& indices, IgrfCache& igrf, const RunOptions& opt,
                    const CaseEnded& ended, const std::string& case_csv_dir) {
  run_group(c, indices, igrf, opt, case_csv_dir, [&](std::size_t, CaseResult&& r) { ended(std::move(r)); });
}

std::vector<CaseResult> run_case_group(const Campaign& c, const std::vector<long>& indices, IgrfCache& igrf,
                                       const RunOptions& opt, const std::string& case_csv_dir) {
  std::vector<CaseResult> out(indices.size());
  run_group(c, indices, igrf, opt, case_csv_dir, [&](std::size_t j, CaseResult&& r) { out[j] = std::move(r); });
  return out;
}

void run_cases(const Campaign& c, const std::vector<long>& indices, int jobs, IgrfCache& igrf,
               const RunOptions& opt, CaseDone done, void* user, const std::string& case_csv_dir) {
  std::mutex m;
  std::condition_variable cv;
  std::deque<CaseResult> ready;
  std::atomic<std::size_t> next{0};
  std::atomic<int> busy{0};  // workers running a group
  struct BusyWhile {         // counts this worker among them while it is in scope
    std::atomic<int>& n;
    explicit BusyWhile(std::atomic<int>& b) : n(b) { ++n; }
    ~BusyWhile() { --n; }
  };
  int running = std::max(1, std::min<int>(jobs, static_cast<int>(indices.size())));
  const int n_threads = running;
  bool interrupted = false;
  std::exception_ptr failure;
  RunOptions inner;  // no per-run progress
  inner.stop = opt.stop;
  inner.environment_ahead = opt.environment_ahead;
  auto worker = [&] {
    try {
      for (;;) {
        if (opt.stop && *opt.stop) throw Interrupted("stopped");
        const std::size_t n = indices.size(), k = next.fetch_add(1);
        if (k >= n) break;
        // up to four cases at once (run_case_group): a share of the cases left among the workers that are not
        // running a group (this one included), so that the last ones still spread over the workers that can
        // take them now (a worker in its group cannot: it would leave them to this one's next group)
        const std::size_t idle = static_cast<std::size_t>(std::max(1, n_threads - busy.load()));
        const std::size_t share = (n - k + idle - 1) / idle;
        std::vector<long> group{indices[k]};
        while (group.size() < std::min<std::size_t>(share, max_plant_lanes)) {
          const std::size_t j = next.fetch_add(1);
          if (j >= n) break;
          group.push_back(indices[j]);
        }
        const BusyWhile in_group(busy);
        run_case_group(
            c, group, igrf, inner,
            [&](CaseResult&& r) {  // handed on as each case ends, so that an interruption loses none
              std::lock_guard<std::mutex> lock(m);
              ready.push_back(std::move(r));
              cv.notify_one();
            },
            case_csv_dir);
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
