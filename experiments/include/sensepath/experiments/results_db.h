#pragma once
// The results database of `sensepath experiment`: SQLite, one row per run in table `runs`. Like
// OMPL's benchmark databases it records what was run (scenario, planner, options, step, seed,
// limits, the memory limit the run really got), what came out (status, length, times, counts,
// the path's JSON) and where (code version, host, CPU). The run key, a hash of the run's inputs
// independent of the config that listed it, is UNIQUE: re-running skips finished runs, shard
// databases merge with INSERT OR IGNORE. WAL mode, one transaction per run: a SIGKILL loses only
// the runs in flight.
//
// Opening checks the file before anything is written: SQLite's integrity check (a corrupt file
// is refused with SQLite's own words), the schema version (PRAGMA user_version; a database of
// a newer sensepath is refused, never rewritten), and that an existing SQLite file holds a
// `runs` table (a foreign database is refused). Read-only opening (`report`) writes nothing.
//
// Sweeps that ask for a lower bound (config `bound:`) also fill `bounds`, one row per scenario
// and bound setting (its key, a hash of the scenario's content, the bound's options and time
// limit, is UNIQUE), and `progress`, the bound's lower and upper bound against time, as OMPL's
// `progress` table; a bound and its progress are committed together. A run's `lower_bound` is
// the largest stored bound of its scenario's content and its `gap` is length / lower_bound - 1:
// both are derived when reading, never stored, so a bound computed later applies to every run.

#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

struct sqlite3;

namespace sensepath::experiments {

/// One row of `runs`.
struct RunRow {
  std::string run_key;
  std::string experiment;
  std::string scenario_id;
  std::string scenario_hash;
  std::string scenario_json;
  std::string planner;
  std::string label;
  std::string options;  ///< canonical JSON of the key=value options the config gave
  std::string all_options;  ///< every option of the planner with its value (defaults filled in)
  double step_rad = 0.0;
  int targets = 0;
  int64_t seed = 0;
  double time_limit_s = 0.0;  ///< 0 = none
  int64_t node_limit = 0;     ///< 0 = none
  /// The tree-memory limit this run got, MiB: the config's, or its share of the default
  /// (DefaultMemoryLimitMb() / jobs). Part of the run key.
  double memory_limit_mb = 0.0;
  std::string status;
  std::string message;
  bool senses_all = false;
  double length = 0.0;
  double length_rt = 0.0;
  double wall_s = 0.0;
  double time_to_best_s = 0.0;
  int64_t nodes_expanded = 0;
  int64_t peak_nodes = 0;
  int64_t evaluations = 0;
  int64_t iterations = 0;
  std::string path_json;
  std::string code_version;
  std::string hostname;
  std::string cpu;
  std::string finished_at;  ///< UTC, ISO 8601
  // Derived on reading (ForEachDerivedColumn), NaN when no bound of the scenario is stored.
  double lower_bound = std::numeric_limits<double>::quiet_NaN();  ///< the largest stored bound
  double gap = std::numeric_limits<double>::quiet_NaN();  ///< RelativeGap(length, lower_bound)
};

/// The one list of the columns of `runs`, in order: calls f(name, field) for every column with
/// the field of `row` (std::string, double, int64_t, int or bool). The schema, inserts, reads, merges and
/// `report --runs` are all built from it.
template <class Row, class F>
void ForEachColumn(Row& r, F&& f) {
  f("run_key", r.run_key); f("experiment", r.experiment); f("scenario_id", r.scenario_id);
  f("scenario_hash", r.scenario_hash); f("scenario_json", r.scenario_json);
  f("planner", r.planner); f("label", r.label); f("options", r.options);
  f("all_options", r.all_options); f("step_rad", r.step_rad); f("targets", r.targets);
  f("seed", r.seed); f("time_limit_s", r.time_limit_s); f("node_limit", r.node_limit);
  f("memory_limit_mb", r.memory_limit_mb); f("status", r.status); f("message", r.message);
  f("senses_all", r.senses_all); f("length", r.length); f("length_rt", r.length_rt);
  f("wall_s", r.wall_s); f("time_to_best_s", r.time_to_best_s);
  f("nodes_expanded", r.nodes_expanded); f("peak_nodes", r.peak_nodes);
  f("evaluations", r.evaluations); f("iterations", r.iterations); f("path_json", r.path_json);
  f("code_version", r.code_version); f("hostname", r.hostname); f("cpu", r.cpu);
  f("finished_at", r.finished_at);
}

/// The columns of a run derived on reading from `bounds` (not stored in `runs`).
template <class Row, class F>
void ForEachDerivedColumn(Row& r, F&& f) {
  f("lower_bound", r.lower_bound); f("gap", r.gap);
}
/// Every column a reader of runs sees (`report --runs`, Python's load_runs): stored, then derived.
template <class Row, class F>
void ForEachReadColumn(Row& r, F&& f) {
  ForEachColumn(r, f);
  ForEachDerivedColumn(r, f);
}

/// One row of `bounds`: a certified lower bound of one scenario (bounds/tour_bound.h).
struct BoundRow {
  std::string bound_key;  ///< BoundKey()
  std::string experiment;
  std::string scenario_id;
  std::string scenario_hash;
  std::string options;     ///< every TourBoundOptions key with its value, canonical JSON
  double time_limit_s = 0.0;  ///< 0 = none
  std::string status;      ///< TourBound::status
  std::string message;
  double lower_bound = 0.0;
  double lower_bound_rt = 0.0;
  /// The shortest length of the runs on this scenario stored when the bound started (what it
  /// refined against); infinity when there was none.
  double upper_bound = std::numeric_limits<double>::infinity();
  std::string upper_run_key;  ///< the run of upper_bound, "" if none
  int64_t rounds = 0;
  int64_t cells = 0;
  double wall_s = 0.0;
  std::string code_version;
  std::string hostname;
  std::string cpu;
  std::string finished_at;
};

template <class Row, class F>
void ForEachBoundColumn(Row& r, F&& f) {
  f("bound_key", r.bound_key); f("experiment", r.experiment); f("scenario_id", r.scenario_id);
  f("scenario_hash", r.scenario_hash); f("options", r.options);
  f("time_limit_s", r.time_limit_s); f("status", r.status); f("message", r.message);
  f("lower_bound", r.lower_bound); f("lower_bound_rt", r.lower_bound_rt);
  f("upper_bound", r.upper_bound); f("upper_run_key", r.upper_run_key); f("rounds", r.rounds);
  f("cells", r.cells); f("wall_s", r.wall_s); f("code_version", r.code_version);
  f("hostname", r.hostname); f("cpu", r.cpu); f("finished_at", r.finished_at);
}

/// One row of `progress`: the bound `bound_key` at `time_s` seconds after it started (one per
/// refinement round that raised it, TourBound::progress).
struct ProgressRow {
  std::string bound_key;
  std::string scenario_hash;
  double time_s = 0.0;
  double lower_bound = 0.0;
  double upper_bound = std::numeric_limits<double>::infinity();
};

template <class Row, class F>
void ForEachProgressColumn(Row& r, F&& f) {
  f("bound_key", r.bound_key); f("scenario_hash", r.scenario_hash); f("time_s", r.time_s);
  f("lower_bound", r.lower_bound); f("upper_bound", r.upper_bound);
}

/// The schema version this build writes (PRAGMA user_version): 1 `runs`; 2 added its column
/// memory_limit_mb; 3 added the tables `bounds` and `progress`. Databases of
/// older versions are upgraded in place when opened read-write (missing columns and tables
/// added, empty) and read as they are read-only (no bounds); newer ones are refused.
inline constexpr int kResultsSchemaVersion = 3;

class ResultsDb {
 public:
  enum class Mode { kReadWrite, kReadOnly };
  /// Opens the database (read-write creates it if missing); throws InputError, naming `flag`
  /// and the path, if it cannot be opened, is corrupt, foreign or of a newer schema.
  explicit ResultsDb(const std::string& path, Mode mode = Mode::kReadWrite,
                     const std::string& flag = "--db");
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  /// Run keys already stored.
  std::set<std::string> Keys() const;
  /// Inserts in its own transaction; a row whose key exists is ignored. Returns true if added.
  bool Insert(const RunRow& row);
  /// Every row, in the order stored, with its derived columns (lower_bound, gap).
  std::vector<RunRow> Rows() const;
  /// Copies every run and every bound (with its progress) of another database file whose key
  /// is not here yet, in one transaction; returns runs added. The input is opened read-only and
  /// checked as the constructor checks; its errors name it.
  int64_t MergeFrom(const std::string& path);

  /// Bound keys already stored.
  std::set<std::string> BoundKeys() const;
  /// Inserts a bound and its progress in one transaction; nothing when the key exists. Returns
  /// true if added.
  bool InsertBound(const BoundRow& bound, const std::vector<ProgressRow>& progress);
  /// Every bound, and every progress point, in the order stored (none in an older database).
  std::vector<BoundRow> Bounds() const;
  std::vector<ProgressRow> Progress() const;
  int64_t BoundCount() const;
  /// The shortest run that senses every target of the scenario with this content hash:
  /// its length (infinity when there is none) and key.
  double BestLength(const std::string& scenario_hash, std::string* run_key) const;
  int64_t Count() const;

 private:
  void Exec(const std::string& sql) const;
  void Check(Mode mode);
  bool HasTable(const std::string& name) const;
  template <class Table>
  void AddMissingColumns();
  // InsertBound without its own transaction (MergeFrom holds one).
  bool InsertBoundRows(const BoundRow& bound, const std::vector<ProgressRow>& progress);
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// The rows a report counts: of the runs of one label, scenario, step and seed that were run
/// again under another run key (other options, e.g. after an upgrade added an option with a
/// default), only the last stored; otherwise `rows` unchanged, in order. `superseded` (if
/// given) gets the number left out.
std::vector<RunRow> LatestRuns(const std::vector<RunRow>& rows, int64_t* superseded = nullptr);

/// Host name and CPU model ("unknown" when they cannot be read).
std::string HostName();
std::string CpuModel();
/// `git describe --always --dirty` of the source tree at configure time, or "unknown".
std::string CodeVersion();

}  // namespace sensepath::experiments
