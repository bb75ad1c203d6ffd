#include "sensepath/experiments/results_db.h"

#include <sqlite3.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <cstdio>

#include "sensepath/core/error.h"
#include "sensepath_version.h"

namespace sensepath::experiments {

namespace {

constexpr const char* kRunsSchema = R"(
CREATE TABLE IF NOT EXISTS runs (
  run_key TEXT NOT NULL UNIQUE,
  experiment TEXT, scenario_id TEXT, scenario_hash TEXT, scenario_json TEXT,
  planner TEXT, label TEXT, options TEXT, all_options TEXT, step_rad REAL, targets INTEGER, seed INTEGER,
  time_limit_s REAL, node_limit INTEGER,
  status TEXT, message TEXT, senses_all INTEGER, length REAL, length_rt REAL,
  wall_s REAL, time_to_best_s REAL, nodes_expanded INTEGER, peak_nodes INTEGER,
  evaluations INTEGER, iterations INTEGER, path_json TEXT,
  code_version TEXT, hostname TEXT, cpu TEXT, finished_at TEXT);
CREATE INDEX IF NOT EXISTS runs_group ON runs(label, step_rad, targets);
)";

constexpr const char* kColumns =
    "run_key, experiment, scenario_id, scenario_hash, scenario_json, planner, label, options, "
    "all_options, "
    "step_rad, targets, seed, time_limit_s, node_limit, status, message, senses_all, length, "
    "length_rt, wall_s, time_to_best_s, nodes_expanded, peak_nodes, evaluations, iterations, "
    "path_json, code_version, hostname, cpu, finished_at";
constexpr int kColumnCount = 30;

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw InputError(std::string("results database: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  sqlite3_stmt* get() { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

std::string Text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace

ResultsDb::ResultsDb(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--db: cannot open results database '" + path + "': " + msg);
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    // WAL + synchronous=NORMAL: a commit survives the process being killed (not a power cut).
    Exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    Exec(kRunsSchema);
    AddMissingColumns();
  } catch (const InputError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--db: '" + path + "' is not a usable results database: " + e.what());
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

// A database written by an older sensepath lacks the newer columns: add them (empty), so old
// results stay usable and can be merged with new ones.
void ResultsDb::AddMissingColumns() {
  std::set<std::string> have;
  {
    Statement s(db_, "PRAGMA table_info(runs)");
    while (sqlite3_step(s.get()) == SQLITE_ROW) have.insert(Text(s.get(), 1));
  }
  std::string columns = kColumns;
  size_t start = 0;
  while (start < columns.size()) {
    size_t end = columns.find(',', start);
    if (end == std::string::npos) end = columns.size();
    std::string name = columns.substr(start, end - start);
    name.erase(0, name.find_first_not_of(' '));
    if (!name.empty() && !have.count(name)) Exec("ALTER TABLE runs ADD COLUMN " + name);
    start = end + 1;
  }
}

void ResultsDb::Exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw InputError("results database '" + path_ + "': " + msg);
  }
}

std::set<std::string> ResultsDb::Keys() const {
  Statement s(db_, "SELECT run_key FROM runs");
  std::set<std::string> keys;
  while (sqlite3_step(s.get()) == SQLITE_ROW) keys.insert(Text(s.get(), 0));
  return keys;
}

int64_t ResultsDb::Count() const {
  Statement s(db_, "SELECT count(*) FROM runs");
  return sqlite3_step(s.get()) == SQLITE_ROW ? sqlite3_column_int64(s.get(), 0) : 0;
}

bool ResultsDb::Insert(const RunRow& r) {
  std::string sql = std::string("INSERT OR IGNORE INTO runs (") + kColumns + ") VALUES (";
  for (int i = 0; i < kColumnCount; ++i) sql += i ? ",?" : "?";
  sql += ")";
  Statement s(db_, sql);
  sqlite3_stmt* st = s.get();
  int i = 0;
  auto text = [&](const std::string& v) { sqlite3_bind_text(st, ++i, v.c_str(), -1, SQLITE_TRANSIENT); };
  auto real = [&](double v) { sqlite3_bind_double(st, ++i, v); };
  auto integer = [&](int64_t v) { sqlite3_bind_int64(st, ++i, v); };
  text(r.run_key); text(r.experiment); text(r.scenario_id); text(r.scenario_hash);
  text(r.scenario_json); text(r.planner); text(r.label); text(r.options); text(r.all_options);
  real(r.step_rad); integer(r.targets); integer(r.seed); real(r.time_limit_s);
  integer(r.node_limit); text(r.status); text(r.message); integer(r.senses_all ? 1 : 0);
  real(r.length); real(r.length_rt); real(r.wall_s); real(r.time_to_best_s);
  integer(r.nodes_expanded); integer(r.peak_nodes); integer(r.evaluations);
  integer(r.iterations); text(r.path_json); text(r.code_version); text(r.hostname);
  text(r.cpu); text(r.finished_at);
  // A single statement in autocommit mode is its own transaction.
  if (sqlite3_step(st) != SQLITE_DONE)
    throw InputError("results database '" + path_ + "': " + sqlite3_errmsg(db_));
  return sqlite3_changes(db_) > 0;
}

std::vector<RunRow> ResultsDb::Rows() const {
  Statement s(db_, std::string("SELECT ") + kColumns + " FROM runs ORDER BY rowid");
  std::vector<RunRow> rows;
  sqlite3_stmt* st = s.get();
  while (sqlite3_step(st) == SQLITE_ROW) {
    RunRow r;
    int i = 0;
    auto text = [&](std::string& v) { v = Text(st, i++); };
    auto real = [&](double& v) { v = sqlite3_column_double(st, i++); };
    auto integer = [&](int64_t& v) { v = sqlite3_column_int64(st, i++); };
    int64_t targets = 0, senses = 0;
    text(r.run_key); text(r.experiment); text(r.scenario_id); text(r.scenario_hash);
    text(r.scenario_json); text(r.planner); text(r.label); text(r.options); text(r.all_options);
    real(r.step_rad); integer(targets); integer(r.seed); real(r.time_limit_s);
    integer(r.node_limit); text(r.status); text(r.message); integer(senses);
    real(r.length); real(r.length_rt); real(r.wall_s); real(r.time_to_best_s);
    integer(r.nodes_expanded); integer(r.peak_nodes); integer(r.evaluations);
    integer(r.iterations); text(r.path_json); text(r.code_version); text(r.hostname);
    text(r.cpu); text(r.finished_at);
    r.targets = static_cast<int>(targets);
    r.senses_all = senses != 0;
    rows.push_back(std::move(r));
  }
  return rows;
}

int64_t ResultsDb::MergeFrom(const std::string& path) {
  {
    std::ifstream probe(path);
    if (!probe) throw InputError("merge: cannot read database '" + path + "'");
  }
  const int64_t before = Count();
  sqlite3_stmt* attach = nullptr;
  sqlite3_prepare_v2(db_, "ATTACH DATABASE ? AS src", -1, &attach, nullptr);
  sqlite3_bind_text(attach, 1, path.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(attach);
  sqlite3_finalize(attach);
  if (rc != SQLITE_DONE)
    throw InputError("merge: cannot open database '" + path + "': " + sqlite3_errmsg(db_));
  try {
    // The columns both have (a database of an older sensepath may lack newer ones).
    std::set<std::string> theirs;
    {
      Statement s(db_, "PRAGMA src.table_info(runs)");
      while (sqlite3_step(s.get()) == SQLITE_ROW) theirs.insert(Text(s.get(), 1));
    }
    if (!theirs.count("run_key")) throw InputError("no table 'runs' with a run_key column");
    std::string common;
    const std::string all = kColumns;
    for (size_t start = 0; start < all.size();) {
      size_t end = all.find(',', start);
      if (end == std::string::npos) end = all.size();
      std::string name = all.substr(start, end - start);
      name.erase(0, name.find_first_not_of(' '));
      if (theirs.count(name)) common += (common.empty() ? "" : ", ") + name;
      start = end + 1;
    }
    Exec("BEGIN; INSERT OR IGNORE INTO main.runs (" + common + ") SELECT " + common +
         " FROM src.runs ORDER BY rowid; COMMIT;");
  } catch (const InputError& e) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_exec(db_, "DETACH DATABASE src", nullptr, nullptr, nullptr);
    throw InputError("merge: '" + path + "' is not a results database: " + e.what());
  }
  Exec("DETACH DATABASE src");
  return Count() - before;
}

std::vector<RunRow> LatestRuns(const std::vector<RunRow>& rows, int64_t* superseded) {
  std::map<std::string, size_t> last;  // identity -> index of its last row
  auto identity = [](const RunRow& r) {
    char step[32];
    std::snprintf(step, sizeof step, "%.12g", r.step_rad);
    return r.label + '\x1f' + r.scenario_hash + '\x1f' + step + '\x1f' + std::to_string(r.seed);
  };
  for (size_t i = 0; i < rows.size(); ++i) last[identity(rows[i])] = i;
  std::vector<RunRow> out;
  for (size_t i = 0; i < rows.size(); ++i)
    if (last[identity(rows[i])] == i) out.push_back(rows[i]);
  if (superseded) *superseded = static_cast<int64_t>(rows.size() - out.size());
  return out;
}

std::string HostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0 || buf[0] == 0) return "unknown";
  return buf;
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) {
        std::string v = line.substr(colon + 1);
        const size_t b = v.find_first_not_of(' ');
        return b == std::string::npos ? "unknown" : v.substr(b);
      }
    }
  return "unknown";
}

std::string CodeVersion() {
  const std::string v = SENSEPATH_CODE_VERSION;
  return v.empty() ? "unknown" : v;
}

}  // namespace sensepath::experiments
