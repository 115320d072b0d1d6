#include "sim/campaign/campaign.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sim/campaign/progress.hpp"
#include "sim/dz/commands.hpp"

namespace fs = std::filesystem;

namespace dz::sim {
namespace {

constexpr const char* kManifest = "campaign.json";

// An output folder being written: OUT.partial-<pid>, renamed onto OUT by commit(), removed otherwise.
class PartialDir {
 public:
  explicit PartialDir(const std::string& out) : out_(out) {
    if (out.empty()) throw cli::UsageError("--out DIR is required");
    std::error_code ec;
    if (fs::exists(out, ec)) {
      if (!fs::is_directory(out, ec))
        throw cli::UsageError("--out '" + out + "' exists and is not a directory");
      if (!fs::is_empty(out, ec) && !fs::exists(fs::path(out) / kManifest, ec))
        throw cli::UsageError("refusing to replace '" + out +
                              "': not empty and not a dz sim output (no campaign.json)");
    }
    const fs::path parent = fs::absolute(fs::path(out)).parent_path();
    fs::create_directories(parent, ec);
    if (ec) throw cli::UsageError("cannot create '" + parent.string() + "': " + ec.message());
    tmp_ = out + ".partial-" + std::to_string(getpid());
    fs::remove_all(tmp_, ec);
    if (!fs::create_directory(tmp_, ec) || ec)
      throw cli::UsageError("cannot create '" + tmp_ + "': " + ec.message());
  }
  ~PartialDir() {
    if (!committed_) {
      std::error_code ec;
      fs::remove_all(tmp_, ec);
    }
  }
  const std::string& path() const { return tmp_; }
  void commit() {
    std::error_code ec;
    fs::remove_all(out_, ec);
    fs::rename(tmp_, out_, ec);
    if (ec) throw std::runtime_error("cannot rename '" + tmp_ + "' to '" + out_ + "': " + ec.message());
    committed_ = true;
  }

 private:
  std::string out_, tmp_;
  bool committed_{false};
};

void check_cell(const std::string& c) {
  if (c.find_first_of(",\"\n\r") != std::string::npos)
    throw std::runtime_error("CSV cell with a separator: '" + c + "'");
}

std::string header_line(const TableSpec& t) {
  std::string h = "run";
  for (const auto& c : t.columns) h += "," + c;
  return h;
}

void write_tables(const std::vector<CampaignTable>& tables, const std::string& dir) {
  for (const auto& t : tables) {
    std::string s = header_line(t.spec) + "\n";
    for (const auto& [run, cells] : t.rows) {
      if (cells.size() != t.spec.columns.size())
        throw std::runtime_error("table " + t.spec.name + ": row of run " + std::to_string(run) +
                                 " has " + std::to_string(cells.size()) + " cells");
      s += std::to_string(run);
      for (const auto& c : cells) { check_cell(c); s += "," + c; }
      s += "\n";
    }
    write_text(dir, t.spec.name + ".csv", s);
  }
}

Json slice_json(const std::string& kind, long a, long b, long i, long n) {
  Json s = Json::object();
  s["kind"] = kind;
  if (kind != "all") { s["first"] = a; s["end"] = b; }
  if (kind == "shard") { s["index"] = i; s["count"] = n; }
  return s;
}

void write_manifest(const std::string& dir, const CampaignData& d, const Json& slice) {
  nlohmann::ordered_json m;
  m["study"] = d.study;
  m["seed"] = d.seed;
  m["runs"] = d.runs;
  m["config"] = d.config;
  m["slice"] = slice;
  write_text(dir, kManifest, m.dump(2) + "\n");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') { out.push_back(cur); cur.clear(); } else { cur += ch; }
  }
  out.push_back(cur);
  return out;
}

bool parse_long(const std::string& s, long& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || end == s.c_str() || *end != '\0') return false;
  v = x;
  return true;
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("", "cannot read '" + path + "'");
  try {
    return Json::parse(in);
  } catch (const std::exception&) {
    throw InputError("", "'" + path + "' is not valid JSON");
  }
}

// Reads one table of a slice; rows must lie in [first, end).
void read_table(const std::string& dir, CampaignTable& t, long first, long end) {
  const std::string path = (fs::path(dir) / (t.spec.name + ".csv")).string();
  std::ifstream in(path);
  if (!in) throw InputError("", "cannot read '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || line != header_line(t.spec))
    throw InputError("", "'" + path + "': header does not match the study's table");
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    std::vector<std::string> cells = split(line);
    long run = 0;
    if (cells.size() != t.spec.columns.size() + 1 || !parse_long(cells[0], run) || run < first ||
        run >= end)
      throw InputError("", "'" + path + "' line " + std::to_string(lineno) +
                               ": malformed row or run outside the slice");
    cells.erase(cells.begin());
    t.rows.emplace_back(run, std::move(cells));
  }
}

void finalize_complete(const Study& study, const CampaignData& data, PartialDir& dir, bool plots) {
  write_tables(data.tables, dir.path());
  write_manifest(dir.path(), data, slice_json("all", 0, data.runs, 0, 0));
  // Summary and report from the data as written (merge goes through the same path).
  if (study.finalize) study.finalize(data, dir.path(), plots);
  dir.commit();
}

}  // namespace

int TableSpec::column(const std::string& c) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == c) return int(i);
  throw std::runtime_error("table " + name + " has no column " + c);
}

double CampaignTable::num(std::size_t row, const std::string& col) const {
  const std::string& s = rows.at(row).second.at(std::size_t(spec.column(col)));
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0')
    throw InputError("", "table " + spec.name + " column " + col + ": not a number '" + s + "'");
  return v;
}

const CampaignTable& CampaignData::table(const std::string& name) const {
  for (const auto& t : tables)
    if (t.spec.name == name) return t;
  throw std::runtime_error("no table " + name);
}

std::string cell(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}
std::string cell(long v) { return std::to_string(v); }

void write_text(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = (fs::path(dir) / name).string();
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

void run_plot_script(const std::string& script, const std::string& dir) {
  const char* env = std::getenv("DZ_PLOTS_DIR");
#ifdef DZ_PLOTS_DIR_DEFAULT
  const std::string folder = env != nullptr ? env : DZ_PLOTS_DIR_DEFAULT;
#else
  const std::string folder = env != nullptr ? env : "sim/plots";
#endif
  const std::string py = (fs::path(folder) / script).string();
  std::error_code ec;
  if (!fs::exists("/usr/bin/python3", ec) || !fs::exists(py, ec)) {
    std::fprintf(stderr, "dz: warning: plots skipped (/usr/bin/python3 or %s missing)\n", py.c_str());
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + py + "' '" + dir + "'";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "dz: warning: plot script %s failed (is python3-matplotlib installed?)\n",
                 script.c_str());
}

bool parse_shard(const std::string& s, long& i, long& n) {
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) return false;
  if (!parse_long(s.substr(0, slash), i) || !parse_long(s.substr(slash + 1), n)) return false;
  return n >= 1 && i >= 1 && i <= n;
}

int run_campaign(const Study& study, const CampaignOptions& opt) {
  if (opt.runs < 1) throw cli::UsageError("--runs must be >= 1");
  if (opt.only >= 0 && opt.shard_n > 0) throw cli::UsageError("--only and --shard exclude each other");
  if (opt.only >= opt.runs)
    throw cli::UsageError("--only " + std::to_string(opt.only) + " is not a run index (0.." +
                          std::to_string(opt.runs - 1) + ")");
  if (opt.jobs < 1) throw cli::UsageError("--jobs must be >= 1");
  long first = 0, end = opt.runs;
  std::string kind = "all";
  if (opt.only >= 0) { first = opt.only; end = opt.only + 1; kind = "only"; }
  if (opt.shard_n > 0) {
    first = (opt.shard_i - 1) * opt.runs / opt.shard_n;
    end = opt.shard_i * opt.runs / opt.shard_n;
    kind = "shard";
  }
  PartialDir dir(opt.out);
  const long n = end - first;
  std::vector<RunOutput> results(std::size_t(std::max(0L, n)));
  std::atomic<long> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::string error;
  std::mutex error_mu;
  auto worker = [&] {
    for (;;) {
      const long pos = next.fetch_add(1);
      if (pos >= n || failed.load()) return;
      try {
        RunRng rng(opt.seed, std::uint64_t(first + pos));
        results[std::size_t(pos)] = study.run(first + pos, rng);
        if (results[std::size_t(pos)].tables.size() != study.tables.size())
          throw std::runtime_error("run returned the wrong number of tables");
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lk(error_mu);
        if (!failed.exchange(true)) error = "run " + std::to_string(first + pos) + ": " + e.what();
        return;
      }
      done.fetch_add(1);
    }
  };
  Progress progress("dz sim " + study.name, n, opt.quiet);
  const unsigned jobs = unsigned(std::min<long>(long(opt.jobs), std::max(1L, n)));
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
  while (done.load() < n && !failed.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    progress.update(done.load());
  }
  for (auto& t : pool) t.join();
  if (failed.load()) throw std::runtime_error(error);
  progress.finish(done.load());

  CampaignData data;
  data.study = study.name;
  data.seed = opt.seed;
  data.runs = opt.runs;
  data.config = study.config;
  for (std::size_t t = 0; t < study.tables.size(); ++t) {
    CampaignTable tab;
    tab.spec = study.tables[t];
    for (long pos = 0; pos < n; ++pos)
      for (auto& row : results[std::size_t(pos)].tables[t]) tab.rows.emplace_back(first + pos, row);
    data.tables.push_back(std::move(tab));
  }
  if (kind == "all") {
    // Round-trip through the CSV text so that summary.json is computed from exactly what a merge
    // reads back (cells are the formatted strings already).
    finalize_complete(study, data, dir, opt.plots);
  } else {
    write_tables(data.tables, dir.path());
    write_manifest(dir.path(), data, slice_json(kind, first, end, opt.shard_i, opt.shard_n));
    dir.commit();
  }
  return 0;
}

int merge_campaign(const std::vector<std::string>& dirs, const std::string& out, bool plots,
                   const std::function<Study(const std::string&, const Json&)>& study_for) {
  if (dirs.empty()) throw cli::UsageError("merge needs at least one slice directory");
  struct Slice { std::string dir; long first, end; };
  std::vector<Slice> slices;
  Json ref;
  for (const auto& d : dirs) {
    const std::string mpath = (fs::path(d) / kManifest).string();
    const Json m = read_json_file(mpath);
    try {
      const Json key = {m.at("study"), m.at("seed"), m.at("runs"), m.at("config")};
      if (ref.is_null()) ref = key;
      else if (key != ref)
        throw InputError("", "'" + mpath + "': study, seed, runs or options differ from '" +
                                 dirs.front() + "'");
      const std::string kind = m.at("slice").at("kind").get<std::string>();
      const long runs = m.at("runs").get<long>();
      if (kind == "all") slices.push_back({d, 0, runs});
      else slices.push_back({d, m.at("slice").at("first").get<long>(), m.at("slice").at("end").get<long>()});
    } catch (const nlohmann::json::exception&) {
      throw InputError("", "'" + mpath + "' is not a dz sim campaign manifest");
    }
  }
  const std::string name = ref[0].get<std::string>();
  const long runs = ref[2].get<long>();
  Study study = study_for(name, ref[3]);
  std::sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.first < b.first; });
  long covered = 0;
  for (const auto& s : slices) {
    if (s.first == s.end) continue;  // an empty shard (more shards than runs)
    if (s.first < covered)
      throw InputError("", "'" + s.dir + "' overlaps another slice (runs from " + std::to_string(s.first) + ")");
    if (s.first > covered)
      throw InputError("", "runs " + std::to_string(covered) + ".." + std::to_string(s.first - 1) +
                               " are missing (no slice given covers them)");
    covered = s.end;
  }
  if (covered != runs)
    throw InputError("", "runs " + std::to_string(covered) + ".." + std::to_string(runs - 1) +
                             " are missing (no slice given covers them)");
  PartialDir dir(out);
  CampaignData data;
  data.study = name;
  data.seed = ref[1].get<std::uint64_t>();
  data.runs = runs;
  data.config = ref[3];
  for (const auto& spec : study.tables) {
    CampaignTable tab;
    tab.spec = spec;
    for (const auto& s : slices) read_table(s.dir, tab, s.first, s.end);
    std::stable_sort(tab.rows.begin(), tab.rows.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    data.tables.push_back(std::move(tab));
  }
  // The first table holds exactly one row per run: a truncated slice is caught here.
  const auto& first_rows = data.tables.front().rows;
  for (long k = 0; k < runs; ++k)
    if (std::size_t(k) >= first_rows.size() || first_rows[std::size_t(k)].first != k)
      throw InputError("", "table " + data.tables.front().spec.name + ": run " + std::to_string(k) +
                               " missing or repeated in the slices given");
  if (first_rows.size() != std::size_t(runs))
    throw InputError("", "table " + data.tables.front().spec.name + ": more rows than runs");
  finalize_complete(study, data, dir, plots);
  return 0;
}

}  // namespace dz::sim
