#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/core/sense.h"

namespace sensepath::cli {

namespace {

// Re-flies the plan's segments on the scenario. Returns "" when valid, else the first problem.
std::string Check(const Scenario& scenario, const PlanResult& plan, PlanResult& reflown) {
  const Pose& a = plan.path.start();
  const Pose& b = scenario.start;
  if (std::abs(a.x - b.x) > 1e-6 || std::abs(a.y - b.y) > 1e-6 ||
      std::abs(std::remainder(a.heading - b.heading, 2 * M_PI)) > 1e-9)
    return "plan.start is not the scenario's start pose";
  if (std::abs(plan.turn_radius - scenario.vehicle.turn_radius) > 1e-9 * scenario.vehicle.turn_radius)
    return "plan.turn_radius differs from the scenario's vehicle.turn_radius";
  reflown.path = plan.path;
  FillFromPath(scenario, reflown);
  if (std::abs(reflown.length - plan.length) > 1e-6 * std::max(1.0, plan.length)) {
    std::ostringstream m;
    m.precision(10);
    m << "stated length " << plan.length << " differs from the segments' sum " << reflown.length;
    return m.str();
  }
  if (!reflown.senses_all) {
    for (size_t i = 0; i < scenario.targets.size(); ++i) {
      bool seen = false;
      for (int t : reflown.order) seen = seen || t == static_cast<int>(i);
      if (!seen) return "target " + std::to_string(i) + " is never sensed";
    }
  }
  if (plan.order != reflown.order) return "stated order differs from the re-flown order";
  if (plan.visits.size() != reflown.visits.size()) return "stated visits differ from the re-flown ones";
  for (size_t k = 0; k < plan.visits.size(); ++k) {
    if (plan.visits[k].target != reflown.visits[k].target ||
        std::abs(plan.visits[k].s - reflown.visits[k].s) > 0.01)
      return "visit of target " + std::to_string(plan.visits[k].target) +
             " differs from the re-flown sensing point";
  }
  return "";
}

}  // namespace

Command AddVerifyCommand(CLI::App& parent) {
  struct Args {
    std::string scenario, plan;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "verify", "Re-fly a plan's segments: every target sensed, length, order and visits as stated");
  app->add_option("--scenario", a->scenario, "Scenario file")->required();
  app->add_option("--plan", a->plan, "Plan JSON (from `sensepath plan --json`)")->required();
  return {app, [a]() -> int {
            const Scenario scenario = ReadScenario(a->scenario);
            std::ifstream in(a->plan);
            if (!in) throw InputError("cannot open plan file '" + a->plan + "'");
            nlohmann::json j;
            try {
              j = nlohmann::json::parse(in);
            } catch (const nlohmann::json::exception& e) {
              throw InputError(a->plan + ": malformed JSON (" + std::string(e.what()).substr(0, 120) + ")");
            }
            PlanResult plan;
            try {
              plan = PlanResultFromJson(j);
            } catch (const InputError& e) {
              throw InputError(a->plan + ": " + e.what());
            }
            PlanResult reflown;
            const std::string problem = Check(scenario, plan, reflown);
            if (!problem.empty()) {
              std::cout << "invalid: " << problem << "\n";
              return 1;
            }
            std::cout.precision(6);
            std::cout << "valid: " << scenario.targets.size() << " targets sensed, length "
                      << reflown.length << " (" << reflown.length / scenario.vehicle.turn_radius
                      << " Rt)\n";
            return 0;
          }};
}

}  // namespace sensepath::cli
