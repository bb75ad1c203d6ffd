#include "sensepath/linkage/planners.h"

#include <cmath>
#include <cstdio>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/unit_frame.h"

namespace sensepath::linkage {

void GeometryOptions::Declare(OptionSet& set) {
  set.Add("standoff", &standoff, "sensor standoff s: target sensed this far ahead", 0.0);
  set.Add("offset", &offset,
          "sensor offset d: both, plus, minus, zero, a number (left positive), or free (a search "
          "variable per segment)");
  set.Add("breakage", &breakage, "fix of a broken linkage", {"lengthen", "other_turn"});
}

bool GeometryOptions::IsValid(std::string* error) const {
  if (offset == "both" || offset == "plus" || offset == "minus" || offset == "zero" ||
      offset == "free")
    return true;
  const std::optional<double> d = ParseNumber(offset);
  if (d && std::isfinite(*d)) return true;
  *error = "offset must be both, plus, minus, zero, free or a number, not '" + offset + "'";
  return false;
}

LinkageProblem GeometryOptions::Problem(const Scenario& scenario) const {
  if (scenario.has_regions() || scenario.sensor.is_disk())
    throw InputError("linkage: disk sensors and disk regions are not supported");
  LinkageProblem p;
  p.start = scenario.start;
  p.targets = scenario.targets;
  p.turn_radius = scenario.vehicle.turn_radius;
  if (offset == "free") {
    p.free_offset = OffsetRangeAt(scenario.sensor, standoff);
    p.sensors = {SensorPoint{standoff, 0.0}};
  } else {
    p.sensors = SensorPoints(scenario.sensor, standoff, offset);
  }
  p.fix = BreakageFixFromString(breakage);
  return p;
}

namespace {

class LinkageParameterization : public search::Parameterization {
 public:
  // `problem` is in turning radii about the start (core/unit_frame.h), `frame` maps back.
  LinkageParameterization(LinkageProblem problem, UnitFrame frame)
      : problem_(std::move(problem)), frame_(std::move(frame)) {}

  int targets() const override { return problem_.size(); }
  int dim() const override { return problem_.dim(); }
  std::string variables() const override { return problem_.free_offset ? "phi1_theta" : "phi1"; }
  double length_unit() const override { return frame_.unit(); }
  // phi1 = 0 flies straight on, and the shortest strings often turn little: centred there, the
  // searches' box holds them inside rather than at its seam (where DIRECT, which does not know
  // the box is periodic, converges slowly). theta (a free offset) is centred at offset zero.
  double origin() const override { return -kPi; }
  search::Objective For(const std::vector<int>& order) const override {
    // The objective holds its own copy of the problem: it may outlive this object.
    return {[p = problem_, order](const std::vector<double>& x) {
      return LinkageStringLength(p, order, x);
    }, [p = problem_, order](const std::vector<double>& x, double* grad) {
      return LinkageStringLengthAndGradient(p, order, x, grad);
    }};
  }
  Path PathAt(const std::vector<int>& order, const std::vector<double>& x) const override {
    return frame_.FromUnit(BuildLinkageString(problem_, order, x).ToPath(problem_.start, problem_.turn_radius));
  }
  nlohmann::json Describe(const std::vector<int>& order, const std::vector<double>& x) const override {
    const LinkageString s = BuildLinkageString(problem_, order, x);
    nlohmann::json segs = nlohmann::json::array();
    const double u = frame_.unit();
    for (const auto& seg : s.segments)
      segs.push_back({{"second_turn", seg.second_turn > 0 ? "R" : "L"},
                      {"offset", seg.sensor.offset * u},
                      {"lengthened", seg.lengthened},
                      {"l", {seg.l1 * u, seg.l2 * u, seg.l3 * u, seg.l4 * u}}});
    return nlohmann::json{{"segments", segs}};
  }

 private:
  LinkageProblem problem_;
  UnitFrame frame_;
};

}  // namespace

std::unique_ptr<search::Parameterization> Linkage::Make(const Options& options,
                                                        const Scenario& scenario) {
  // The geometry in turning radii: the standoff and a numeric offset are lengths too.
  const UnitFrame frame(scenario);
  GeometryOptions unit = options;
  unit.standoff = options.standoff / frame.unit();
  if (const std::optional<double> d = ParseNumber(options.offset)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", *d / frame.unit());
    unit.offset = text;
  }
  return std::make_unique<LinkageParameterization>(unit.Problem(frame.ToUnit(scenario)), frame);
}

}  // namespace sensepath::linkage
