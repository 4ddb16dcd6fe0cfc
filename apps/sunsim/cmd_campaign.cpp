// cmd_campaign.cpp — `sunsim campaign --config FILE`: a Monte Carlo campaign or parameter sweep on all cores, a
// shard of it (--shard K/N), the merge of the shards (--merge), one case's config (--case K --print-config), or an
// sbatch script running it on a Slurm cluster (--emit-slurm). `sunsim campaign merge DIR --config FILE` is
// `--merge --output-dir DIR` (a journal holds the campaign's fingerprint, not its text: --config is needed).
// The cases and their outputs are the library's (campaign.hpp, campaign_run.hpp); here: arguments, progress,
// signals, files.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <thread>

#include "adcs/campaign.hpp"
#include "adcs/campaign_run.hpp"
#include "adcs/error.hpp"
#include "adcs/output.hpp"
#include "commands.hpp"

namespace sunsim {
namespace {

struct CampaignOpts {
  std::string config, output_dir, shard;
  CLI::Option* output_dir_opt = nullptr;
  int jobs = 0;
  long case_index = -1;
  bool print_config = false, merge = false, emit_slurm = false, environment_thread = false;
  int shards = 4, cpus_per_task = 2;
  std::string sunsim_path;
  CLI::App* merge_sub = nullptr;  // `sunsim campaign merge DIR`: --merge with DIR as the output folder
  std::string merge_dir;
};

/// mkdir of the last folder only (as `sunsim run`).
void ensure_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec)) throw adcs::IoError("output folder \"" + dir + "\" exists and is not a folder");
  fs::path parent = fs::path(dir).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw adcs::IoError("output folder \"" + dir + "\": its parent \"" + parent.string() +
                        "\" does not exist (sunsim creates only the last folder of the path)");
  if (!fs::create_directory(dir, ec) && !fs::is_directory(dir, ec))
    throw adcs::IoError("output folder \"" + dir + "\" cannot be created: " + ec.message());
}

std::string quote(const std::string& s) {  // for sh: '...' with ' as '\''
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

struct CampaignProgress {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  const adcs::Campaign* c = nullptr;
  std::FILE* journal = nullptr;
  std::string journal_path;
  adcs::Envelope* env = nullptr;
  std::vector<adcs::CaseResult>* results = nullptr;
  long done = 0, todo = 0, failed = 0;
  bool tty = false, verbose = false;
};

void on_case(adcs::CaseResult&& r, void* user) {
  auto* p = static_cast<CampaignProgress*>(user);
  const std::string line = adcs::journal_line(r);
  if (std::fwrite(line.data(), 1, line.size(), p->journal) != line.size() || std::fflush(p->journal) != 0)
    throw adcs::IoError("journal \"" + p->journal_path + "\" cannot be written");
  ++p->done;
  if (r.status != "ok") {
    ++p->failed;
    if (p->verbose)
      std::fprintf(stderr, "%scase %ld: %s: %s\n", p->tty ? "\r" : "", r.index, r.status.c_str(), r.message.c_str());
  }
  if (r.status == "ok") p->env->add(r.envelope);
  r.envelope.clear();
  r.envelope.shrink_to_fit();
  p->results->push_back(std::move(r));
  if (p->tty) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - p->start).count();
    const double frac = p->todo ? static_cast<double>(p->done) / p->todo : 1.0;
    const double rem = p->done ? el * (1 - frac) / frac : 0;
    const int width = 30, fill = static_cast<int>(frac * width + 0.5);
    std::fprintf(stderr, "\r%s [%.*s%*s] %ld/%ld cases, %ld failed  elapsed %6.1f s  remaining %6.1f s",
                 p->c->name.c_str(), fill, "##############################", width - fill, "", p->done, p->todo,
                 p->failed, el, rem);
    std::fflush(stderr);
  }
}

/// Writes the three outputs together (temporaries renamed at the end).
void write_outputs(const adcs::Campaign& c, std::vector<adcs::CaseResult> results, const adcs::Envelope& env,
                   const std::string& dir, const Context& ctx) {
  const adcs::CampaignFiles f = adcs::campaign_files(c, std::move(results), env, ctx.version);
  const std::string base = dir + "/" + c.name;
  adcs::AtomicFile a(base + ".cases.csv"), b(base + ".campaign.json"), e(base + ".envelope.csv");
  a.write(f.cases_csv);
  b.write(f.campaign_json);
  e.write(f.envelope_csv);
  a.commit();
  b.commit();
  e.commit();
  if (!ctx.quiet)
    std::fprintf(stderr, "%s: %ld cases; outputs: %s.cases.csv, %s.campaign.json, %s.envelope.csv\n", c.name.c_str(),
                 c.cases, base.c_str(), base.c_str(), base.c_str());
}

void emit_slurm(const adcs::Campaign& c, const CampaignOpts& o, const std::string& dir, const Context& ctx) {
  namespace fs = std::filesystem;
  if (o.shards < 1 || o.shards > 100000)
    throw adcs::ConfigError("--shards " + std::to_string(o.shards) + " is not allowed; must be in [1, 100000]");
  if (o.cpus_per_task < 1 || o.cpus_per_task > 1024)
    throw adcs::ConfigError("--cpus-per-task " + std::to_string(o.cpus_per_task) +
                            " is not allowed; must be in [1, 1024]");
  std::string exe = o.sunsim_path;
  if (exe.empty()) exe = fs::read_symlink("/proc/self/exe").string();
  const std::string cfg = fs::absolute(o.config).lexically_normal().string();
  const std::string out = fs::absolute(dir).lexically_normal().string();
  const std::string n = std::to_string(o.shards), cpus = std::to_string(o.cpus_per_task);
  const std::string log = out + "/" + c.name;
  std::cout
      << "#!/bin/bash\n"
      << "# Campaign \"" << c.name << "\" (" << c.cases << " cases) on Slurm, emitted by sunsim " << ctx.version
      << ":\n"
      << "# a job array of " << n << " shard tasks (" << cpus << " CPUs each), then a merge job that runs once\n"
      << "# every task has succeeded (--dependency=afterok on the array). Submit with:  bash THIS_FILE\n"
      << "# (which calls sbatch for both). The campaign file, the output folder and sunsim must be on a\n"
      << "# filesystem shared by the nodes, at the same paths. A resubmitted array resumes its journals.\n"
      << "#SBATCH --job-name=" << c.name << "\n"
      << "#SBATCH --array=1-" << n << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=" << cpus << "\n"
      << "#SBATCH --output=" << log << ".slurm-%A_%a.out\n"
      << "set -euo pipefail\n"
      << "sunsim=" << quote(exe) << "\n"
      << "config=" << quote(cfg) << "\n"
      << "out=" << quote(out) << "\n"
      << "if [ -z \"${SLURM_ARRAY_TASK_ID:-}\" ]; then\n"
      << "  array=$(sbatch --parsable \"$0\")\n"
      << "  array=${array%%;*}\n"
      << "  merge=$(sbatch --parsable --dependency=afterok:\"$array\" --job-name=" << c.name << "-merge \\\n"
      << "    --ntasks=1 --cpus-per-task=1 --output=" << quote(log + ".slurm-merge-%j.out") << " \\\n"
      << "    --wrap=\"$(printf '%q ' \"$sunsim\" campaign --config \"$config\" --merge --output-dir \"$out\")\")\n"
      << "  echo \"$array $merge\"\n"
      << "  exit 0\n"
      << "fi\n"
      << "exec \"$sunsim\" campaign --config \"$config\" --shard \"$SLURM_ARRAY_TASK_ID/" << n << "\" --jobs "
      << cpus << " --output-dir \"$out\" -q\n";
}

void execute(CampaignOpts o, Context& ctx) {
  const bool merge_form = o.merge_sub && o.merge_sub->parsed();
  if (o.config.empty())  // a usage error (exit 2), as CLI11's own required options
    throw CLI::RequiredError(merge_form ? "--config FILE (the campaign whose shards DIR holds: a journal keeps its "
                                          "fingerprint, not its text)"
                                        : "--config FILE (the campaign file)");
  if (merge_form) {
    if (o.output_dir_opt && o.output_dir_opt->count() && o.output_dir != o.merge_dir)
      throw adcs::ConfigError("campaign merge " + o.merge_dir + ": --output-dir \"" + o.output_dir +
                              "\" is another folder; the merge writes where the journals are (give DIR only)");
    if (o.shard.size() || o.print_config || o.case_index >= 0 || o.emit_slurm)
      throw adcs::ConfigError("campaign merge: --shard, --case, --print-config and --emit-slurm are not allowed with "
                              "merge");
    o.merge = true;
  }
  const adcs::Campaign c = adcs::load_campaign(o.config, ctx.data_dir);
  const std::string dir =
      merge_form ? o.merge_dir : o.output_dir_opt && o.output_dir_opt->count() ? o.output_dir : c.output_dir;
  if (o.print_config || o.case_index >= 0) {
    if (o.case_index < 0) {
      std::cout << c.base.resolved_json;
      return;
    }
    const adcs::CaseSpec spec = adcs::case_spec(c, o.case_index);
    std::cout << adcs::case_config(c, spec).resolved_json;  // --case K (--print-config)
    return;
  }
  if (o.emit_slurm) {
    emit_slurm(c, o, dir, ctx);
    return;
  }
  if (o.merge && !std::filesystem::is_directory(dir))  // nothing to merge: no folder made
    throw adcs::DataError("--merge: the folder \"" + dir + "\" of the shards' journals does not exist");
  ensure_dir(dir);
  adcs::Envelope env(c.base.scenario.duration, c.outputs.envelope_bins);
  std::vector<adcs::CaseResult> results;
  if (o.merge) {  // every shard's journal, complete
    const std::regex pat(std::regex_replace(c.name, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                         R"(\.shard-([0-9]+)-of-([0-9]+)\.journal)");
    int n = 0;
    std::vector<int> found;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      std::smatch m;
      const std::string fname = e.path().filename().string();
      if (!std::regex_match(fname, m, pat)) continue;
      const int k = std::stoi(m[1]), nn = std::stoi(m[2]);
      if (n && nn != n)
        throw adcs::DataError("--merge: " + dir + " holds journals of two shard splits (of " + std::to_string(n) +
                              " and of " + std::to_string(nn) + "); keep one");
      n = nn;
      found.push_back(k);
    }
    if (n == 0) throw adcs::DataError("--merge: no " + c.name + ".shard-K-of-N.journal in " + dir);
    for (int k = 1; k <= n; ++k) {
      if (std::find(found.begin(), found.end(), k) == found.end())
        throw adcs::DataError("--merge: shard " + std::to_string(k) + " of " + std::to_string(n) + " is missing (" +
                              adcs::journal_path(c, dir, k, n) + ")");
      auto part = adcs::read_journal(c, adcs::journal_path(c, dir, k, n), k, n, env);
      const auto want = adcs::shard_cases(c, k, n);
      if (part.size() != want.size())
        throw adcs::DataError("--merge: shard " + std::to_string(k) + " of " + std::to_string(n) + " has " +
                              std::to_string(part.size()) + " of its " + std::to_string(want.size()) +
                              " cases; run it again to finish it");
      for (auto& r : part) results.push_back(std::move(r));
    }
    write_outputs(c, std::move(results), env, dir, ctx);
    return;
  }

  int k = 1, n = 1;
  if (!o.shard.empty()) {
    const std::regex kn(R"(([0-9]{1,6})/([0-9]{1,6}))");
    std::smatch m;
    if (!std::regex_match(o.shard, m, kn))
      throw adcs::ConfigError("--shard \"" + o.shard + "\" is not allowed; must be K/N with 1 <= K <= N");
    k = std::stoi(m[1]);
    n = std::stoi(m[2]);
  }
  const std::vector<long> mine = adcs::shard_cases(c, k, n);
  const std::string jpath = adcs::journal_path(c, dir, k, n);
  long valid = 0;
  results = adcs::read_journal(c, jpath, k, n, env, &valid);  // resume: the cases done before
  std::vector<char> done(static_cast<std::size_t>(c.cases), 0);
  for (const auto& r : results) done[static_cast<std::size_t>(r.index)] = 1;
  std::vector<long> todo;
  for (const long i : mine)
    if (!done[static_cast<std::size_t>(i)]) todo.push_back(i);
  // the journal: cut after its last complete line (a killed run may have left half a line), header if new
  if (valid == 0) {
    adcs::AtomicFile h(jpath);
    h.write(adcs::journal_header(c, k, n));
    h.commit();
  } else if (::truncate(jpath.c_str(), valid) != 0) {
    throw adcs::IoError("journal \"" + jpath + "\" cannot be truncated to its complete lines");
  }
  std::FILE* jf = std::fopen(jpath.c_str(), "ab");
  if (!jf) throw adcs::IoError("journal \"" + jpath + "\" cannot be opened for appending");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> jclose(jf, std::fclose);

  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  CampaignProgress p;
  p.c = &c;
  p.journal = jf;
  p.journal_path = jpath;
  p.env = &env;
  p.results = &results;
  p.todo = static_cast<long>(todo.size());
  p.tty = !ctx.quiet && ::isatty(STDERR_FILENO);
  p.verbose = ctx.verbose;
  if (!ctx.quiet && !results.empty())
    std::fprintf(stderr, "%s: resuming: %zu cases done before, %zu to run\n", c.name.c_str(), results.size(),
                 todo.size());
  catch_stop_signals();
  adcs::RunOptions ropt;
  ropt.stop = &g_stop;
  ropt.environment_ahead = o.environment_thread;
  adcs::IgrfCache igrf;
  const std::string csv_dir = c.outputs.case_csv ? dir + "/" + c.name + ".cases" : "";
  if (!csv_dir.empty()) ensure_dir(csv_dir);
  try {
    adcs::run_cases(c, todo, jobs, igrf, ropt, on_case, &p, csv_dir);
  } catch (const adcs::Interrupted&) {
    if (p.tty) std::fputc('\n', stderr);
    ctx.stop_signal = g_stop ? g_stop : SIGINT;
    throw adcs::Interrupted(std::string(g_stop == SIGTERM ? "SIGTERM" : "SIGINT") + ": " +
                            std::to_string(results.size()) + " of " + std::to_string(mine.size()) +
                            " cases done, kept in " + jpath + " (the same command runs the rest)");
  }
  if (p.tty) std::fprintf(stderr, "\r%*s\r", 110, "");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.start).count();
  if (!ctx.quiet)
    std::fprintf(stderr, "%s: %ld cases run in %.1f s wall on %d jobs (%ld failed)\n", c.name.c_str(), p.done, wall,
                 jobs, p.failed);
  if (n > 1) {
    if (!ctx.quiet)
      std::fprintf(stderr, "%s: shard %d/%d complete (%s); combine the shards with --merge\n", c.name.c_str(), k, n,
                   jpath.c_str());
    return;
  }
  write_outputs(c, std::move(results), env, dir, ctx);
}

}  // namespace

void add_campaign_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<CampaignOpts>();
  CLI::App* sub = app.add_subcommand(
      "campaign", "Run a Monte Carlo campaign or parameter sweep (a JSON campaign file), a shard of it, or its merge");
  sub->add_option("-c,--config", o->config,
                  "Campaign file (JSON), required; see configs/campaign_*.json and the README")
      ->check(CLI::ExistingFile);
  sub->add_option("-j,--jobs", o->jobs, "Cases run at once (default: every core); each case runs on one thread")
      ->check(CLI::Range(1, 4096));
  o->output_dir_opt = sub->add_option("-o,--output-dir", o->output_dir,
                                      "Output folder (default: the campaign's output_dir); created if its parent exists");
  sub->add_option("--shard", o->shard, "Run shard K of N only (K/N, 1 <= K <= N) and write its journal");
  sub->add_flag("--merge", o->merge, "Combine the shards' journals in the output folder into the campaign's outputs");
  sub->add_option("--case", o->case_index, "With --print-config: case K's run config")->check(CLI::NonNegativeNumber);
  sub->add_flag("--print-config", o->print_config, "Print the resolved run config of --case K (of the base without)");
  sub->add_flag("--emit-slurm", o->emit_slurm, "Print a Slurm script: a job array of --shards tasks, then the merge");
  sub->add_option("--shards", o->shards, "With --emit-slurm: shard tasks (default 4)");
  sub->add_option("--cpus-per-task", o->cpus_per_task, "With --emit-slurm: CPUs (= --jobs) of each task (default 2)");
  sub->add_option("--sunsim", o->sunsim_path, "With --emit-slurm: the sunsim the nodes run (default: this one)");
  sub->add_flag("--environment-thread", o->environment_thread,
                "Each case computes its environment ahead on threads of its own, as `sunsim run` does (default: one "
                "thread per case, measured faster with every core busy)");
  o->merge_sub = sub->add_subcommand(
      "merge", "Combine the shards' journals in DIR into the campaign's outputs there (as --merge -o DIR); needs "
               "the campaign's --config FILE (a journal records its fingerprint, not the campaign)");
  o->merge_sub->add_option("DIR", o->merge_dir, "The folder holding NAME.shard-K-of-N.journal, K = 1..N")
      ->required()
      ->check(CLI::ExistingDirectory);
  o->merge_sub->fallthrough();  // `sunsim campaign merge DIR --config FILE`: --config is the campaign's option
  o->merge_sub->footer("Usage: sunsim campaign merge DIR --config FILE   (the same as: sunsim campaign --config "
                       "FILE --merge --output-dir DIR)");
  sub->require_subcommand(0, 1);
  sub->callback([o, &ctx] { execute(*o, ctx); });
}

}  // namespace sunsim
