#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/core/verify.h"
#include "sensepath/experiments/text_io.h"

namespace sensepath::cli {

Command AddVerifyCommand(CLI::App& parent) {
  struct Args {
    ScenarioFlags scenario;
    std::string plan;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "verify",
      "Re-fly a plan's segments: every target sensed, a closed tour back at its start, length, "
      "length_rt, order and visits as stated");
  a->scenario.AddTo(*app);
  app->add_option("--plan", a->plan, "Plan JSON (from `sensepath plan --json`)")->required();
  return {app, [a]() -> int {
            const Scenario scenario = a->scenario.Read();
            const std::string text = experiments::ReadTextFile(a->plan, "--plan");
            nlohmann::json j;
            try {
              j = nlohmann::json::parse(text);
            } catch (const nlohmann::json::exception& e) {
              throw InputError(a->plan + ": malformed JSON (" + std::string(e.what()).substr(0, 120) + ")");
            }
            PlanResult reflown;
            std::string problem;
            try {
              problem = VerifyPlanJson(scenario, j, &reflown);
            } catch (const InputError& e) {
              throw InputError(a->plan + ": " + e.what());
            }
            if (!problem.empty()) {
              std::cout << "invalid: " << problem << "\n";
              return 1;
            }
            std::cout.precision(6);
            std::cout << "valid: " << scenario.targets.size() << " targets sensed"
                      << (scenario.closed() ? ", closed tour back at its start" : "") << ", length "
                      << reflown.length << " (" << reflown.length / scenario.vehicle.turn_radius
                      << " Rt)\n";
            return 0;
          }};
}

}  // namespace sensepath::cli
