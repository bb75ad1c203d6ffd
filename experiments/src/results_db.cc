#include "sensepath/experiments/results_db.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <type_traits>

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

// "CREATE TABLE runs (...)" from the one column list.
std::string Schema() {
  RunRow r;
  std::string sql = "CREATE TABLE IF NOT EXISTS runs (";
  bool first = true;
  ForEachColumn(r, [&](const char* name, auto& field) {
    sql += std::string(first ? "" : ", ") + name + " " + SqlType<std::decay_t<decltype(field)>>();
    if (first) sql += " NOT NULL UNIQUE";
    first = false;
  });
  return sql + "); CREATE INDEX IF NOT EXISTS runs_group ON runs(label, step_rad, targets);";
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
    Exec(Schema());
    // A database written by an older sensepath lacks the newer columns: add them (empty), so
    // old results stay usable and can be merged with new ones.
    std::set<std::string> have;
    {
      Statement s(db_, "PRAGMA table_info(runs)", path_);
      while (Step(db_, s.get(), path_)) have.insert(Text(s.get(), 1));
    }
    RunRow r;
    ForEachColumn(r, [&](const char* name, auto& field) {
      if (!have.count(name))
        Exec(std::string("ALTER TABLE runs ADD COLUMN ") + name + " " +
             SqlType<std::decay_t<decltype(field)>>());
    });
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

bool ResultsDb::Insert(const RunRow& row) {
  std::string names, marks;
  ForEachColumn(row, [&](const char* name, const auto&) {
    names += std::string(names.empty() ? "" : ", ") + name;
    marks += marks.empty() ? "?" : ",?";
  });
  Statement s(db_, "INSERT OR IGNORE INTO runs (" + names + ") VALUES (" + marks + ")", path_);
  sqlite3_stmt* st = s.get();
  int i = 0;
  ForEachColumn(row, [&](const char*, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::string>)
      sqlite3_bind_text(st, ++i, v.c_str(), -1, SQLITE_TRANSIENT);
    else if constexpr (std::is_floating_point_v<T>) sqlite3_bind_double(st, ++i, v);
    else sqlite3_bind_int64(st, ++i, static_cast<int64_t>(v));
  });
  // A single statement in autocommit mode is its own transaction.
  Step(db_, st, path_);
  return sqlite3_changes(db_) > 0;
}

std::vector<RunRow> ResultsDb::Rows() const {
  // Only the columns this file has (a database of an older sensepath opened read-only lacks
  // the newer ones: they read as empty).
  std::map<std::string, int> index;
  std::string names;
  {
    Statement s(db_, "PRAGMA table_info(runs)", path_);
    std::set<std::string> have;
    while (Step(db_, s.get(), path_)) have.insert(Text(s.get(), 1));
    RunRow r;
    ForEachColumn(r, [&](const char* name, const auto&) {
      if (!have.count(name)) return;
      index[name] = static_cast<int>(index.size());
      names += std::string(names.empty() ? "" : ", ") + name;
    });
  }
  Statement s(db_, "SELECT " + names + " FROM runs ORDER BY rowid", path_);
  std::vector<RunRow> rows;
  sqlite3_stmt* st = s.get();
  while (Step(db_, st, path_)) {
    RunRow r;
    ForEachColumn(r, [&](const char* name, auto& v) {
      const auto it = index.find(name);
      if (it == index.end()) return;
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::string>) v = Text(st, it->second);
      else if constexpr (std::is_floating_point_v<T>) v = sqlite3_column_double(st, it->second);
      else v = static_cast<T>(sqlite3_column_int64(st, it->second));
    });
    rows.push_back(std::move(r));
  }
  return rows;
}

int64_t ResultsDb::MergeFrom(const std::string& path) {
  const std::vector<RunRow> rows = ResultsDb(path, Mode::kReadOnly, "merge").Rows();
  const int64_t before = Count();
  Exec("BEGIN IMMEDIATE;");
  try {
    for (const RunRow& r : rows) Insert(r);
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
