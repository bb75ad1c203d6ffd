// Properties every registered planner must have (the registry's list, so a new planner is
// covered with no edit), on seeded scenarios of the thesis's distribution and on degenerate ones:
// coincident targets, a target under the start, collinear targets, one target, 12 targets,
// targets 100 Rt away, footprints of 1e-3 and 1e3 Rt, disk sensors, closed tours, disk regions
// with a free start.
//   - a scenario needing a capability the planner lacks is refused with invalid_input, one line;
//   - otherwise the run returns within its time limit (+10 % + 0.25 s), never with
//     invalid_input, and every path it returns passes VerifyPlan and the independent re-fly;
//     `ok` always comes with such a path, and any other status says why in its message;
//   - the same scenario scaled (1/1700 .. 1e4), moved, rotated or mirrored gives the same status
//     and the same length in turn radii (exactly for the searchers that work in the start pose's
//     frame; see Expected() for the others).
// SENSEPATH_PROPERTY_SCENARIOS (per planner; default 12) and SENSEPATH_PROPERTY_INVARIANCE
// (3-target scenarios per planner for the similarity checks; default 1) set the sizes: `make
// test` runs the defaults, the `property` label (`make property`) 500 and 10 per planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "sensepath/core/verify.h"
#include "sensepath/experiments/builtin.h"
#include "support/scenarios.h"
#include "support/transforms.h"

namespace sensepath::testing {
namespace {

int EnvCount(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::max(0, std::atoi(v)) : fallback;
}

std::vector<std::string> PlannerNames() {
  const PlannerRegistry registry = experiments::BuiltinRegistry();
  std::vector<std::string> names;
  for (const auto& e : registry.entries()) names.push_back(e.name);
  return names;
}

constexpr int kKinds = 12;

// Scenario `i` of the property run: kind i % kKinds, each drawn from its own seed.
Scenario PropertyScenario(int i, std::string* kind) {
  const uint64_t seed = 7000 + static_cast<uint64_t>(i);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scenario s = ThesisScenarios(3, 1, seed)[0];
  const double rt = s.vehicle.turn_radius;
  const Eigen::Vector2d start(s.start.x, s.start.y);
  switch (i % kKinds) {
    case 0:
      *kind = "thesis distribution";
      s = ThesisScenarios(0, 1 + i / kKinds % 8, seed).back();
      break;
    case 1:
      *kind = "coincident targets";
      s.targets[1] = s.targets[0];
      break;
    case 2:
      *kind = "a target under the start";
      s.targets[0] = start;
      break;
    case 3: {
      *kind = "collinear targets";
      const Eigen::Vector2d a = s.targets[0], d = Eigen::Vector2d(u(rng), u(rng)).normalized();
      for (size_t k = 0; k < s.targets.size(); ++k) s.targets[k] = a + (0.7 * rt * k) * d;
      break;
    }
    case 4:
      *kind = "one target";
      s.targets.resize(1);
      break;
    case 5:
      *kind = "12 targets";
      s = ThesisScenarios(12, 1, seed)[0];
      break;
    case 6:
      *kind = "targets 100 Rt away";
      for (auto& t : s.targets) t = start + Eigen::Vector2d(100.0 * rt, 0.0) + 0.5 * rt * Eigen::Vector2d(u(rng), u(rng));
      break;
    case 7:
      *kind = "footprint of 1e-3 Rt";
      s.sensor = Footprint::Rectangle(1e-3 * rt, 2e-3 * rt);
      break;
    case 8:
      *kind = "footprint of 1e3 Rt";
      s.sensor = Footprint::Rectangle(1e3 * rt, 1e3 * rt);
      break;
    case 9:
      *kind = "disk sensor";
      s.sensor = Footprint::Disk((0.2 + 0.5 * (1.0 + u(rng))) * rt);
      break;
    case 10:
      *kind = "closed tour";
      s.tour = Tour::kClosed;
      break;
    default:
      *kind = "closed tour through disk regions, free start";
      s.tour = Tour::kClosed;
      s.free_start = true;
      s.start = {};
      s.regions.assign(s.targets.size(), 0.0);
      for (double& r : s.regions) r = (0.1 + 0.2 * (1.0 + u(rng))) * rt;
      break;
  }
  s.id = "property-" + std::to_string(i);
  return s;
}

class PlannerProperties : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerProperties, RefusesOrVerifiesWithinItsTimeLimit) {
  const auto registry = experiments::BuiltinRegistry();
  const auto planner = registry.Create(GetParam());
  const int count = EnvCount("SENSEPATH_PROPERTY_SCENARIOS", 12);
  PlanOptions options;
  options.time_limit_s = 0.5;
  double longest = 0.0;  // the longest wall of a plan, printed: how close the limit was
  std::string longest_what;
  for (int i = 0; i < count; ++i) {
    std::string kind;
    const Scenario s = PropertyScenario(i, &kind);
    const std::string what = GetParam() + " on scenario " + std::to_string(i) + " (" + kind + ")";
    const std::string missing = planner->capabilities().Missing(s);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = planner->Plan(s, options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (wall > longest) {
      longest = wall;
      longest_what = what + ", " + ToString(r.status);
    }
    EXPECT_EQ(r.message.find('\n'), std::string::npos) << what << ": " << r.message;
    if (!missing.empty()) {
      EXPECT_EQ(r.status, PlanStatus::kInvalidInput) << what << " needs " << missing;
      EXPECT_FALSE(r.message.empty()) << what;
      continue;
    }
    EXPECT_LE(wall, 1.1 * options.time_limit_s + 0.25) << what;
    EXPECT_NE(r.status, PlanStatus::kInvalidInput) << what << ": " << r.message;
    if (r.status == PlanStatus::kOk) {
      EXPECT_TRUE(r.usable()) << what << ": ok without a path";
    } else {
      EXPECT_FALSE(r.message.empty()) << what << ": " << ToString(r.status);
    }
    if (r.usable()) {
      EXPECT_EQ(VerifyPlan(s, r), "") << what;
      EXPECT_EQ(IndependentCheck(s, r), "") << what;
    }
  }
  std::printf("longest plan %.3f s under a %.1f s limit: %s\n", longest, options.time_limit_s,
              longest_what.c_str());
}

// How closely a planner keeps the same problem in another unit or frame.
//   - Scaled or moved, every planner gives the same status and length to 1e-6: the tree
//     searchers and `optimal` search in the start pose's frame with the turn radius as unit, the
//     constrained-end planners and `touring` in turning radii about the start, on a grid of
//     2^-32 of them (core/unit_frame.h), so that they see the same numbers to the last bit.
//   - Rotated or mirrored, the tree searchers, `optimal` and `touring` (which samples headings
//     from the start heading) give the same status and length to 1e-6. The constrained-end
//     planners grid headings from the start heading too, but their objective is evaluated in
//     world coordinates, and a rotation changes it in its last bits; a search that meets two
//     nearly equal local minima may then take the other. Measured on the property label's ten
//     scenarios: Dubins strings within 1e-3, linkage grids and bracketing 2 %, the local
//     optimizers on the linkage objective (kinked wherever a segment's turn changes side) 6.4 %.
struct Invariance {
  double tolerance;
  bool same_status;
};
bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
Invariance Expected(const std::string& planner, bool rotation_or_mirror) {
  if (!rotation_or_mirror) return {1e-6, true};
  if (StartsWith(planner, "dubins-")) return {5e-3, false};
  if (planner == "linkage-nlopt" || planner == "linkage-ipopt") return {0.15, false};
  if (StartsWith(planner, "linkage-")) return {5e-2, false};
  return {1e-6, true};  // the tree searchers, optimal, touring, and any planner added later
}

TEST_P(PlannerProperties, SameProblemInAnyUnitOrFrame) {
  const auto registry = experiments::BuiltinRegistry();
  const auto planner = registry.Create(GetParam());
  const int count = EnvCount("SENSEPATH_PROPERTY_INVARIANCE", 1);
  PlanOptions options;
  options.time_limit_s = 30.0;  // a safety net: a run it stops is not compared
  double worst[2] = {0.0, 0.0};  // largest relative change: scale or move, rotation or mirror
  for (const Scenario& s : ThesisScenarios(3, count, 8100)) {
    const PlanResult base = planner->Plan(s, options);
    if (base.status == PlanStatus::kTimeLimit) continue;
    const double rt = s.vehicle.turn_radius;
    struct Variant {
      std::string what;
      Scenario scenario;
      bool rotation_or_mirror;
    };
    const std::vector<Variant> variants = {
        {"scaled by 1/1700", Scaled(s, 1.0 / 1700.0), false},
        {"scaled by 1/17", Scaled(s, 1.0 / 17.0), false},
        {"scaled by 17", Scaled(s, 17.0), false},
        {"scaled by 1e4", Scaled(s, 1e4), false},
        {"moved by (2.3, -1.7) Rt", Moved(s, 0.0, 0.0, 0.0, 2.3 * rt, -1.7 * rt), false},
        {"rotated by 1.1 rad about the start", Moved(s, 1.1, s.start.x, s.start.y, 0.0, 0.0), true},
        {"mirrored", Mirrored(s), true},
    };
    for (const Variant& v : variants) {
      const PlanResult r = planner->Plan(v.scenario, options);
      const std::string what = GetParam() + " on " + s.id + " " + v.what;
      if (r.status == PlanStatus::kTimeLimit) continue;
      const Invariance expected = Expected(GetParam(), v.rotation_or_mirror);
      if (base.length > 0.0)
        worst[v.rotation_or_mirror] = std::max(worst[v.rotation_or_mirror],
                                               std::abs(r.length / r.turn_radius - base.length / base.turn_radius) /
                                                   (base.length / base.turn_radius));
      if (expected.same_status) {
        EXPECT_EQ(r.status, base.status) << what << ": " << r.message;
      }
      EXPECT_NEAR(r.length / r.turn_radius, base.length / base.turn_radius,
                  expected.tolerance * base.length / base.turn_radius)
          << what;
    }
  }
  std::cout << GetParam() << ": largest relative change " << worst[0] << " scaled or moved, "
            << worst[1] << " rotated or mirrored\n";
}

INSTANTIATE_TEST_SUITE_P(Registry, PlannerProperties, ::testing::ValuesIn(PlannerNames()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace sensepath::testing
