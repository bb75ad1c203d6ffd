// The results database under faults, end to end: two sweeps writing one database at once, a
// merge into a database a sweep is writing, the disk filling up mid-sweep, read-only files and
// folders, corrupt and foreign files, a database of a newer schema, and SIGKILL at random
// moments. Each must lose no committed run, record every run once, and report a refusal in one
// line without writing anything.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <thread>

#include "sensepath/experiments/results_db.h"
#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using sensepath::experiments::ResultsDb;
using sensepath::testing::CliRun;
using sensepath::testing::Slurp;

// 120 deterministic runs of fast planners, no time limit (so no result depends on timing).
const char* kSweep = R"(name: faults
scenarios: {generate: {targets: 3, count: 20, seed: 7}}
planners:
  - potential-single
  - {name: potential-single, label: along, options: {sensing: along}}
  - branch-single
steps_rad: [0.235, 0.294]
time_limit_s: 0
)";
constexpr size_t kRuns = 120;

class Faults : public sensepath::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    Write("sweep.yaml", kSweep);
  }
  // Run key -> length of every run in a database (read-only).
  static std::map<std::string, double> Lengths(const fs::path& db) {
    std::map<std::string, double> out;
    for (const auto& r : ResultsDb(db.string(), ResultsDb::Mode::kReadOnly).Rows()) {
      EXPECT_TRUE(out.emplace(r.run_key, r.length).second) << "run recorded twice: " << r.run_key;
    }
    return out;
  }
  std::map<std::string, double> Clean(const std::string& config = "sweep.yaml",
                                      size_t runs = kRuns) {
    const CliRun r = Sensepath("experiment " + config + " --db clean.sqlite --jobs 2");
    EXPECT_EQ(r.code, 0) << r.err;
    auto clean = Lengths(dir_ / "clean.sqlite");
    EXPECT_EQ(clean.size(), runs);
    return clean;
  }
  pid_t Spawn(const std::vector<std::string>& args) {
    const pid_t pid = fork();
    if (pid == 0) {
      if (!freopen("/dev/null", "w", stderr)) _exit(126);
      std::vector<char*> argv{const_cast<char*>(bin_.c_str())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      if (chdir(dir_.c_str()) != 0) _exit(126);
      execv(bin_.c_str(), argv.data());
      _exit(127);
    }
    return pid;
  }
  static int Wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
};

TEST_F(Faults, TwoSweepsIntoOneDatabaseRecordEveryRunOnce) {
  const auto clean = Clean();
  const pid_t a = Spawn({"experiment", "sweep.yaml", "--db", "both.sqlite", "--jobs", "2"});
  const pid_t b = Spawn({"experiment", "sweep.yaml", "--db", "both.sqlite", "--jobs", "2"});
  EXPECT_EQ(Wait(a), 0);
  EXPECT_EQ(Wait(b), 0);
  EXPECT_EQ(Lengths(dir_ / "both.sqlite"), clean);
}

TEST_F(Faults, MergeIntoADatabaseASweepIsWritingLosesNothing) {
  const auto clean = Clean();
  ASSERT_EQ(Sensepath("experiment sweep.yaml --shard 1/2 --db one.sqlite --jobs 2").code, 0);
  const pid_t sweep =
      Spawn({"experiment", "sweep.yaml", "--shard", "2/2", "--db", "live.sqlite", "--jobs", "2"});
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const CliRun m = Sensepath("merge live.sqlite one.sqlite");
  EXPECT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(Wait(sweep), 0);
  EXPECT_EQ(Lengths(dir_ / "live.sqlite"), clean);
}

TEST_F(Faults, DiskFullStopsTheSweepInOneLineAndARerunCompletesIt) {
  const auto clean = Clean();
  // A 150 KiB file-size limit (about a third of the sweep's database) in the child only;
  // SIGXFSZ ignored so the write fails with an error instead of killing the process.
  const std::string limited = "cd '" + dir_.string() + "' && (trap '' XFSZ; ulimit -f 150; exec '" +
                              bin_ + "' experiment sweep.yaml --db full.sqlite --jobs 2) " +
                              "> out.txt 2> err.txt";
  const int status = std::system(limited.c_str());
  const std::string err = Slurp(dir_ / "err.txt");
  EXPECT_EQ(WEXITSTATUS(status), 2) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(err.find("database or disk is full") != std::string::npos ||
              err.find("disk I/O error") != std::string::npos)
      << err;
  const auto kept = Lengths(dir_ / "full.sqlite");  // opens: the committed runs are intact
  EXPECT_GT(kept.size(), 0u);
  EXPECT_LT(kept.size(), kRuns) << "the limit did not cut the sweep; the test proves less";
  for (const auto& [key, length] : kept) EXPECT_EQ(clean.at(key), length) << key;
  const CliRun again = Sensepath("experiment sweep.yaml --db full.sqlite --jobs 2");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find(std::to_string(kept.size()) + " already"), std::string::npos) << again.err;
  EXPECT_EQ(Lengths(dir_ / "full.sqlite"), clean);
}

TEST_F(Faults, CorruptForeignAndNewerDatabasesAreRefusedAndLeftAsTheyWere) {
  ASSERT_EQ(Sensepath("experiment sweep.yaml --db good.sqlite --jobs 2").code, 0);
  const std::string good = Slurp(dir_ / "good.sqlite");
  // Corrupt: garbage over the middle pages.
  std::string bytes = good;
  for (size_t i = bytes.size() / 2; i < bytes.size() / 2 + 3000; ++i) bytes[i] = char(i * 7919);
  Write("corrupt.sqlite", bytes);
  // Foreign: an SQLite file of another program. Empty: 0 bytes.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir_ / "foreign.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE notes (x TEXT); INSERT INTO notes VALUES ('mine');",
                         nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  Write("empty.sqlite", "");
  // Newer: a schema version from the future.
  fs::copy_file(dir_ / "good.sqlite", dir_ / "newer.sqlite");
  ASSERT_EQ(sqlite3_open((dir_ / "newer.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  const std::map<std::string, std::string> expected = {
      {"corrupt.sqlite", "database disk image is malformed"},
      {"foreign.sqlite", "not a results database"},
      {"newer.sqlite", "newer sensepath (schema version 99"}};
  for (const auto& [name, what] : expected) {
    const std::string before = Slurp(dir_ / name);
    ExpectOneLineError("report --db " + name, what);
    ExpectOneLineError("experiment sweep.yaml --db " + name, what);
    ExpectOneLineError("merge " + name + " good.sqlite", what);
    ExpectOneLineError("merge out-" + name + " good.sqlite " + name, what);
    EXPECT_FALSE(fs::exists(dir_ / ("out-" + name))) << "merge left an output behind";
    EXPECT_EQ(Slurp(dir_ / name), before) << name << " was written";
  }
  // A 0-byte file is no results database for report (which creates nothing in it), and an
  // empty database for experiment to create.
  ExpectOneLineError("report --db empty.sqlite", "not a results database");
  EXPECT_EQ(fs::file_size(dir_ / "empty.sqlite"), 0u);
  // A results database with no runs: report says so.
  ASSERT_EQ(Sensepath("experiment sweep.yaml --db none.sqlite --max-scenarios 1 --shard 99/99").code, 0);
  const CliRun none = Sensepath("report --db none.sqlite");
  EXPECT_EQ(none.code, 0) << none.err;
  EXPECT_NE(none.err.find("holds no runs"), std::string::npos) << none.err;
  EXPECT_EQ(Slurp(dir_ / "good.sqlite"), good) << "report, merge input: read-only";
  fs::create_directories(dir_ / "folder");
  ExpectOneLineError("merge folder good.sqlite", "merge: OUT: 'folder' is a directory");
}

// Read-only files and folders. Root writes through file modes, so as root the commands run as
// user nobody (setpriv); elsewhere as the current user.
TEST_F(Faults, ReadOnlyDatabaseOrFolderIsOneLineAndNothingChanges) {
  std::string as_user;
  if (geteuid() == 0) {
    if (std::system("command -v setpriv > /dev/null 2>&1") != 0) GTEST_SKIP() << "no setpriv(1)";
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  ASSERT_EQ(Sensepath("experiment sweep.yaml --db ro.sqlite --jobs 2 --shard 1/2").code, 0);
  fs::create_directories(dir_ / "rw");
  fs::create_directories(dir_ / "ro");
  fs::copy_file(dir_ / "ro.sqlite", dir_ / "rw" / "file-ro.sqlite");
  fs::copy_file(dir_ / "ro.sqlite", dir_ / "ro" / "in-ro-folder.sqlite");
  fs::permissions(dir_, fs::perms::all);  // traversable by nobody
  fs::permissions(dir_ / "rw", fs::perms::all);
  fs::permissions(dir_ / "rw" / "file-ro.sqlite", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(dir_ / "ro" / "in-ro-folder.sqlite", fs::perms::all);
  fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                   fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir_ / "sweep.yaml", fs::perms::all);
  for (const std::string db : {"rw/file-ro.sqlite", "ro/in-ro-folder.sqlite", "ro/new.sqlite"}) {
    const bool existed = fs::exists(dir_ / db);
    const std::string before = existed ? Slurp(dir_ / db) : "";
    const std::string cmd = "cd '" + dir_.string() + "' && " + as_user + "'" + bin_ +
                            "' experiment sweep.yaml --jobs 2 --db " + db + " > out.txt 2> err.txt";
    const int status = std::system(cmd.c_str());
    const std::string err = Slurp(dir_ / "err.txt");
    EXPECT_EQ(WEXITSTATUS(status), 2) << db << "\n" << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << db << "\n" << err;
    EXPECT_NE(err.find(db), std::string::npos) << err;
    EXPECT_EQ(fs::exists(dir_ / db), existed) << db;
    if (existed) {
      EXPECT_EQ(Slurp(dir_ / db), before) << db << " was written";
    }
  }
  fs::permissions(dir_ / "ro", fs::perms::all);
}

TEST_F(Faults, SigkillAtRandomMomentsThenResumeEqualsACleanRun) {
  const auto clean = Clean();
  // The sweep's own time (its summary line), to kill within it once the database exists.
  const CliRun timing = Sensepath("experiment sweep.yaml --db timing.sqlite --jobs 2");
  const size_t at_s = timing.err.rfind(", ") + 2;
  const double sweep_s = std::stod(timing.err.substr(at_s));
  ASSERT_GT(sweep_s, 0.0) << timing.err;
  std::mt19937_64 rng(2003);
  // At least 50 kills, and on until 25 of them have landed mid-sweep: on a loaded machine the
  // sweep's time varies from run to run, and a fixed 50 then left as few as 22 mid-sweep.
  int cut = 0, trial = 0;
  for (; trial < 200 && (trial < 50 || cut < 25); ++trial) {
    const std::string db = "kill" + std::to_string(trial) + ".sqlite";
    const pid_t pid = Spawn({"experiment", "sweep.yaml", "--db", db, "--jobs", "2"});
    for (int i = 0; i < 5000 && !fs::exists(dir_ / db); ++i)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    const double at = std::uniform_real_distribution<double>(0.0, 1.3 * sweep_s)(rng);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    Wait(pid);
    try {
      cut += ResultsDb((dir_ / db).string(), ResultsDb::Mode::kReadOnly).Count() < int64_t(kRuns);
    } catch (const std::exception&) {
      ++cut;  // killed before the schema was committed
    }
    const CliRun r = Sensepath("experiment sweep.yaml --jobs 2 --db " + db);
    ASSERT_EQ(r.code, 0) << "trial " << trial << ": " << r.err;
    ASSERT_EQ(Lengths(dir_ / db), clean) << "trial " << trial;
    fs::remove(dir_ / db);
  }
  EXPECT_GE(cut, 25) << "too few of the " << trial << " kills landed mid-sweep for the test to prove much";
  std::cout << cut << " of " << trial << " kills landed before the sweep's end\n";
}

}  // namespace
