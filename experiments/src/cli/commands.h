#pragma once
// One function per verb of the `sensepath` command line. Each adds its CLI11 subcommand and
// returns the code to run once the command line has been parsed; the code returns the exit
// status (0 success, 1 a result that is not valid, 2 bad input) and may throw InputError,
// which main() prints as one line.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "sensepath/core/planner.h"

namespace sensepath::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command AddPlanCommand(CLI::App& parent);
Command AddVerifyCommand(CLI::App& parent);
Command AddPlannersCommand(CLI::App& parent);
Command AddDemoCommand(CLI::App& parent);
Command AddLandscapeCommand(CLI::App& parent);
Command AddDubinsCommand(CLI::App& parent);
Command AddGenerateCommand(CLI::App& parent);
Command AddExperimentCommand(CLI::App& parent);
Command AddMergeCommand(CLI::App& parent);
Command AddReportCommand(CLI::App& parent);
Command AddDtspnBenchCommand(CLI::App& parent);

/// --scenario / --format / --turn-radius, shared by the verbs that read one scenario. A DTSPN
/// instance is read only when asked for (--format dtspn), with its turn radius.
struct ScenarioFlags {
  std::string path;
  std::string format = "auto";
  double turn_radius = 0.0;
  CLI::Option* turn_radius_flag = nullptr;

  void AddTo(CLI::App& app);
  /// Reads exactly one scenario; throws InputError on a bad file or flag.
  Scenario Read() const;
};

/// The limits of a plan, one rule in every verb and in experiment configs: a positive value is
/// the limit; 0 means none for --time-limit and --node-limit, and the default (60 % of physical
/// memory, shared among parallel runs) for --memory-limit; a negative or non-finite value is
/// refused naming the flag.
struct LimitFlags {
  double time_limit_s = 0.0;
  int64_t node_limit = 0;
  double memory_limit_mb = 0.0;
  CLI::Option* time_flag = nullptr;
  CLI::Option* node_flag = nullptr;
  CLI::Option* memory_flag = nullptr;

  /// `time_default` is the help text's default ("none" for plan).
  void AddTo(CLI::App& app, const std::string& time_default = "none");
  /// Throws InputError naming the flag for a negative or non-finite value.
  void Check() const;
  /// Sets the given limits in `options` (0 = none: infinite time, no node limit).
  void ApplyTo(PlanOptions& options) const;
};

/// --step-rad / --step / --seed and the limits, shared by the verbs that plan.
struct PlanFlags {
  double step_rad = 0.0;
  double step_ft = 0.0;
  uint64_t seed = 1;
  LimitFlags limits;
  CLI::Option* step_rad_flag = nullptr;
  CLI::Option* step_ft_flag = nullptr;

  void AddTo(CLI::App& app);
  /// Resolves the step against the scenario's turn radius; throws InputError on bad values.
  PlanOptions Resolve(double turn_radius) const;
};

}  // namespace sensepath::cli
