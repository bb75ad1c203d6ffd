#pragma once
// A planning problem: start pose, vehicle, sensor footprint and known targets (thesis §1.4).
// Readers validate everything and throw InputError naming the offending field.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "sensepath/core/footprint.h"
#include "sensepath/core/pose.h"
#include "sensepath/core/vehicle.h"

namespace sensepath {

struct Scenario {
  std::string id;  ///< free label; readers set "<file>:<n>" or the thesis set number
  Pose start;
  Vehicle vehicle;
  Footprint sensor = Footprint::Thesis();
  std::vector<Eigen::Vector2d> targets;

  /// Throws InputError if a value is non-finite, the radius/speed non-positive, or there are no
  /// targets.
  void Validate() const;
};

/// One scenario from a JSON object (DESIGN.md "Files and formats").
Scenario ScenarioFromJson(const nlohmann::json& j);
nlohmann::json ScenarioToJson(const Scenario& s);

/// Parses one JSON object, or JSON Lines (one object per non-blank line).
std::vector<Scenario> ParseScenarioJson(const std::string& text, const std::string& source);
/// Parses the thesis's targets.txt (Appendix A): "x,y,psi" line, target count, one "x,y" line
/// per target, set number; blocks may be concatenated.
std::vector<Scenario> ParseTargetsTxt(const std::string& text, const std::string& source);
/// Reads a file in any of the three formats (detected from its first non-blank character).
std::vector<Scenario> ReadScenarios(const std::string& path);
/// Reads a file that must hold exactly one scenario.
Scenario ReadScenario(const std::string& path);

/// Writes scenarios as JSON Lines (exact round trip through ParseScenarioJson).
std::string ScenariosToJsonLines(const std::vector<Scenario>& scenarios);
/// Writes scenarios in the thesis targets.txt format (for the thesis listing peer).
std::string ScenariosToTargetsTxt(const std::vector<Scenario>& scenarios);

}  // namespace sensepath
