// campaign_run.hpp — running a campaign's cases on worker threads, the journal that makes a campaign resumable
// and shardable, and its output files.
//
// A case runs single-threaded inside `sunsim campaign` (RunOptions::environment_ahead = false: no second thread
// per run; `--jobs` workers run up to four cases at a time in lockstep, run_case_group; measured faster, the README's "Campaigns") with no CSV: an EnvelopeSink keeps the per-bin maxima the envelope
// needs. A case that fails (invalid dispersed config, numerical failure) is recorded with its status and message.
// Journal (DIR/NAME.journal, or DIR/NAME.shard-K-of-N.journal): a header line with the campaign's fingerprint,
//   then one line per finished case, appended and flushed as each case ends; an incomplete last line (a killed
//   process) is dropped on reading. The outputs are a function of the set of lines, not of their order.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "adcs/campaign.hpp"
#include "adcs/envelope.hpp"
#include "adcs/igrf.hpp"

namespace adcs {

struct CaseResult {
  long index = 0;
  std::string status = "ok";  // ok, config_error, data_error, numerical_error, error
  std::string message;
  std::vector<MetricValue> metrics;  // summary_metrics (empty unless ok)
  std::vector<double> envelope;      // EnvelopeSink::values() (empty unless ok)
};

/// The field models of the cases, each loaded once (a dispersed igrf.model may need several); thread-safe.
class IgrfCache {
 public:
  const IgrfModel& get(const std::string& path);

 private:
  std::mutex m_;
  std::map<std::string, std::unique_ptr<IgrfModel>> models_;
};

/// Runs case i. Interrupted propagates (the case is not recorded); every other error is the case's status.
/// A non-empty `case_csv_dir` keeps the case's CSV there (outputs.case_csv).
CaseResult run_case(const Campaign& c, long i, IgrfCache& igrf, const RunOptions& opt,
                    const std::string& case_csv_dir = "");

/// run_case of each of `indices`, advanced together a control step at a time: where their plants are in their
/// common period (RunLoop::advance_lanes), their RK4 steps run in the lanes of one SIMD register, four (AVX) or
/// two (SSE2) at a cost of about one run's steps alone. Each result is run_case's, bit for bit
/// (tests/test_plant_lanes.cpp, tests/test_campaign.cpp), in the order of `indices`.
std::vector<CaseResult> run_case_group(const Campaign& c, const std::vector<long>& indices, IgrfCache& igrf,
                                       const RunOptions& opt, const std::string& case_csv_dir = "");
/// The same, handing each case's result to `ended` as soon as it ends (its last sample or an error; cases that
/// end at the same step in the order of `indices`), so that an Interrupted thrown later loses none of them.
using CaseEnded = std::function<void(CaseResult&&)>;
void run_case_group(const Campaign& c, const std::vector<long>& indices, IgrfCache& igrf, const RunOptions& opt,
                    const CaseEnded& ended, const std::string& case_csv_dir = "");

/// Called on the calling thread for each finished case, in completion order.
using CaseDone = void (*)(CaseResult&& r, void* user);
/// Runs `indices` on `jobs` worker threads, each taking up to four cases at a time (run_case_group, its share of
/// the cases left); each case's run takes `opt.stop` and `opt.environment_ahead` (set
/// it false for one thread per case, what `sunsim campaign` does). On RunOptions::stop the workers stop after their current case and
/// Interrupted is thrown once they have joined (the finished cases were all handed to `done`).
void run_cases(const Campaign& c, const std::vector<long>& indices, int jobs, IgrfCache& igrf,
               const RunOptions& opt, CaseDone done, void* user, const std::string& case_csv_dir = "");

/// Shard k of n (1 <= k <= n) holds the cases [floor((k-1) cases / n), floor(k cases / n)).
std::vector<long> shard_cases(const Campaign& c, int k, int n);
std::string journal_path(const Campaign& c, const std::string& dir, int k, int n);
std::string journal_header(const Campaign& c, int k, int n);
std::string journal_line(const CaseResult& r);

/// Reads a journal; every ok case's envelope goes into `env` (the returned results keep none). `valid_bytes` is
/// the length of its complete lines (a resumed run truncates the file there). Throws DataError for a journal of
/// another campaign or shard, or a malformed complete line.
std::vector<CaseResult> read_journal(const Campaign& c, const std::string& path, int k, int n, Envelope& env,
                                     long* valid_bytes = nullptr);

/// The three output files' text: NAME.cases.csv, NAME.campaign.json, NAME.envelope.csv. `results` must hold
/// every case once (any order).
struct CampaignFiles {
  std::string cases_csv, campaign_json, envelope_csv;
};
CampaignFiles campaign_files(const Campaign& c, std::vector<CaseResult> results, const Envelope& env,
                             const std::string& version);
/// The campaign.json text (src/config/campaign.cpp): statistics and success rates of sorted `results`.
std::string campaign_json(const Campaign& c, const std::vector<CaseResult>& results, const std::string& version);

}  // namespace adcs
