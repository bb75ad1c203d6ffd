// `sensepath generate`: seeded scenario sets of the thesis distribution (§4.1.1).
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/generate.h"

namespace sensepath::cli {

Command AddGenerateCommand(CLI::App& parent) {
  struct Args {
    int targets = 3;
    int count = 2000;
    uint64_t seed = 1;
    double world_rt = 2.35;
    std::string out, format = "jsonl";
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "generate",
      "Write seeded scenarios of the thesis distribution (§4.1.1: start and targets uniform in a "
      "2.35 Rt square, heading uniform); the same seed gives the same bytes on any machine");
  app->add_option("--targets", a->targets, "Targets per scenario, 1..64")->capture_default_str();
  app->add_option("--count", a->count, "Number of scenarios, 1 or more (written one at a time)")
      ->capture_default_str();
  app->add_option("--seed", a->seed, "Seed of the set")->capture_default_str();
  app->add_option("--world", a->world_rt, "Side of the square world, Rt, in (0, 1e6]")
      ->capture_default_str();
  app->add_option("--out", a->out, "Output file (default: standard output)");
  app->add_option("--format", a->format, "jsonl (JSON Lines) or targets (thesis targets.txt)")
      ->capture_default_str();
  return {app, [a]() -> int {
            if (a->format != "jsonl" && a->format != "targets")
              throw InputError("--format: expected jsonl or targets, got '" + a->format + "'");
            if (a->count < 1) throw InputError("--count must be positive");
            if (a->targets < 1 || a->targets > 64) throw InputError("--targets must be in 1..64");
            if (!(a->world_rt > 0 && a->world_rt <= experiments::kMaxWorldRt))
              throw InputError("--world must be in (0, 1e6] Rt");
            experiments::GenerateOptions o;
            o.targets = a->targets;
            o.seed = a->seed;
            o.world_rt = a->world_rt;
            std::ofstream file;
            if (!a->out.empty()) {
              file.open(a->out, std::ios::binary);
              if (!file) throw InputError("--out: cannot write '" + a->out + "'");
            }
            std::ostream& out = a->out.empty() ? std::cout : file;
            // One scenario at a time: a set of any size streams in constant memory.
            for (int k = 0; k < a->count && out; ++k) {
              const Scenario s = experiments::GenerateScenario(o, k);
              if (a->format == "jsonl") {
                out << ScenariosToJsonLines({s});
              } else {
                // A one-scenario block ends with its set number 0: write k instead.
                std::string block = ScenariosToTargetsTxt({s});
                block.resize(block.size() - 2);
                out << block << k << "\n";
              }
            }
            out.flush();
            if (!out) throw InputError("--out: cannot write '" + (a->out.empty() ? "stdout" : a->out) + "'");
            return 0;
          }};
}

}  // namespace sensepath::cli
