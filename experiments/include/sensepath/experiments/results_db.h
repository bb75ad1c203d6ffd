#pragma once
// The results database of `sensepath experiment`: SQLite, one row per run in table `runs`
// (schema in kRunsSchema). Like OMPL's benchmark databases it records what was run (scenario,
// planner, options, step, seed, limits), what came out (status, length, times, counts, the
// path's JSON) and where (code version, host, CPU). The run key, a hash of the run's inputs
// independent of the config that listed it, is UNIQUE: re-running skips finished runs, shard
// databases merge with INSERT OR IGNORE. WAL mode, one transaction per run: a SIGKILL loses only
// the runs in flight.

#include <cstdint>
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
  int64_t node_limit = 0;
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
};

class ResultsDb {
 public:
  /// Opens (creating if needed) the database; throws InputError if it cannot.
  explicit ResultsDb(const std::string& path);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  /// Run keys already stored.
  std::set<std::string> Keys() const;
  /// Inserts in its own transaction; a row whose key exists is ignored. Returns true if added.
  bool Insert(const RunRow& row);
  /// Every row, in the order stored.
  std::vector<RunRow> Rows() const;
  /// Copies every row of another database file whose key is not here yet; returns rows added.
  int64_t MergeFrom(const std::string& path);
  int64_t Count() const;

 private:
  void Exec(const std::string& sql) const;
  void AddMissingColumns();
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
