// A results database file as `sensepath report` and `merge` read it: the bytes are written to
// a file in the current folder (the build tree), opened read-only with every check, read,
// summarized as report does, and merged into a fresh database. A corrupt, foreign or newer
// file must be refused with InputError; nothing may crash.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/report.h"
#include "sensepath/experiments/results_db.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath::experiments;
  static const std::string in = "fuzz-results-" + std::to_string(getpid()) + ".sqlite";
  static const std::string out = "fuzz-merged-" + std::to_string(getpid()) + ".sqlite";
  for (const std::string& f : {in, out, in + "-wal", in + "-shm", out + "-wal", out + "-shm"})
    std::remove(f.c_str());
  std::ofstream(in, std::ios::binary).write(reinterpret_cast<const char*>(data), size);
  try {
    const auto rows = LatestRuns(ResultsDb(in, ResultsDb::Mode::kReadOnly).Rows());
    if (!rows.empty()) {
      SummaryTable(GroupSummaries(rows, "length_rt"), "length_rt");
      RenderRuns(rows, "json");
    }
    ResultsDb(out).MergeFrom(in);
  } catch (const sensepath::InputError&) {
  }
  for (const std::string& f : {in, out, in + "-wal", in + "-shm", out + "-wal", out + "-shm"})
    std::remove(f.c_str());
  return 0;
}
