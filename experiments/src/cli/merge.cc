// `sensepath merge OUT IN...`: joins shard databases (INSERT OR IGNORE by run key and bound key).
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/results_db.h"

namespace sensepath::cli {

Command AddMergeCommand(CLI::App& parent) {
  struct Args {
    std::string out;
    std::vector<std::string> in;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "merge", "Join results databases (e.g. the shards of a Slurm array) into one; runs already "
               "in OUT are kept");
  app->add_option("out", a->out, "Output database (created if missing)")->required();
  app->add_option("in", a->in, "Input databases")->required();
  return {app, [a]() -> int {
            using experiments::ResultsDb;
            // Every input is opened and checked (read-only) before OUT is created, so a bad
            // input is reported under its own name and leaves no output file behind.
            for (const auto& in : a->in) ResultsDb(in, ResultsDb::Mode::kReadOnly, "merge");
            ResultsDb out(a->out, ResultsDb::Mode::kReadWrite, "merge: OUT");
            int64_t added = 0;
            const int64_t bounds_before = out.BoundCount();
            for (const auto& in : a->in) added += out.MergeFrom(in);
            std::cerr << "sensepath: merge: " << added << " runs added, " << out.Count()
                      << " in " << a->out << "; " << out.BoundCount() - bounds_before
                      << " lower bounds added, " << out.BoundCount() << " in " << a->out << "\n";
            return 0;
          }};
}

}  // namespace sensepath::cli
