// Campaign framework shared by every `dz sim` study (docs/sim-output.md).
//   Determinism : run k draws only from RunRng(seed, k); rows are written in run order, so the
//                 output is the same for any --jobs N and any sharding.
//   Slices      : all runs, --shard i/N (1-based, contiguous block [(i-1)R/N, iR/N)), --only K.
//                 A slice writes its CSVs and campaign.json but no summary.json / report.md:
//                 only a complete campaign (a run of all runs, or `dz sim merge`) has them.
//   Merge       : merge_campaign() checks that the slices agree (study, seed, runs, config) and
//                 partition [0, runs), concatenates the rows in run order and calls the same
//                 finalize as an unsharded run, so every CSV and summary.json are byte-identical.
//   Atomic      : everything is written into OUT.partial-<pid> and renamed to OUT at the end; a
//                 failure removes it. An existing OUT is replaced only if it is empty or a
//                 previous dz sim output (it holds campaign.json).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/campaign/rng.hpp"
#include "sim/lib/json_fields.hpp"

namespace dz::sim {

using CsvRow = std::vector<std::string>;  // the cells of one row, without the leading run index

struct TableSpec {
  std::string name;                  // file NAME.csv
  std::vector<std::string> columns;  // after the leading "run" column
  int column(const std::string& c) const;  // index into a CsvRow; throws if absent
};

struct RunOutput {
  std::vector<std::vector<CsvRow>> tables;  // tables[t]: the rows of this run in table t
};

struct CampaignTable {
  TableSpec spec;
  std::vector<std::pair<long, CsvRow>> rows;  // (run, cells), sorted by run, stable within a run
  double num(std::size_t row, const std::string& col) const;  // numeric cell
};

struct CampaignData {
  std::string study;
  std::uint64_t seed{0};
  long runs{0};
  Json config;  // the study's options
  std::vector<CampaignTable> tables;
  const CampaignTable& table(const std::string& name) const;
};

struct Study {
  std::string name;              // "part1", ...
  std::vector<TableSpec> tables; // per-run tables (written by the runs, merged by merge)
  Json config = Json::object();  // the study's own options, compared by merge
  // One run; must be thread-safe and depend only on (run, rng). Throw std::runtime_error on an
  // internal failure (the campaign then fails, exit 1, nothing is left behind).
  std::function<RunOutput(long run, RunRng& rng)> run;
  // From the complete data: summary.json, report.md, derived CSVs and plots into dir.
  std::function<void(const CampaignData& data, const std::string& dir, bool plots)> finalize;
};

struct CampaignOptions {
  std::string out;
  std::uint64_t seed{1};
  long runs{0};
  long only{-1};       // >= 0: this run alone
  unsigned jobs{1};    // worker threads
  long shard_i{0};     // 1-based; 0 = no sharding
  long shard_n{0};
  bool plots{true};
  bool quiet{false};   // no progress output
};

// Parses "i/N" (1 <= i <= N); throws UsageError-compatible std::invalid_argument with a message.
bool parse_shard(const std::string& s, long& i, long& n);

// Runs the campaign and writes opt.out; returns the exit status (0). Option errors throw
// cli::UsageError (exit 2) before anything is written.
int run_campaign(const Study& study, const CampaignOptions& opt);

// Merges slice outputs into out. study_for(name, config) rebuilds the study that wrote them
// (its tables and finalize). Bad inputs throw InputError (exit 2) naming the directory or file.
int merge_campaign(const std::vector<std::string>& dirs, const std::string& out, bool plots,
                   const std::function<Study(const std::string&, const Json&)>& study_for);

// Cell formatting used by every study (%.12g; integers as integers).
std::string cell(double v);
std::string cell(long v);

// Runs /usr/bin/python3 sim/plots/<script> <dir> (DZ_PLOTS_DIR overrides the script folder).
// A missing interpreter or matplotlib is a warning on stderr (the data stays valid).
void run_plot_script(const std::string& script, const std::string& dir);

// Writes text to dir/name (throws std::runtime_error on failure).
void write_text(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace dz::sim
