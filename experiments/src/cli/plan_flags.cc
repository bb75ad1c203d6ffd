#include <cmath>
#include <limits>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/text_io.h"

namespace sensepath::cli {

void ScenarioFlags::AddTo(CLI::App& app) {
  app.add_option("--scenario", path,
                 "Scenario file: JSON (one object or JSON Lines of one), targets.txt, or a DTSPN "
                 "instance with --format dtspn")
      ->required();
  app.add_option("--format", format,
                 "auto (JSON or targets.txt, by the first character), json, targets, or dtspn "
                 "(\"x y r\" lines: a closed tour with free start; needs --turn-radius)")
      ->capture_default_str();
  turn_radius_flag = app.add_option("--turn-radius", turn_radius,
                                    "Turn radius of a DTSPN instance (--format dtspn only)");
}

Scenario ScenarioFlags::Read() const {
  const ScenarioFormat f = ScenarioFormatFromString(format, "--format");
  const bool given = turn_radius_flag->count() > 0;
  if (given && f != ScenarioFormat::kDtspn)
    throw InputError("--turn-radius applies to --format dtspn only (a JSON scenario gives "
                     "vehicle.turn_radius)");
  if (f == ScenarioFormat::kDtspn && !given)
    throw InputError("--format dtspn needs --turn-radius (a DTSPN instance gives none)");
  if (given && (!std::isfinite(turn_radius) || turn_radius <= 0.0))
    throw InputError("--turn-radius must be a positive number");
  experiments::RequireReadableFile(path, "--scenario");
  try {
    return ReadScenario(path, f, turn_radius);
  } catch (const InputError& e) {
    // A DTSPN instance is never detected (its lines could be anything); say how to ask for it.
    const std::string what = e.what();
    if (f == ScenarioFormat::kAuto && what.find("is not a list of numbers") != std::string::npos)
      throw InputError(what + " (read as targets.txt; a DTSPN instance needs --format dtspn)");
    throw;
  }
}

void LimitFlags::AddTo(CLI::App& app, const std::string& time_default) {
  time_flag = app.add_option("--time-limit", time_limit_s,
                             "Wall-time limit per plan, s; 0 = none (default " + time_default + ")");
  node_flag = app.add_option("--node-limit", node_limit,
                             "Limit on tree nodes alive at once; 0 = none (default none)");
  memory_flag = app.add_option(
      "--memory-limit", memory_limit_mb,
      "Limit on tree node memory, MiB; 0 = the default, 60 % of physical memory (shared among "
      "parallel runs)");
}

void LimitFlags::Check() const {
  if (!std::isfinite(time_limit_s) || time_limit_s < 0.0)
    throw InputError("--time-limit must be non-negative, in s (0 = none)");
  if (node_limit < 0) throw InputError("--node-limit must be non-negative (0 = none)");
  if (!std::isfinite(memory_limit_mb) || memory_limit_mb < 0.0)
    throw InputError("--memory-limit must be non-negative, in MiB (0 = the default)");
}

void LimitFlags::ApplyTo(PlanOptions& o) const {
  Check();
  if (time_flag->count() > 0)
    o.time_limit_s = time_limit_s > 0 ? time_limit_s : std::numeric_limits<double>::infinity();
  if (node_flag->count() > 0) o.node_limit = node_limit;
  if (memory_flag->count() > 0) o.memory_limit_mb = memory_limit_mb;
}

void PlanFlags::AddTo(CLI::App& app) {
  step_rad_flag = app.add_option(
      "--step-rad", step_rad,
      "Discrete step as heading change dpsi = dS/Rt, rad (default 0.2353, whatever the turn "
      "radius)");
  step_ft_flag = app.add_option(
      "--step", step_ft,
      "Discrete step dS in the scenario's length unit (default 0.2353 Rt: 400 ft at the thesis's "
      "Rt of 1700 ft)");
  step_rad_flag->excludes(step_ft_flag);
  step_ft_flag->excludes(step_rad_flag);
  app.add_option("--seed", seed, "Seed of every random choice")->capture_default_str();
  limits.AddTo(app);
}

PlanOptions PlanFlags::Resolve(double turn_radius) const {
  PlanOptions o;
  o.seed = seed;
  if (step_rad_flag->count() > 0) {
    if (!std::isfinite(step_rad) || step_rad <= 0.0)
      throw InputError("--step-rad must be a positive number");
    o.step_rad = step_rad;
  }
  if (step_ft_flag->count() > 0) {
    if (!std::isfinite(step_ft) || step_ft <= 0.0) throw InputError("--step must be a positive number");
    o.step_rad = step_ft / turn_radius;
  }
  limits.ApplyTo(o);
  o.Validate();
  return o;
}

}  // namespace sensepath::cli
