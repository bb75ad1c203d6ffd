// The tour lower bound against what is known to be no shorter than the optimum: the path of
// every registered planner, a brute-force chain of Dubins paths through a fine grid of sensing
// configurations, and OptimalDTSPN's published upper bounds; and its own properties: it never
// decreases under refinement and is the same, in turning radii, for a similar scenario.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sensepath/bounds/tour_bound.h"
#include "sensepath/core/angle.h"
#include "sensepath/core/sense.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/experiments/builtin.h"
#include "support/dtspn.h"
#include "support/scenarios.h"

namespace sensepath::bounds {
namespace {

using dubins::DubinsShortestLength;

// Scenarios small enough for every planner: the thesis world, and the demo with disk sensing,
// closed tours and a free start.
std::vector<Scenario> SmallScenarios() {
  std::vector<Scenario> out = testing::ThesisScenarios(2, 2, 5);
  for (const Scenario& s : testing::ThesisScenarios(3, 2, 9)) out.push_back(s);
  const Scenario demo = experiments::DemoScenario();
  out.push_back(demo);
  Scenario s = demo;
  s.sensor = Footprint::Disk(0.35 * demo.vehicle.turn_radius);
  out.push_back(s);
  s = demo;
  s.regions = {0.2 * demo.vehicle.turn_radius, 0.0, 0.3 * demo.vehicle.turn_radius};
  out.push_back(s);
  s = demo;
  s.tour = Tour::kClosed;
  out.push_back(s);
  s.free_start = true;
  s.start = {};
  out.push_back(s);
  return out;
}

TourBoundOptions Quick() {
  TourBoundOptions o;
  o.max_rounds = 12;
  return o;
}

TEST(TourBound, NeverAboveAnyRegisteredPlannersPath) {
  // Without an upper bound, and with the longest planner path as one (which lets the bound drop
  // cells that cannot hold a path shorter than it): never above any planner's path.
  const auto registry = experiments::BuiltinRegistry();
  int compared = 0;
  for (const Scenario& s : SmallScenarios()) {
    std::vector<std::pair<std::string, double>> lengths;
    for (const auto& e : registry.entries()) {
      if (!e.capabilities.Missing(s).empty()) continue;
      PlanOptions po;
      po.time_limit_s = 0.3;  // the slow optimizers return their best path so far
      const PlanResult r = registry.Create(e.name)->Plan(s, po);
      if (r.usable()) lengths.emplace_back(e.name, r.length);
    }
    ASSERT_FALSE(lengths.empty()) << s.id;
    double longest = 0.0;
    for (const auto& [name, length] : lengths) longest = std::max(longest, length);
    TourBoundOptions o = Quick();
    o.max_rounds = 60;
    for (const TourBound& b : {TourLowerBound(s, Quick()), TourLowerBound(s, o, longest)}) {
      ASSERT_NE(b.status, PlanStatus::kInvalidInput) << b.message;
      for (const auto& [name, length] : lengths) {
        ++compared;
        // Planners sense with a 1e-6 slack on the footprint's edges (core/sense.h).
        EXPECT_LE(b.lower_bound, length * (1.0 + 1e-9) + 1e-5) << name << " on " << s.id;
      }
    }
  }
  EXPECT_GT(compared, 80);
}

// The shortest chain of Dubins paths from the start through one grid configuration on the
// boundary of each disk region, over every order (1-2 targets): a path that senses every target,
// so no shorter than the optimum.
double BruteForceDisks(const Scenario& s, int angles, int headings) {
  const double rho = s.vehicle.turn_radius;
  std::vector<std::vector<Pose>> grid(s.targets.size());
  for (size_t i = 0; i < s.targets.size(); ++i) {
    const double r = s.region(i);
    for (int a = 0; a < angles; ++a) {
      const double phi = kTwoPi * a / angles;
      for (int h = 0; h < headings; ++h)
        grid[i].push_back({s.targets[i].x() + r * std::cos(phi), s.targets[i].y() + r * std::sin(phi),
                           kTwoPi * h / headings});
    }
  }
  std::vector<int> order(s.targets.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  double best = std::numeric_limits<double>::infinity();
  do {
    // Dynamic programme along the order over grid configurations.
    std::vector<double> cost;
    for (const Pose& q : grid[order[0]]) cost.push_back(DubinsShortestLength(s.start, q, rho));
    for (size_t k = 1; k < order.size(); ++k) {
      std::vector<double> next(grid[order[k]].size(), std::numeric_limits<double>::infinity());
      for (size_t j = 0; j < next.size(); ++j)
        for (size_t i = 0; i < cost.size(); ++i)
          next[j] = std::min(next[j], cost[i] + DubinsShortestLength(grid[order[k - 1]][i],
                                                                     grid[order[k]][j], rho));
      cost = next;
    }
    if (s.closed())
      for (size_t i = 0; i < cost.size(); ++i)
        cost[i] += DubinsShortestLength(grid[order.back()][i], s.start, rho);
    best = std::min(best, *std::min_element(cost.begin(), cost.end()));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(TourBound, NeverAboveABruteForceGridOptimumOnTinyInstances) {
  for (int k = 0; k < 6; ++k) {
    Scenario s;
    s.vehicle.turn_radius = 1.0;
    s.start = {0.0, 0.0, 0.3 * k};
    s.tour = k % 2 ? Tour::kClosed : Tour::kOpen;
    s.targets = {{2.0 + 0.5 * k, 1.0 - 0.4 * k}};
    s.regions = {0.3 + 0.1 * k};
    if (k >= 2) {
      s.targets.push_back({-1.0 + 0.3 * k, 2.5});
      s.regions.push_back(0.5);
    }
    const double grid = BruteForceDisks(s, 24, 24);
    TourBoundOptions o;
    o.max_rounds = 40;
    const TourBound b = TourLowerBound(s, o, grid);
    EXPECT_LE(b.lower_bound, grid + 1e-9) << k;
    EXPECT_GT(b.lower_bound, 0.5 * grid) << k;  // and not a trivial bound
  }
}

TEST(TourBound, NeverAboveTheStraightPathToATargetJustAhead) {
  // A target 10 units ahead of the front edge of a short, wide footprint is sensed by flying 10
  // straight, where it enters through the front edge; an entry through the sides (1000 across)
  // or the rear edge (110 ahead) is farther, so a bound that left out the front edge would pass 10.
  for (const double heading : {0.0, 2.0}) {
    Scenario s;
    s.vehicle.turn_radius = 1700.0;
    s.sensor = Footprint::Rectangle(100.0, 2000.0);
    s.start = {30.0, -20.0, heading};
    s.targets = {s.start.position() + 60.0 * Eigen::Vector2d(std::cos(heading), std::sin(heading))};
    TourBoundOptions o;
    o.max_rounds = 200;
    const TourBound b = TourLowerBound(s, o, 10.0);
    ASSERT_NE(b.status, PlanStatus::kInvalidInput) << b.message;
    EXPECT_LE(b.lower_bound, 10.0 * (1.0 + 1e-9)) << heading;
    EXPECT_GT(b.lower_bound, 5.0) << heading;
  }
}

// The shortest closed chain of Dubins paths through one grid configuration on the boundary of
// each disk region, over every order, starting anywhere: a closed tour that senses every
// target, so no shorter than the optimum of the free-start problem.
double BruteForceFreeTour(const Scenario& s, int angles, int headings) {
  const double rho = s.vehicle.turn_radius;
  std::vector<std::vector<Pose>> grid(s.targets.size());
  for (size_t i = 0; i < s.targets.size(); ++i)
    for (int a = 0; a < angles; ++a)
      for (int h = 0; h < headings; ++h) {
        const double phi = kTwoPi * a / angles;
        grid[i].push_back({s.targets[i].x() + s.region(i) * std::cos(phi),
                           s.targets[i].y() + s.region(i) * std::sin(phi), kTwoPi * h / headings});
      }
  std::vector<int> order(s.targets.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  double best = std::numeric_limits<double>::infinity();
  do {  // order[0] = 0: a cycle may start at any of its sets
    for (const Pose& first : grid[0]) {
      std::vector<double> cost = {0.0};
      std::vector<Pose> at = {first};
      for (size_t k = 1; k < order.size(); ++k) {
        std::vector<double> next(grid[order[k]].size(), std::numeric_limits<double>::infinity());
        for (size_t j = 0; j < next.size(); ++j)
          for (size_t i = 0; i < cost.size(); ++i)
            next[j] = std::min(next[j], cost[i] + DubinsShortestLength(at[i], grid[order[k]][j], rho));
        cost = next;
        at = grid[order[k]];
      }
      for (size_t i = 0; i < cost.size(); ++i)
        best = std::min(best, cost[i] + DubinsShortestLength(at[i], first, rho));
    }
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

TEST(TourBound, FreeStartNeverAboveABruteForceGridTour) {
  for (int k = 0; k < 3; ++k) {
    Scenario s;
    s.vehicle.turn_radius = 1.0;
    s.tour = Tour::kClosed;
    s.free_start = true;
    s.targets = {{0.0, 0.0}, {3.0 + 0.5 * k, 0.5 - 0.4 * k}, {1.0 - 0.3 * k, 2.5}};
    s.regions = {0.4, 0.3 + 0.1 * k, 0.5};
    const double grid = BruteForceFreeTour(s, 12, 12);
    TourBoundOptions o;
    o.max_rounds = 40;
    for (const double upper : {std::numeric_limits<double>::infinity(), grid}) {
      const TourBound b = TourLowerBound(s, o, upper);
      ASSERT_NE(b.status, PlanStatus::kInvalidInput) << b.message;
      EXPECT_LE(b.lower_bound, grid + 1e-9) << k;
      EXPECT_GT(b.lower_bound, 0.5 * grid) << k;
      std::printf("free start %d: lower %.4f, grid tour %.4f\n", k, b.lower_bound, grid);
    }
  }
}

TEST(TourBound, NeverDecreasesUnderRefinement) {
  for (const Scenario& s : SmallScenarios()) {
    double previous = 0.0;
    for (const int rounds : {1, 3, 6, 10}) {
      TourBoundOptions o;
      o.max_rounds = rounds;
      const TourBound b = TourLowerBound(s, o);
      EXPECT_GE(b.lower_bound, previous) << s.id << " rounds " << rounds;
      previous = b.lower_bound;
      for (size_t k = 1; k < b.progress.size(); ++k)
        EXPECT_GE(b.progress[k].lower_bound, b.progress[k - 1].lower_bound);
    }
  }
}

TEST(TourBound, OwnPathSensesEveryTargetAndIsAsLongAsItsUpperBound) {
  // The bound's own path (a given start, no upper bound given) re-flown from the scenario's
  // start: it senses every target, an open one first senses the last of them at its end, a
  // closed one ends at the start pose, and its length is the upper bound stated.
  int paths = 0;
  for (const Scenario& s : SmallScenarios()) {
    if (s.free_start) continue;
    TourBoundOptions o;
    o.max_rounds = 30;
    const TourBound b = TourLowerBound(s, o);
    ASSERT_NE(b.status, PlanStatus::kInvalidInput) << b.message;
    if (b.upper_path.empty()) continue;
    ++paths;
    const Path& path = b.upper_path;
    EXPECT_EQ(path.start().x, s.start.x);
    EXPECT_EQ(path.start().y, s.start.y);
    EXPECT_EQ(path.start().heading, s.start.heading);
    EXPECT_EQ(path.turn_radius(), s.vehicle.turn_radius);
    EXPECT_NEAR(path.length(), b.upper_bound, 1e-9 * b.upper_bound) << s.id;
    EXPECT_LE(b.lower_bound, b.upper_bound) << s.id;
    double last = 0.0;
    for (const auto& sensed : Sense(s, path)) {
      ASSERT_TRUE(sensed.has_value()) << s.id;
      last = std::max(last, *sensed);
    }
    if (s.closed()) {
      const Pose end = path.end();
      EXPECT_NEAR(end.x, s.start.x, 1e-6 * s.vehicle.turn_radius) << s.id;
      EXPECT_NEAR(end.y, s.start.y, 1e-6 * s.vehicle.turn_radius) << s.id;
      EXPECT_NEAR(std::remainder(end.heading - s.start.heading, kTwoPi), 0.0, 1e-6) << s.id;
    } else {
      EXPECT_NEAR(last, path.length(), 1e-6 * path.length()) << s.id;
    }
  }
  EXPECT_GE(paths, 6);  // a relaxed optimum's cells give a path on most of them
}

Scenario Similar(const Scenario& s, double scale, double turn, const Eigen::Vector2d& shift) {
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(turn).toRotationMatrix();
  Scenario t = s;
  t.vehicle.turn_radius *= scale;
  for (auto& p : t.targets) p = scale * (rot * p) + shift;
  for (auto& r : t.regions) r *= scale;
  const Eigen::Vector2d start = scale * (rot * s.start.position()) + shift;
  t.start = {start.x(), start.y(), s.start.heading + turn};
  if (s.free_start) t.start = {};
  if (s.sensor.is_disk()) {
    t.sensor = Footprint::Disk(scale * s.sensor.radius());
  } else {
    std::vector<Eigen::Vector2d> v = s.sensor.vertices();
    for (auto& p : v) p *= scale;
    t.sensor = Footprint::Polygon(v);
  }
  return t;
}

TEST(TourBound, SameInTurningRadiiForAScaledTranslatedRotatedScenario) {
  // The first relaxation with interval-bound edges is the same problem in turning radii, so its
  // bound is the same up to rounding (an edge's branch and bound is the same only to its
  // tolerance, and the tours it lifts differ with it). Refinement splits the cells of the
  // relaxed optimum, and where two relaxed tours tie to rounding the two scenarios may split
  // different cells: the refined bounds are both valid and close, not equal.
  TourBoundOptions first;
  first.max_rounds = 1;
  first.edge.max_splits = 0;
  for (const Scenario& s : SmallScenarios()) {
    const Scenario t = Similar(s, 0.37, 1.1, {-250.0, 900.0});
    const double rs = s.vehicle.turn_radius, rt = t.vehicle.turn_radius;
    const double base = TourLowerBound(s, first).lower_bound / rs;
    EXPECT_NEAR(TourLowerBound(t, first).lower_bound / rt, base, 1e-7 * (1.0 + base)) << s.id;
    const double refined = TourLowerBound(s, Quick()).lower_bound / rs;
    EXPECT_NEAR(TourLowerBound(t, Quick()).lower_bound / rt, refined, 0.05 * refined) << s.id;
  }
}

TEST(TourBound, NeverAboveOptimalDtspnsUpperBound) {
  for (const auto& tour : testing::ReadDtspnTours()) {
    const Scenario s = testing::DtspnScenario(tour);
    const TourBound b = TourLowerBound(s, {}, tour.upper_bound, 3.0);
    ASSERT_NE(b.status, PlanStatus::kInvalidInput) << b.message;
    EXPECT_LE(b.lower_bound, tour.upper_bound) << tour.name;
    EXPECT_GT(b.lower_bound, 0.5 * tour.upper_bound) << tour.name;
    std::printf("%s: lower %.4f (reference lower %.4f, upper %.4f) in %d rounds, %d cells\n",
                tour.name.c_str(), b.lower_bound, tour.lower_bound, tour.upper_bound, b.rounds,
                b.cells);
  }
}

TEST(TourBound, ManyRegionsInARowNeverAboveTheStraightPath) {
  // n disk regions in a row ahead of the start: the straight line that reaches the last one is
  // the shortest path that senses them all, n - 0.3 turn radii, so the bound may not pass it.
  // 14 regions are solved by the dynamic programme (at most 16 sets), 18 by best-first search.
  for (const int n : {14, 18}) {
    Scenario s;
    s.vehicle.turn_radius = 1.0;
    s.start = {0.0, 0.0, 0.0};
    for (int k = 1; k <= n; ++k) {
      s.targets.push_back({static_cast<double>(k), 0.0});
      s.regions.push_back(0.3);
    }
    const double straight = n - 0.3;
    TourBoundOptions o;
    o.max_rounds = 5;
    const TourBound b = TourLowerBound(s, o, straight);
    ASSERT_NE(b.status, PlanStatus::kInvalidInput) << b.message;
    EXPECT_LE(b.lower_bound, straight + 1e-9) << n;
    // Loose after a few rounds (the first cells' position disks are close to each other, so
    // their edges are near the straight distance between them), but not trivial.
    EXPECT_GT(b.lower_bound, 0.55 * straight) << n;
  }
}

TEST(TourBound, StopsAtItsMemoryLimitKeepingAValidBound) {
  // A limit of a few kilobytes of edge tables: the bound must stop by memory, not by rounds or
  // time, and what it has reached must still lie below one without that limit.
  // The same refinement without the limit runs a few rounds further (it never decreases).
  const Scenario s = experiments::DemoScenario();
  TourBoundOptions o;
  const TourBound tight = TourLowerBound(s, o, std::numeric_limits<double>::infinity(), 20.0, 0.05);
  o.max_rounds = tight.rounds + 4;
  const TourBound roomy = TourLowerBound(s, o, std::numeric_limits<double>::infinity(), 20.0);
  EXPECT_EQ(tight.status, PlanStatus::kMemoryLimit) << tight.message;
  EXPECT_EQ(roomy.status, PlanStatus::kStepLimit) << roomy.message;
  EXPECT_NE(tight.message.find("memory"), std::string::npos) << tight.message;
  EXPECT_GT(tight.lower_bound, 0.0);
  EXPECT_LE(tight.lower_bound, roomy.lower_bound * (1.0 + 1e-12));
  EXPECT_EQ(TourLowerBound(s, o, std::numeric_limits<double>::infinity(), 1.0, -1.0).status,
            PlanStatus::kInvalidInput);
}

TEST(TourBound, BadInputIsInvalidInput) {
  Scenario s = experiments::DemoScenario();
  s.vehicle.turn_radius = -1.0;
  EXPECT_EQ(TourLowerBound(s).status, PlanStatus::kInvalidInput);
  TourBoundOptions o;
  o.arc_pieces = 0;
  const TourBound b = TourLowerBound(experiments::DemoScenario(), o);
  EXPECT_EQ(b.status, PlanStatus::kInvalidInput);
  EXPECT_NE(b.message.find("arc_pieces"), std::string::npos) << b.message;
}

}  // namespace
}  // namespace sensepath::bounds
