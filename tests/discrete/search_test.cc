// The searchers: every planner's path re-flown, optimal against exhaustive enumeration of the
// tree, the tabulated heuristic against exhaustive one-target distances, converged LRTA* against
// optimal, limits, determinism.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>

#include "sensepath/core/registry.h"
#include "sensepath/discrete/heuristic.h"
#include "sensepath/discrete/register.h"
#include "sensepath/discrete/sensing_table.h"
#include "support/scenarios.h"

namespace sensepath::discrete {
namespace {

PlannerRegistry Registry() {
  PlannerRegistry r;
  RegisterDiscretePlanners(r);
  return r;
}

int Steps(const PlanResult& r, double step_rad) {
  return static_cast<int>(std::lround(r.length / (step_rad * r.turn_radius)));
}

// No right turn within two steps of a left, nor a left within two of a right.
bool RespectsLookBack(const Path& path, double ds) {
  std::vector<SegmentKind> steps;
  for (const Segment& s : path.segments())
    for (long k = 0; k < std::lround(s.length / ds); ++k) steps.push_back(s.kind);
  for (size_t i = 0; i < steps.size(); ++i)
    for (size_t j = i + 1; j < std::min(steps.size(), i + 3); ++j)
      if ((steps[i] == SegmentKind::kLeft && steps[j] == SegmentKind::kRight) ||
          (steps[i] == SegmentKind::kRight && steps[j] == SegmentKind::kLeft))
        return false;
  return true;
}

// Fewest steps of the tree that sense every target, by depth-first enumeration of every path
// up to `max_depth` (-1 if none); independent of the planners' searches.
int Exhaustive(const TreeModel& model, int max_depth) {
  int best = -1;
  std::function<void(const NodeState&)> dfs = [&](const NodeState& n) {
    if (n.sensed == model.all()) {
      if (best < 0 || n.depth < best) best = n.depth;
      return;
    }
    if (n.depth >= max_depth || (best >= 0 && n.depth + 1 >= best)) return;
    for (Move m : {Move::kLeft, Move::kRight, Move::kStraight})
      if (model.Allowed(n, m)) dfs(model.Step(n, m));
  };
  dfs(model.Root());
  return best;
}

// Scenarios whose targets lie close to the start so that the tree's optimum is shallow.
std::vector<Scenario> NearScenarios(int count, int max_targets, uint64_t seed, double radius) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Scenario> out;
  for (int k = 0; k < count; ++k) {
    Scenario s;
    s.id = "near" + std::to_string(k);
    s.start = {0, 0, 3.14159 * u(rng)};
    const int n = 1 + k % max_targets;
    for (int i = 0; i < n; ++i) s.targets.push_back({radius * u(rng), radius * u(rng)});
    out.push_back(s);
  }
  return out;
}

TEST(DiscreteSearch, EveryPlannerIsVerifiedOnSeededScenarios) {
  const PlannerRegistry registry = Registry();
  struct Case {
    std::string name;
    KeyValues kv;
    int count;
    double time_limit;
  };
  const std::vector<Case> cases = {
      {"potential-single", {}, 500, 0}, {"potential-multi", {}, 500, 0},
      {"branch-single", {}, 500, 0},    {"branch-multi", {}, 500, 0},
      {"optimal", {}, 500, 2.0},        {"nilrta", {{"run_limit", "300"}}, 200, 0},
      {"lrta", {}, 40, 0.05},
  };
  for (const Case& c : cases) {
    const auto planner = registry.Create(c.name, c.kv);
    int step_limited = 0;
    for (const Scenario& s : testing::ThesisScenarios(0, c.count, 11)) {
      PlanOptions o;
      if (c.time_limit > 0) o.time_limit_s = c.time_limit;
      const PlanResult r = planner->Plan(s, o);
      if (c.name == "potential-multi" && r.status == PlanStatus::kStepLimit) {
        ++step_limited;  // no convergence guarantee (§3.3.2): a status, never a wrong answer
        continue;
      }
      ASSERT_TRUE(r.senses_all) << c.name << " " << s.id << ": " << r.message;
      EXPECT_TRUE(r.status == PlanStatus::kOk || r.status == PlanStatus::kTimeLimit)
          << c.name << " " << s.id << ": " << ToString(r.status);
      EXPECT_EQ(testing::IndependentCheck(s, r), "") << c.name << " " << s.id;
      EXPECT_EQ(r.order.size(), s.targets.size());
      EXPECT_TRUE(RespectsLookBack(r.path, o.step_length(1700))) << c.name << " " << s.id;
    }
    EXPECT_LE(step_limited, c.count / 50) << c.name;
  }
}

TEST(DiscreteSearch, OptimalEqualsExhaustiveEnumeration) {
  const PlannerRegistry registry = Registry();
  struct Tree {
    double step;
    std::string shape, sensing;
  };
  for (const Tree& t : {Tree{0.7, "full", "nodes"}, Tree{0.5, "pruned", "nodes"},
                        Tree{0.7, "full", "along"}}) {
    const auto optimal = registry.Create(
        "optimal", {{"tree", t.shape}, {"sensing", t.sensing}, {"table_cell", "0.012"}});
    int compared = 0;
    for (const Scenario& s : NearScenarios(60, 3, 5, 3500)) {
      const TreeModel model(s, t.step, TreeShapeFromString(t.shape), SensingRuleFromString(t.sensing));
      const int truth = Exhaustive(model, 9);
      if (truth < 0) continue;
      PlanOptions o;
      o.step_rad = t.step;
      const PlanResult r = optimal->Plan(s, o);
      ASSERT_TRUE(r.senses_all) << s.id;
      EXPECT_EQ(Steps(r, t.step), truth) << s.id << " step " << t.step << " " << t.shape;
      EXPECT_TRUE(r.details["proved_optimal"].get<bool>());
      ++compared;
    }
    EXPECT_GE(compared, 15) << t.step;
  }
}

TEST(DiscreteSearch, TabulatedHeuristicNeverExceedsExhaustiveOneTargetSteps) {
  // Single targets in the body frame of a vehicle at the origin, every look-back state.
  for (double step : {0.5, 0.3}) {
    // Built here, never read from the disk cache, so the test checks this build's code. The
    // tree's unit is the turn radius: the thesis footprint in turn radii, 20 ft cells.
    SensingTable::Config config;
    config.step_rad = step;
    config.pruned = true;
    config.cell = 20.0 / 1700.0;
    const auto table =
        std::make_unique<SensingTable>(config, Footprint::Rectangle(820.0 / 1700, 2000.0 / 1700));
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-2500, 2500);
    int exact = 0, total = 0;
    for (int k = 0; k < 120; ++k) {
      Scenario one;
      one.targets = {{u(rng), u(rng)}};
      const TreeModel model(one, step, TreeShape::kPruned, SensingRule::kNodes);
      for (Move last : {Move::kNone, Move::kLeft, Move::kRight})
        for (Move before : {Move::kStraight, Move::kLeft}) {
          if ((last == Move::kRight && before == Move::kLeft)) continue;
          NodeState root = model.Root();
          root.last = last;
          root.before = before;
          if (root.sensed == model.all()) continue;
          // Exhaustive from this look-back state.
          int best = -1;
          std::function<void(const NodeState&)> dfs = [&](const NodeState& n) {
            if (n.sensed == model.all()) {
              if (best < 0 || n.depth < best) best = n.depth;
              return;
            }
            if (n.depth >= 9 || (best >= 0 && n.depth + 1 >= best)) return;
            for (Move m : {Move::kLeft, Move::kRight, Move::kStraight})
              if (model.Allowed(n, m)) dfs(model.Step(n, m));
          };
          dfs(root);
          const Eigen::Vector2d q = root.frame.ToBody(model.scenario().targets[0]);
          const int h = table->Steps(table->StateIndex(last, before), q.x(), q.y());
          if (best < 0) continue;  // deeper than the enumeration: nothing to compare
          EXPECT_LE(h, best) << "q " << q.transpose() << " step " << step;
          exact += h == best;
          ++total;
        }
    }
    std::cout << "step " << step << ": table exact on " << exact << " of " << total
              << " points (20 ft cells)\n";
    EXPECT_GT(exact, total * 6 / 10) << "the table should be exact on most points";
  }
}

TEST(DiscreteSearch, ATableMappedFromItsCacheFileIsTheTableBuilt) {
  // In the test's working directory, inside the build tree.
  const std::string file = "sensing_table_test.bin";
  std::remove(file.c_str());
  SensingTable::Config config;
  config.step_rad = 0.4;
  config.cell = 0.02;
  const Footprint sensor = Footprint::Rectangle(820.0 / 1700, 2000.0 / 1700);
  const SensingTable built(config, sensor, file, "key A");
  const SensingTable mapped(config, sensor, file, "key A");
  const SensingTable other_key(config, sensor, file, "key B");  // rebuilt, saved over it
  EXPECT_FALSE(built.loaded_from_disk());
  EXPECT_TRUE(mapped.loaded_from_disk());
  EXPECT_FALSE(other_key.loaded_from_disk());
  // A truncated file is not read: the table is built again.
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  const SensingTable after_truncation(config, sensor, file, "key B");
  EXPECT_FALSE(after_truncation.loaded_from_disk());
  EXPECT_EQ(mapped.bytes(), built.bytes());
  EXPECT_EQ(mapped.max_level(), built.max_level());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int k = 0; k < 20000; ++k) {
    const double x = u(rng), y = u(rng);
    for (Move last : {Move::kNone, Move::kLeft, Move::kRight, Move::kStraight})
      for (Move before : {Move::kNone, Move::kLeft, Move::kRight, Move::kStraight}) {
        const int state = built.StateIndex(last, before);
        ASSERT_EQ(mapped.StateIndex(last, before), state);
        ASSERT_EQ(mapped.Steps(state, x, y), built.Steps(state, x, y)) << x << " " << y;
        ASSERT_EQ(after_truncation.Steps(state, x, y), built.Steps(state, x, y));
      }
  }
  std::remove(file.c_str());
}

TEST(DiscreteSearch, ConvergedLrtaWithAdmissibleHeuristicEqualsOptimal) {
  const PlannerRegistry registry = Registry();
  const double step = 0.4706;  // full tree, quick to converge
  const auto optimal = registry.Create("optimal", {{"table_cell", "0.012"}});
  const auto lrta_near = registry.Create("lrta", {{"heuristic", "near"}});
  const auto lrta_table = registry.Create("lrta", {{"heuristic", "table"}, {"table_cell", "0.012"}});
  const auto lrta_clean = registry.Create("lrta", {{"heuristic", "far"}, {"clean_tree", "true"}});
  const auto lrta_listing = registry.Create("lrta", {{"heuristic", "listing"}, {"cull", "listing"}});
  int listing_longer = 0, listing_extra = 0, n = 0;
  for (const Scenario& s : testing::ThesisScenarios(3, 30, 21)) {
    PlanOptions o;
    o.step_rad = step;
    const int best = Steps(optimal->Plan(s, o), step);
    for (const auto* p : {&lrta_near, &lrta_table, &lrta_clean}) {
      const PlanResult r = (*p)->Plan(s, o);
      ASSERT_EQ(r.status, PlanStatus::kOk) << s.id;
      ASSERT_TRUE(r.details["converged"].get<bool>()) << s.id;
      EXPECT_EQ(Steps(r, step), best) << s.id << " " << r.details["heuristic"];
    }
    const int l = Steps(lrta_listing->Plan(s, o), step);
    EXPECT_GE(l, best) << s.id;  // optimal is never longer
    listing_longer += l > best;
    listing_extra += l - best;
    ++n;
  }
  // With the listing's inadmissible heuristic converged LRTA* may miss the optimum.
  std::cout << "listing heuristic: longer than optimal on " << listing_longer << " of " << n
            << " scenarios, " << listing_extra << " steps in all\n";
}

TEST(DiscreteSearch, NilrtaNeverLongerThanPotentialSingle) {
  const PlannerRegistry registry = Registry();
  const auto greedy = registry.Create("potential-single");
  const auto nilrta = registry.Create("nilrta", {{"run_limit", "200"}});
  for (const Scenario& s : testing::ThesisScenarios(0, 150, 3)) {
    const PlanResult g = greedy->Plan(s), r = nilrta->Plan(s);
    ASSERT_TRUE(r.senses_all) << s.id;
    EXPECT_LE(r.length, g.length + 1e-6) << s.id;
  }
}

TEST(DiscreteSearch, SameSeedSameOutput) {
  const PlannerRegistry registry = Registry();
  for (const std::string name : {"lrta", "nilrta", "branch-single", "branch-multi", "optimal"}) {
    const auto planner = registry.Create(name);
    for (const Scenario& s : testing::ThesisScenarios(4, 4, 8)) {
      PlanOptions o;
      o.seed = 42;
      o.step_rad = 0.3;
      const PlanResult a = planner->Plan(s, o), b = planner->Plan(s, o);
      EXPECT_EQ(a.path.ToString(), b.path.ToString()) << name << " " << s.id;
      EXPECT_EQ(a.stats.iterations, b.stats.iterations) << name;
      EXPECT_EQ(a.stats.nodes_expanded, b.stats.nodes_expanded) << name;
    }
  }
}

TEST(DiscreteSearch, PotentialMultiHandlesTheDegenerateFieldsAndTheStepCap) {
  const PlannerRegistry registry = Registry();
  const auto multi = registry.Create("potential-multi");
  // §3.3.2: on the perpendicular bisector of two targets, and with every target straight
  // behind, F = 0; the field falls back to the nearest target's pull for those steps.
  for (const auto& targets : {std::vector<Eigen::Vector2d>{{0, 3000}, {0, -3000}},
                              std::vector<Eigen::Vector2d>{{-3000, 0}, {-5000, 0}}}) {
    Scenario s;
    s.targets = targets;
    const PlanResult r = multi->Plan(s);
    EXPECT_EQ(r.status, PlanStatus::kOk) << r.message;
    EXPECT_TRUE(r.senses_all);
    EXPECT_GE(r.details["degenerate_steps"].get<int>(), 1);
    EXPECT_EQ(testing::IndependentCheck(s, r), "");
  }
  Scenario far;
  far.targets = {{30000, 0}};
  const PlanResult capped = registry.Create("potential-multi", {{"max_steps", "3"}})->Plan(far);
  EXPECT_EQ(capped.status, PlanStatus::kStepLimit);
  EXPECT_FALSE(capped.senses_all);
}

TEST(DiscreteSearch, InitialHeuristicsOfTheProseAndTheListing) {
  // Vehicle at the origin heading +x; N = (3000, 0) nearest, F = (3000, 4000) farthest from N.
  // The estimates are in the tree's unit, turn radii (1700 ft); dS = 300 ft.
  Scenario s;
  s.targets = {{3000, 0}, {3000, 4000}};
  const TreeModel model(s, 300.0 / 1700.0, TreeShape::kAuto, SensingRule::kNodes);
  const Frame f = model.Root().frame;
  const double ft = 1.0 / 1700.0, ds = 300 * ft;
  const InitialHeuristicEvaluator far(InitialHeuristic::kFar, model),
      near(InitialHeuristic::kNear, model), listing(InitialHeuristic::kListing, model);
  EXPECT_NEAR(far(f, 0), (5000 - 1000) * ft, 1e-12);
  EXPECT_NEAR(near(f, 0), (3000 - 1000) * ft - ds + (4000 - 2000) * ft - 2 * ds, 1e-12);
  EXPECT_NEAR(listing(f, 0), (5000 - 1000) * ft - ds + (4000 - 2000) * ft - 2 * ds, 1e-12);
  EXPECT_NEAR(near(f, 1), (5000 - 1000) * ft, 1e-12);
  EXPECT_NEAR(listing(f, 1), (5000 - 1000) * ft, 1e-12);
  EXPECT_EQ(near(f, 3), 0);
  // Away from the root: at (3000, 2000) heading +y both targets are 2000 ft away, N is the
  // first of them; the clipped terms vanish below one sensor half-width plus dS.
  const Frame g = Frame::FromPose({3000 * ft, 2000 * ft, 1.5707963267948966});
  EXPECT_NEAR(far(g, 0), (2000 - 1000) * ft, 1e-12);
  EXPECT_NEAR(near(g, 0), (2000 - 1000) * ft - ds + (4000 - 2000) * ft - 2 * ds, 1e-12);
  EXPECT_NEAR(near(Frame::FromPose({3000 * ft, 500 * ft, 0.0}), 2), 0.0, 1e-12);
}

}  // namespace
}  // namespace sensepath::discrete
