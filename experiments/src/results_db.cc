#include "sensepath/experiments/results_db.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <type_traits>

#include "sensepath/bounds/tour_bound.h"
#include "sensepath/core/error.h"
#include "sensepath_version.h"

namespace sensepath::experiments {

namespace {

template <class T>
constexpr const char* SqlType() {
  if constexpr (std::is_same_v<T, std::string>) return "TEXT";
  else if constexpr (std::is_floating_point_v<T>) return "REAL";
  else return "INTEGER";
}

// The tables, each with its one column list (results_db.h).
struct RunsTable {
  using Row = RunRow;
  static constexpr const char* kName = "runs";
  static constexpr const char* kIndex = "CREATE INDEX IF NOT EXISTS runs_group ON runs(label, step_rad, targets);";
  template <class R, class F>
  static void Each(R& r, F&& f) { ForEachColumn(r, f); }
};
struct BoundsTable {
  using Row = BoundRow;
  static constexpr const char* kName = "bounds";
  static constexpr const char* kIndex = "CREATE INDEX IF NOT EXISTS bounds_scenario ON bounds(scenario_hash);";
  template <class R, class F>
  static void Each(R& r, F&& f) { ForEachBoundColumn(r, f); }
};
struct ProgressTable {
  using Row = ProgressRow;
  static constexpr const char* kName = "progress";
  static constexpr const char* kIndex = "CREATE INDEX IF NOT EXISTS progress_bound ON progress(bound_key);";
  template <class R, class F>
  static void Each(R& r, F&& f) { ForEachProgressColumn(r, f); }
};

// "CREATE TABLE t (...)" from the table's column list; the first column of runs and bounds is
// their unique key (progress holds many points per bound).
template <class T>
std::string Schema(bool unique_first) {
  typename T::Row r;
  std::string sql = std::string("CREATE TABLE IF NOT EXISTS ") + T::kName + " (";
  bool first = true;
  T::Each(r, [&](const char* name, auto& field) {
    sql += std::string(first ? "" : ", ") + name + " " + SqlType<std::decay_t<decltype(field)>>();
    if (first && unique_first) sql += " NOT NULL UNIQUE";
    first = false;
  });
  return sql + "); " + T::kIndex;
}

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& where) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw InputError(where + ": " + sqlite3_errmsg(db));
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

// SQLite's words for the last error, with the system's when a write or read failed ("disk I/O
// error (File too large)").
std::string ErrorText(sqlite3* db) {
  std::string msg = sqlite3_errmsg(db);
  const int code = sqlite3_errcode(db);
  if ((code == SQLITE_IOERR || code == SQLITE_FULL || code == SQLITE_CANTOPEN) &&
      sqlite3_system_errno(db) != 0)
    msg += std::string(" (") + std::strerror(sqlite3_system_errno(db)) + ")";
  return msg;
}

// Steps through a statement's rows; throws with SQLite's words on anything but a row or done
// (a corrupt page met while reading, a full disk while writing).
bool Step(sqlite3* db, sqlite3_stmt* st, const std::string& where) {
  const int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  throw InputError(where + ": " + ErrorText(db));
}

}  // namespace

ResultsDb::ResultsDb(const std::string& path, Mode mode, const std::string& flag)
    : path_(flag + ": '" + path + "'") {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path_ + " is a directory");
  if (mode == Mode::kReadOnly && !fs::is_regular_file(path, ec))
    throw InputError(path_ + ": no such results database");
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY
                                            : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? ErrorText(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(path_ + ": cannot open: " + msg);
  }
  sqlite3_busy_timeout(db_, 30000);
  try {
    Check(mode);
  } catch (const InputError&) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

// Everything is read and checked before anything is written.
void ResultsDb::Check(Mode mode) {
  if (mode == Mode::kReadWrite && sqlite3_db_readonly(db_, "main") == 1)
    throw InputError(path_ + " is read-only");
  {
    Statement s(db_, "PRAGMA integrity_check(1)", path_);
    if (Step(db_, s.get(), path_) && Text(s.get(), 0) != "ok") {
      std::string detail = Text(s.get(), 0);
      for (char& c : detail) c = c == '\n' ? ' ' : c;
      throw InputError(path_ + ": " + sqlite3_errstr(SQLITE_CORRUPT) + " (" + detail + ")");
    }
  }
  int version = 0;
  {
    Statement s(db_, "PRAGMA user_version", path_);
    if (Step(db_, s.get(), path_)) version = sqlite3_column_int(s.get(), 0);
  }
  if (version > kResultsSchemaVersion)
    throw InputError(path_ + ": written by a newer sensepath (schema version " +
                     std::to_string(version) + "; this one reads up to " +
                     std::to_string(kResultsSchemaVersion) + ")");
  int tables = 0, runs = 0;
  {
    Statement s(db_, "SELECT name FROM sqlite_master WHERE type = 'table'", path_);
    while (Step(db_, s.get(), path_)) {
      ++tables;
      runs += Text(s.get(), 0) == "runs";
    }
  }
  if (!runs && (mode == Mode::kReadOnly || tables > 0))
    throw InputError(path_ + ": not a results database (no table 'runs')");
  if (mode == Mode::kReadOnly) return;
  // WAL + synchronous=NORMAL: a commit survives the process being killed (not a power cut).
  Exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  Exec("BEGIN IMMEDIATE;");
  try {
    // A database written by an older sensepath lacks the newer tables and columns: add them
    // (empty), so old results stay usable and can be merged with new ones.
    Exec(Schema<RunsTable>(true) + Schema<BoundsTable>(true) + Schema<ProgressTable>(false));
    AddMissingColumns<RunsTable>();
    AddMissingColumns<BoundsTable>();
    AddMissingColumns<ProgressTable>();
    if (version < kResultsSchemaVersion)
      Exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
    Exec("COMMIT;");
  } catch (const InputError&) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDb::Exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = ErrorText(db_);
    sqlite3_free(err);
    throw InputError(path_ + ": " + msg);
  }
}

std::set<std::string> ResultsDb::Keys() const {
  Statement s(db_, "SELECT run_key FROM runs", path_);
  std::set<std::string> keys;
  while (Step(db_, s.get(), path_)) keys.insert(Text(s.get(), 0));
  return keys;
}

int64_t ResultsDb::Count() const {
  Statement s(db_, "SELECT count(*) FROM runs", path_);
  return Step(db_, s.get(), path_) ? sqlite3_column_int64(s.get(), 0) : 0;
}

namespace {

// INSERT (OR IGNORE when the table has a unique key) of one row; true if a row was added.
template <class T>
bool InsertRow(sqlite3* db, const typename T::Row& row, const std::string& where) {
  std::string names, marks;
  T::Each(row, [&](const char* name, const auto&) {
    names += std::string(names.empty() ? "" : ", ") + name;
    marks += marks.empty() ? "?" : ",?";
  });
  Statement s(db, std::string("INSERT OR IGNORE INTO ") + T::kName + " (" + names + ") VALUES (" +
                      marks + ")",
              where);
  sqlite3_stmt* st = s.get();
  int i = 0;
  T::Each(row, [&](const char*, const auto& v) {
    using V = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<V, std::string>)
      sqlite3_bind_text(st, ++i, v.c_str(), -1, SQLITE_TRANSIENT);
    else if constexpr (std::is_floating_point_v<V>) sqlite3_bind_double(st, ++i, v);
    else sqlite3_bind_int64(st, ++i, static_cast<int64_t>(v));
  });
  Step(db, st, where);
  return sqlite3_changes(db) > 0;
}

// Every row of a table, only the columns this file has (a database of an older sensepath
// opened read-only lacks the newer ones: they keep their defaults); none if the table is absent.
template <class T>
std::vector<typename T::Row> ReadRows(sqlite3* db, const std::string& where) {
  std::map<std::string, int> index;
  std::string names;
  {
    Statement s(db, std::string("PRAGMA table_info(") + T::kName + ")", where);
    std::set<std::string> have;
    while (Step(db, s.get(), where)) have.insert(Text(s.get(), 1));
    typename T::Row r;
    T::Each(r, [&](const char* name, const auto&) {
      if (!have.count(name)) return;
      index[name] = static_cast<int>(index.size());
      names += std::string(names.empty() ? "" : ", ") + name;
    });
  }
  std::vector<typename T::Row> rows;
  if (names.empty()) return rows;
  Statement s(db, "SELECT " + names + " FROM " + T::kName + " ORDER BY rowid", where);
  sqlite3_stmt* st = s.get();
  while (Step(db, st, where)) {
    typename T::Row r;
    T::Each(r, [&](const char* name, auto& v) {
      const auto it = index.find(name);
      if (it == index.end()) return;
      using V = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<V, std::string>) v = Text(st, it->second);
      else if constexpr (std::is_floating_point_v<V>) {
        // SQLite stores an infinity as a REAL; NULL (an absent value) reads as the default.
        if (sqlite3_column_type(st, it->second) != SQLITE_NULL) v = sqlite3_column_double(st, it->second);
      } else v = static_cast<V>(sqlite3_column_int64(st, it->second));
    });
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace

template <class T>
void ResultsDb::AddMissingColumns() {
  std::set<std::string> have;
  {
    Statement s(db_, std::string("PRAGMA table_info(") + T::kName + ")", path_);
    while (Step(db_, s.get(), path_)) have.insert(Text(s.get(), 1));
  }
  typename T::Row r;
  T::Each(r, [&](const char* name, auto& field) {
    if (!have.count(name))
      Exec(std::string("ALTER TABLE ") + T::kName + " ADD COLUMN " + name + " " +
           SqlType<std::decay_t<decltype(field)>>());
  });
}

// A single statement in autocommit mode is its own transaction.
bool ResultsDb::Insert(const RunRow& row) { return InsertRow<RunsTable>(db_, row, path_); }

bool ResultsDb::HasTable(const std::string& name) const {
  Statement s(db_, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?", path_);
  sqlite3_bind_text(s.get(), 1, name.c_str(), -1, SQLITE_TRANSIENT);
  return Step(db_, s.get(), path_) && sqlite3_column_int(s.get(), 0) > 0;
}

std::vector<RunRow> ResultsDb::Rows() const {
  std::vector<RunRow> rows = ReadRows<RunsTable>(db_, path_);
  if (!HasTable("bounds")) return rows;
  // Every stored bound of a scenario is a valid lower bound: the largest is the best.
  std::map<std::string, double> best;
  {
    Statement s(db_, "SELECT scenario_hash, max(lower_bound) FROM bounds GROUP BY scenario_hash", path_);
    while (Step(db_, s.get(), path_)) best[Text(s.get(), 0)] = sqlite3_column_double(s.get(), 1);
  }
  for (RunRow& r : rows) {
    const auto it = best.find(r.scenario_hash);
    if (it == best.end()) continue;
    r.lower_bound = it->second;
    // A path that misses a target is no path the bound speaks of.
    if (r.senses_all) r.gap = bounds::RelativeGap(r.length, r.lower_bound);
  }
  return rows;
}

std::set<std::string> ResultsDb::BoundKeys() const {
  std::set<std::string> keys;
  if (!HasTable("bounds")) return keys;
  Statement s(db_, "SELECT bound_key FROM bounds", path_);
  while (Step(db_, s.get(), path_)) keys.insert(Text(s.get(), 0));
  return keys;
}

int64_t ResultsDb::BoundCount() const {
  if (!HasTable("bounds")) return 0;
  Statement s(db_, "SELECT count(*) FROM bounds", path_);
  return Step(db_, s.get(), path_) ? sqlite3_column_int64(s.get(), 0) : 0;
}

std::vector<BoundRow> ResultsDb::Bounds() const { return ReadRows<BoundsTable>(db_, path_); }
std::vector<ProgressRow> ResultsDb::Progress() const { return ReadRows<ProgressTable>(db_, path_); }

bool ResultsDb::InsertBoundRows(const BoundRow& bound, const std::vector<ProgressRow>& progress) {
  if (!InsertRow<BoundsTable>(db_, bound, path_)) return false;
  for (const ProgressRow& p : progress) InsertRow<ProgressTable>(db_, p, path_);
  return true;
}

bool ResultsDb::InsertBound(const BoundRow& bound, const std::vector<ProgressRow>& progress) {
  Exec("BEGIN IMMEDIATE;");
  try {
    const bool added = InsertBoundRows(bound, progress);
    Exec("COMMIT;");
    return added;
  } catch (const InputError&) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

double ResultsDb::BestLength(const std::string& scenario_hash, std::string* run_key) const {
  Statement s(db_,
              "SELECT run_key, length FROM runs WHERE scenario_hash = ? AND senses_all = 1 "
              "ORDER BY length, run_key LIMIT 1",
              path_);
  sqlite3_bind_text(s.get(), 1, scenario_hash.c_str(), -1, SQLITE_TRANSIENT);
  if (!Step(db_, s.get(), path_)) {
    if (run_key) run_key->clear();
    return std::numeric_limits<double>::infinity();
  }
  if (run_key) *run_key = Text(s.get(), 0);
  return sqlite3_column_double(s.get(), 1);
}

int64_t ResultsDb::MergeFrom(const std::string& path) {
  std::vector<RunRow> rows;
  std::vector<BoundRow> bounds;
  std::map<std::string, std::vector<ProgressRow>> progress;  // by bound key
  {
    const ResultsDb in(path, Mode::kReadOnly, "merge");
    rows = in.Rows();
    bounds = in.Bounds();
    for (ProgressRow& p : in.Progress()) progress[p.bound_key].push_back(std::move(p));
  }
  const int64_t before = Count();
  Exec("BEGIN IMMEDIATE;");
  try {
    for (const RunRow& r : rows) Insert(r);
    // A bound already here keeps its own progress: nothing is stored twice.
    for (const BoundRow& b : bounds) InsertBoundRows(b, progress[b.bound_key]);
    Exec("COMMIT;");
  } catch (const InputError&) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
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
