#pragma once
// A planning problem: start pose, vehicle, sensor footprint and known targets (thesis §1.4).
// Beyond the thesis, a target may carry its own disk region (sensed when the vehicle is within
// its radius, whatever the heading and the sensor), and the path may be a closed tour that
// returns to its start pose, whose start may be left free (the Dubins TSP with neighbourhoods).
// Readers validate everything and throw InputError naming the offending field.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "sensepath/core/footprint.h"
#include "sensepath/core/pose.h"
#include "sensepath/core/vehicle.h"

namespace sensepath {

enum class Tour {
  kOpen,    ///< starts at `start`, ends anywhere (the thesis's problem)
  kClosed,  ///< ends at its start pose
};

struct Scenario {
  std::string id;  ///< free label; readers set "<file>:<n>" or the thesis set number
  Tour tour = Tour::kOpen;
  /// Closed tours only: no start pose is given, the planner chooses it (the plan's `start`);
  /// `start` is then unused and left at zero.
  bool free_start = false;
  Pose start;
  Vehicle vehicle;
  Footprint sensor = Footprint::Thesis();
  std::vector<Eigen::Vector2d> targets;
  /// Empty, or one entry per target: the radius of the target's own disk region (> 0), or 0
  /// when the target is sensed by `sensor`. Code that builds targets alone may leave it empty.
  std::vector<double> regions;

  bool closed() const { return tour == Tour::kClosed; }
  /// Radius of target i's own disk region, 0 when `sensor` senses it.
  double region(size_t i) const { return i < regions.size() ? regions[i] : 0.0; }
  /// True when at least one target has its own disk region.
  bool has_regions() const;
  /// True when at least one target is sensed by `sensor` (has no region of its own).
  bool uses_sensor() const;

  /// Throws InputError if a value is non-finite, the radius/speed non-positive, a region radius
  /// negative, `regions` of the wrong size, a free start on an open tour, or no targets.
  void Validate() const;
};

/// The length against which rounding in a scenario's geometry is judged (closing a tour,
/// comparing poses): the largest of the turn radius, the region radii and the magnitudes of
/// the start's and the targets' coordinates.
double LengthScale(const Scenario& s);

/// One scenario from a JSON object (docs/formats.md, "Scenario, JSON").
Scenario ScenarioFromJson(const nlohmann::json& j);
nlohmann::json ScenarioToJson(const Scenario& s);

/// Parses one JSON object, or JSON Lines (one object per non-blank line).
std::vector<Scenario> ParseScenarioJson(const std::string& text, const std::string& source);
/// Parses the thesis's targets.txt (Appendix A): "x,y,psi" line, target count, one "x,y" line
/// per target, set number; blocks may be concatenated.
std::vector<Scenario> ParseTargetsTxt(const std::string& text, const std::string& source);
/// Parses a DTSPN instance in the format of Behdani and Smith's benchmark as OptimalDTSPN reads
/// it: one "x y r" line per disk region (blanks between numbers). The scenario is a closed tour
/// with a free start through those regions at `turn_radius`, speed 1 (times equal arc lengths).
Scenario ParseDtspn(const std::string& text, const std::string& source, double turn_radius);

enum class ScenarioFormat {
  kAuto,     ///< JSON when the first non-blank character is '{', else targets.txt
  kJson,     ///< one JSON object or JSON Lines
  kTargets,  ///< the thesis's targets.txt
  kDtspn,    ///< a DTSPN instance (never detected: its lines look like any numbers)
};
/// "auto" | "json" | "targets" | "dtspn"; throws InputError naming `field` otherwise.
ScenarioFormat ScenarioFormatFromString(const std::string& name, const std::string& field);

/// Reads a file in any of the formats; `turn_radius` is used by kDtspn only, which needs it.
std::vector<Scenario> ReadScenarios(const std::string& path,
                                    ScenarioFormat format = ScenarioFormat::kAuto,
                                    double turn_radius = 0.0);
/// The one scenario of `all`; throws InputError ("<source>: holds 3 scenarios; one is expected
/// here") when there are none or several.
Scenario OnlyScenario(std::vector<Scenario> all, const std::string& source);
/// Reads a file that must hold exactly one scenario.
Scenario ReadScenario(const std::string& path, ScenarioFormat format = ScenarioFormat::kAuto,
                      double turn_radius = 0.0);

/// Writes scenarios as JSON Lines (exact round trip through ParseScenarioJson).
std::string ScenariosToJsonLines(const std::vector<Scenario>& scenarios);
/// Writes scenarios in the thesis targets.txt format (for the thesis listing peer). Throws
/// InputError for what the format cannot hold (closed tours, disk regions).
std::string ScenariosToTargetsTxt(const std::vector<Scenario>& scenarios);

}  // namespace sensepath
