// `sensepath generate`: seeded scenario sets of the thesis distribution (§4.1.1).
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/generate.h"
#include "sensepath/experiments/svg.h"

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
  app->add_option("--targets", a->targets, "Targets per scenario")->capture_default_str();
  app->add_option("--count", a->count, "Number of scenarios")->capture_default_str();
  app->add_option("--seed", a->seed, "Seed of the set")->capture_default_str();
  app->add_option("--world", a->world_rt, "Side of the square world, Rt")->capture_default_str();
  app->add_option("--out", a->out, "Output file (default: standard output)");
  app->add_option("--format", a->format, "jsonl (JSON Lines) or targets (thesis targets.txt)")
      ->capture_default_str();
  return {app, [a]() -> int {
            if (a->format != "jsonl" && a->format != "targets")
              throw InputError("--format: expected jsonl or targets, got '" + a->format + "'");
            if (a->count < 1) throw InputError("--count must be positive");
            if (a->targets < 1 || a->targets > 64) throw InputError("--targets must be in 1..64");
            if (!(a->world_rt > 0)) throw InputError("--world must be positive");
            experiments::GenerateOptions o;
            o.targets = a->targets;
            o.count = a->count;
            o.seed = a->seed;
            o.world_rt = a->world_rt;
            const auto scenarios = experiments::GenerateScenarios(o);
            const std::string text = a->format == "jsonl" ? ScenariosToJsonLines(scenarios)
                                                          : ScenariosToTargetsTxt(scenarios);
            if (a->out.empty()) std::cout << text;
            else experiments::WriteTextFile(a->out, text);
            return 0;
          }};
}

}  // namespace sensepath::cli
