// touring against outside references: OptimalDTSPN's certified lower bounds and best tours on
// the DTSPN instances of tests/data/dtspn, the exact tree search `optimal` on thesis scenarios,
// a brute-force grid over the sensing configurations of tiny instances, and similarity
// invariance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/verify.h"
#include "sensepath/discrete/register.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/touring/planner.h"
#include "sensepath/touring/register.h"
#include "support/cli.h"
#include "support/dtspn.h"
#include "support/scenarios.h"

namespace sensepath::touring {
namespace {

PlannerRegistry Registry() {
  PlannerRegistry r;
  RegisterTouringPlanners(r);
  discrete::RegisterDiscretePlanners(r);
  return r;
}

// Coarser than the defaults, to keep the tests quick; refinement recovers the continuum.
const KeyValues kQuick = {{"headings", "8"}, {"positions", "8"}};

// Every path touring returns must pass verify and the independent re-fly.
void ExpectValid(const Scenario& s, const PlanResult& r) {
  EXPECT_EQ(r.status, PlanStatus::kOk) << s.id << ": " << r.message;
  EXPECT_TRUE(r.usable()) << s.id;
  EXPECT_EQ(VerifyPlan(s, r), "") << s.id;
  EXPECT_EQ(testing::IndependentCheck(s, r), "") << s.id;
}

TEST(Touring, DtspnToursAreNeverBelowTheLowerBoundAndWithinATenthPercentOfTheBestPublished) {
  const auto touring = Registry().Create("touring", kQuick);
  for (const testing::DtspnTour& t : testing::ReadDtspnTours()) {
    const Scenario s = testing::DtspnScenario(t);
    const PlanResult r = touring->Plan(s);
    ExpectValid(s, r);
    // A valid tour below the certified lower bound would be a bug (in touring or in verify).
    EXPECT_GE(r.length, t.lower_bound * (1.0 - 1e-9)) << t.name;
    EXPECT_LE(r.length, t.upper_bound * 1.001) << t.name;
  }
}

// The search over orders on an instance where most disks overlap (radius = turning radius = 1):
// OptimalDTSPN's best tour visits 15 of its 25 regions and senses the other 10 in passing. A
// search that makes every region a visit of its own, or stays in the first local optimum, ends
// 5-9 % above that tour; one that lets legs sense regions in passing comes within a percent,
// and 0.2 % above it while the order is chosen on sampled costs only; searching the order again
// on the refined route (moves refined where they act, the search's next orders, restarts)
// comes within a tenth of a percent.
TEST(Touring, FindsToursThroughOverlappingDisksWithinATenthPercentOfTheBestPublished) {
  const std::string dir = std::filesystem::path(testing::DtspnDataDir()).parent_path() / "search";
  std::istringstream csv(testing::Slurp(dir + "/reference.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  std::vector<std::string> f;
  std::stringstream fields(row);
  for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
  ASSERT_EQ(f.size(), 8u);  // name, n, turn_radius, delta, lower_bound, upper_bound, gap, time
  const double rho = std::stod(f[2]), lower = std::stod(f[4]), upper = std::stod(f[5]);
  const std::string file = dir + "/" + f[0] + ".txt";
  const Scenario s = ParseDtspn(testing::Slurp(file), file, rho);
  ASSERT_EQ(s.targets.size(), 25u);
  const PlanResult r = Registry().Create("touring")->Plan(s);
  ExpectValid(s, r);
  EXPECT_GE(r.length, lower * (1.0 - 1e-9));
  EXPECT_LE(r.length, upper * 1.001);
}

// The search over orders on the refined route takes a move only when it shortens the route, so
// after one round (the search the same, its next orders and restarts off) touring with it is
// never longer than without it, and on these instances it does take moves. Closed tours with
// a free start (disks: moves reversed too) and open paths (footprints: never reversed).
TEST(Touring, ReorderingTheRefinedRouteNeverLengthensIt) {
  const KeyValues one = {{"headings", "8"}, {"positions", "8"}, {"max_rounds", "1"},
                         {"elite_routes", "0"}, {"restarts", "0"}};
  KeyValues off = one;
  off["reorder_candidates"] = "0";
  const auto with = Registry().Create("touring", one), without = Registry().Create("touring", off);
  std::vector<Scenario> cases = testing::ThesisScenarios(8, 4, 400);
  for (const testing::DtspnTour& t : testing::ReadDtspnTours()) cases.push_back(testing::DtspnScenario(t));
  int64_t moves = 0;
  for (const Scenario& s : cases) {
    const PlanResult a = with->Plan(s), b = without->Plan(s);
    EXPECT_TRUE(a.usable() && b.usable()) << s.id;
    EXPECT_EQ(VerifyPlan(s, a), "") << s.id;
    EXPECT_LE(a.length, b.length * (1.0 + 1e-12)) << s.id;
    moves += a.details.value("reorder_moves", int64_t{0});
  }
  EXPECT_GT(moves, 0);
}

// The kicks of the iterated local search come after the rounds, which draw the same random
// numbers with or without them, and a kicked route is taken only when it is shorter and flies:
// so touring with kicks is never longer than without, every target still sensed, and the kicks
// do run (here from the first target on, the search's next orders and restarts off). Closed
// tours with a free start, and open paths where Pass and Polish take part in each kick's
// refinement.
TEST(Touring, KicksNeverLengthenTheRefinedRoute) {
  const KeyValues one = {{"headings", "8"}, {"positions", "8"}, {"elite_routes", "0"}, {"restarts", "0"},
                         {"wide_min_targets", "0"}, {"kick_patience", "4"}, {"kick_time_share", "100"}};
  KeyValues off = one;
  off["kick_patience"] = "0";
  const auto with = Registry().Create("touring", one), without = Registry().Create("touring", off);
  std::vector<Scenario> cases = testing::ThesisScenarios(8, 3, 400);
  for (const testing::DtspnTour& t : testing::ReadDtspnTours()) cases.push_back(testing::DtspnScenario(t));
  int64_t kicks = 0;
  for (const Scenario& s : cases) {
    const PlanResult a = with->Plan(s), b = without->Plan(s);
    ExpectValid(s, a);
    ExpectValid(s, b);
    EXPECT_LE(a.length, b.length * (1.0 + 1e-12)) << s.id;
    EXPECT_EQ(b.details.value("kicks", int64_t{-1}), 0) << s.id;
    kicks += a.details.value("kicks", int64_t{0});
  }
  EXPECT_GE(kicks, 4 * static_cast<int64_t>(cases.size()));
}

TEST(Touring, RefusesKickOptionsOutOfRange) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"kick_remove", "1"}, {"kick_patience", "-1"}, {"kick_time_share", "-0.5"}, {"kick_time_share", "nan"}}) {
    try {
      Registry().Create("touring", {{key, value}});
      ADD_FAILURE() << key << "=" << value << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(Touring, NeverLongerThanTheExactTreeSearchAt300Feet) {
  const auto registry = Registry();
  const auto touring = registry.Create("touring");
  const auto optimal = registry.Create("optimal", {{"sensing", "along"}});
  PlanOptions tree;
  tree.step_rad = 300.0 / 1700.0;
  double sum_touring = 0, sum_optimal = 0;
  for (const Scenario& s : testing::ThesisScenarios(3, 8, 7)) {
    const PlanResult r = touring->Plan(s);
    ExpectValid(s, r);
    const PlanResult o = optimal->Plan(s, tree);
    ASSERT_EQ(o.status, PlanStatus::kOk) << s.id;
    // The tree's paths are flyable sensing paths too, so the continuum is never longer.
    EXPECT_LE(r.length, o.length * (1.0 + 1e-6)) << s.id;
    sum_touring += r.length;
    sum_optimal += o.length;
  }
  // The continuum lies several per cent below the 300 ft tree.
  EXPECT_LT(sum_touring, sum_optimal * 0.97);
}

// Scenarios 0 and 43 of the thesis set of seed 1, where the shortest path senses targets in
// passing on one long turn: a chain through boundary configurations alone stays in another
// basin, 3 % and 1.4 % above the exact tree search at 150 ft. The tree's proven optimum is a
// flyable sensing path, so the continuum is never longer.
TEST(Touring, NeverLongerThanTheExactTreeSearchAt150FeetWhereTargetsAreSensedInPassing) {
  const auto registry = Registry();
  const auto touring = registry.Create("touring");
  const auto optimal = registry.Create("optimal", {{"sensing", "along"}});
  PlanOptions tree;
  tree.step_rad = 150.0 / 1700.0;
  const std::vector<Scenario> set = testing::ThesisScenarios(3, 44, 1);
  for (int k : {0, 43}) {
    const Scenario& s = set[k];
    const PlanResult r = touring->Plan(s);
    ExpectValid(s, r);
    const PlanResult o = optimal->Plan(s, tree);
    ASSERT_EQ(o.status, PlanStatus::kOk) << s.id;
    EXPECT_LE(r.length, o.length * (1.0 + 1e-9)) << s.id;
  }
}

Scenario Transformed(Scenario s, double scale, double angle, Eigen::Vector2d shift) {
  const Eigen::Rotation2Dd rot(angle);
  auto map = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return scale * (rot * p) + shift; };
  const Eigen::Vector2d p = map(s.start.position());
  if (!s.free_start) s.start = {p.x(), p.y(), s.start.heading + angle};
  for (auto& t : s.targets) t = map(t);
  for (auto& r : s.regions) r *= scale;
  s.vehicle.turn_radius *= scale;
  if (s.sensor.is_disk()) {
    s.sensor = Footprint::Disk(scale * s.sensor.radius());
  } else {
    std::vector<Eigen::Vector2d> v = s.sensor.vertices();
    for (auto& x : v) x *= scale;
    s.sensor = Footprint::Polygon(v);
  }
  return s;
}

TEST(Touring, LengthsAreInvariantUnderScaleTranslationRotationAndMirror) {
  const auto touring = Registry().Create("touring");
  std::vector<Scenario> cases = testing::ThesisScenarios(3, 2, 11);
  const auto tours = testing::ReadDtspnTours();
  cases.push_back(testing::DtspnScenario(tours.front()));
  for (const Scenario& s : cases) {
    const double base = touring->Plan(s).length;
    // Scale, translation, rotations by a multiple of the heading grid's step and the mirror
    // map the samples onto themselves, so the search must find the same lengths. Other angles
    // sample differently, and the search (a heuristic beyond the grid) may settle in another
    // local optimum: within 2 % on footprints, where the landscape is rugged.
    for (const auto& [scale, angle, tol] : {std::tuple{3.0, 0.0, 1e-6}, std::tuple{0.01, kPi / 2, 1e-6},
                                            std::tuple{1.0, 0.7, 2e-2}}) {
      const Scenario t = Transformed(s, scale, angle, {123.0 * scale, -45.0 * scale});
      const PlanResult r = touring->Plan(t);
      ExpectValid(t, r);
      EXPECT_NEAR(r.length / scale, base, tol * base) << s.id << " scale " << scale << " angle " << angle;
    }
    Scenario m = s;  // mirror in the x axis
    for (auto& t : m.targets) t.y() = -t.y();
    m.start = {s.start.x, -s.start.y, -s.start.heading};
    const PlanResult r = touring->Plan(m);
    ExpectValid(m, r);
    EXPECT_NEAR(r.length, base, 1e-6 * base) << s.id << " mirrored";
  }
}

// Brute force over a grid of sensing configurations: every target's boundary at `positions`
// points times `headings` headings, every order, each pair by the Dubins kernel. Independent of
// touring's sampling; an upper bound on the continuum's optimum, to grid resolution.
double BruteForce(const Scenario& s, int positions, int headings) {
  const int n = static_cast<int>(s.targets.size());
  const double rho = s.vehicle.turn_radius;
  std::vector<std::vector<dubins::DubinsEndpoint>> sets(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d t = s.targets[i];
    const double r = s.region(i) > 0 ? s.region(i) : s.sensor.is_disk() ? s.sensor.radius() : 0.0;
    for (int h = 0; h < headings; ++h) {
      const double psi = kTwoPi * h / headings;
      for (int k = 0; k < positions; ++k) {
        Eigen::Vector2d p;
        if (r > 0) {
          p = t + r * Eigen::Vector2d(std::cos(kTwoPi * k / positions), std::sin(kTwoPi * k / positions));
        } else {  // the target on the rectangle's boundary: body point b, p = t - R(psi) b
          const double a = s.sensor.along_track() / 2, c = s.sensor.cross_track() / 2;
          const double w = 4.0 * k / positions, f = w - std::floor(w);
          const Eigen::Vector2d corners[4] = {{a, c}, {-a, c}, {-a, -c}, {a, -c}};
          const int e = static_cast<int>(w);
          const Eigen::Vector2d b = corners[e] + f * (corners[(e + 1) % 4] - corners[e]);
          p = t - Eigen::Rotation2Dd(psi) * b;
        }
        sets[i].emplace_back(p.x(), p.y(), psi);
      }
    }
  }
  const dubins::DubinsEndpoint start(s.start);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> row;
  do {
    // f[k]: shortest to sample k of the current set (the first set: from the start, or 0 when
    // the start is free and the tour is anchored at each first sample in turn).
    const auto& first = sets[order[0]];
    const int anchors = s.free_start ? static_cast<int>(first.size()) : 1;
    for (int anchor = 0; anchor < anchors; ++anchor) {
      std::vector<double> f(first.size(), std::numeric_limits<double>::infinity());
      if (s.free_start) {
        f[anchor] = 0;
      } else {
        row.resize(first.size());
        dubins::DubinsShortestLengths(start, first, rho, row);
        f = row;
      }
      for (int j = 1; j < n; ++j) {
        const auto& from = sets[order[j - 1]];
        const auto& to = sets[order[j]];
        std::vector<double> g(to.size(), std::numeric_limits<double>::infinity());
        row.resize(to.size());
        for (size_t a = 0; a < from.size(); ++a) {
          if (!(f[a] < std::numeric_limits<double>::infinity())) continue;
          dubins::DubinsShortestLengths(from[a], to, rho, row);
          for (size_t b = 0; b < to.size(); ++b) g[b] = std::min(g[b], f[a] + row[b]);
        }
        f = g;
      }
      const auto& last = sets[order[n - 1]];
      for (size_t b = 0; b < last.size(); ++b) {
        double back = 0;
        if (s.free_start) back = dubins::DubinsShortestLength(last[b], first[anchor], rho);
        else if (s.closed()) back = dubins::DubinsShortestLength(last[b], start, rho);
        best = std::min(best, f[b] + back);
      }
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(Touring, NoLongerThanABruteForceGridOnTinyInstances) {
  const auto touring = Registry().Create("touring");
  Scenario disks;
  disks.id = "two disks";
  disks.vehicle.turn_radius = 1.0;
  disks.start = {0.0, 0.0, 0.3};
  disks.targets = {{2.5, 1.0}, {0.5, 3.0}};
  disks.regions = {0.6, 0.4};
  Scenario closed = disks;
  closed.id = "two disks, closed";
  closed.tour = Tour::kClosed;
  Scenario free = closed;
  free.id = "two disks, free start";
  free.free_start = true;
  free.start = {};
  Scenario thesis = testing::ThesisScenarios(2, 1, 3).front();
  Scenario one = testing::ThesisScenarios(1, 1, 5).front();
  Scenario disk_sensor = disks;
  disk_sensor.id = "disk sensor, three targets";
  disk_sensor.regions.clear();
  disk_sensor.sensor = Footprint::Disk(0.5);
  disk_sensor.targets.push_back({-1.5, 2.0});
  struct Case {
    Scenario s;
    int positions, headings;
  };
  for (const Case& c : {Case{disks, 48, 48}, Case{closed, 48, 48}, Case{free, 24, 24}, Case{thesis, 48, 48},
                        Case{one, 200, 200}, Case{disk_sensor, 24, 24}}) {
    const PlanResult r = touring->Plan(c.s);
    ExpectValid(c.s, r);
    const double grid = BruteForce(c.s, c.positions, c.headings);
    EXPECT_LE(r.length, grid * 1.001) << c.s.id << ": grid " << grid;
  }
}

TEST(Touring, HonestStatusesAtTheLimits) {
  const auto touring = Registry().Create("touring");
  const Scenario s = testing::DtspnScenario(testing::ReadDtspnTours().back());
  PlanOptions o;
  o.time_limit_s = 1e-4;
  const PlanResult r = touring->Plan(s, o);
  EXPECT_EQ(r.status, PlanStatus::kTimeLimit);
  EXPECT_TRUE(r.usable());  // the best route so far
  EXPECT_EQ(VerifyPlan(s, r), "");
  o = {};
  o.memory_limit_mb = 1.0;
  EXPECT_EQ(touring->Plan(s, o).status, PlanStatus::kMemoryLimit);
  const auto one_round = Registry().Create("touring", {{"max_rounds", "1"}, {"headings", "4"}, {"positions", "4"}});
  const PlanResult e = one_round->Plan(s);
  EXPECT_TRUE(e.status == PlanStatus::kEvaluationLimit || e.status == PlanStatus::kOk);
  EXPECT_TRUE(e.usable());
}

// With bound=true the details carry a certified lower bound below the returned path, whose
// length the checks re-fly (VerifyPlan, IndependentCheck), and below OptimalDTSPN's published
// tours; the gap is the two's ratio. The bound is time-limited, so its value is not compared
// with a direct call, only its soundness.
void ExpectSoundBound(const Scenario& s, const PlanResult& r, double other_upper) {
  ExpectValid(s, r);
  const nlohmann::json& d = r.details;
  ASSERT_TRUE(d.contains("lower_bound")) << s.id;
  ASSERT_TRUE(d.at("lower_bound").is_number()) << s.id << ": " << d.dump();
  const double lower = d.at("lower_bound"), upper = d.at("upper_bound"), gap = d.at("gap");
  EXPECT_GT(lower, 0.0) << s.id;
  // The bound holds to the sensing slack of core/sense.h (tour_bound.h), far below 1e-9 here.
  EXPECT_LE(lower, r.length * (1.0 + 1e-9)) << s.id;
  EXPECT_LE(lower, other_upper * (1.0 + 1e-9)) << s.id;
  EXPECT_NEAR(upper, r.length, 1e-9 * r.length) << s.id;
  EXPECT_NEAR(gap, r.length / lower - 1.0, 1e-9) << s.id;
  EXPECT_GE(gap, -1e-9) << s.id;
  EXPECT_NE(d.at("bound_status"), "invalid_input") << s.id;
  EXPECT_GE(d.at("bound_rounds").get<int>(), 0) << s.id;
}

TEST(Touring, BoundIsBelowThePathAndTheBestPublishedTour) {
  KeyValues kv = kQuick;
  kv["bound"] = "true";
  kv["bound_time_s"] = "1";
  const auto touring = Registry().Create("touring", kv);
  for (const Scenario& s : testing::ThesisScenarios(4, 3, 17)) {
    const PlanResult r = touring->Plan(s);
    ExpectSoundBound(s, r, r.length);
  }
  const std::vector<testing::DtspnTour> tours = testing::ReadDtspnTours();
  ASSERT_FALSE(tours.empty());
  const Scenario d = testing::DtspnScenario(tours.front());
  ExpectSoundBound(d, touring->Plan(d), tours.front().upper_bound);
}

TEST(Touring, BoundOptionsReachTheBound) {
  // bound.max_cells caps the bound's cells: the bound stops at that cap (and says so), which it
  // never reaches with the default cap in a second.
  KeyValues kv = kQuick;
  kv["bound"] = "true";
  kv["bound_time_s"] = "1";
  const Scenario s = testing::ThesisScenarios(3, 1, 17).front();
  const PlanResult roomy = Registry().Create("touring", kv)->Plan(s);
  kv["bound.max_cells"] = "30";
  const PlanResult capped = Registry().Create("touring", kv)->Plan(s);
  ExpectSoundBound(s, capped, roomy.length);
  EXPECT_EQ(capped.details.at("bound_status"), "node_limit") << capped.details.dump();
  EXPECT_EQ(capped.details.at("bound_message"), "bound: max_cells reached");
  EXPECT_NE(roomy.details.at("bound_status"), "node_limit") << roomy.details.dump();
  kv["bound.max_cells"] = "0";
  EXPECT_THROW(Registry().Create("touring", kv), InputError);
}

TEST(Touring, WithoutBoundTheDetailsHaveNoBoundKeys) {
  const Scenario s = testing::ThesisScenarios(3, 1, 17).front();
  const PlanResult r = Registry().Create("touring", kQuick)->Plan(s);
  ExpectValid(s, r);
  for (const char* key : {"lower_bound", "upper_bound", "gap", "bound_status", "bound_rounds", "bound_message"})
    EXPECT_FALSE(r.details.contains(key)) << key;
}

TEST(Touring, BoundKeepsToTheTimeLimit) {
  const Scenario s = testing::DtspnScenario(testing::ReadDtspnTours().back());
  const auto touring = Registry().Create("touring", {{"bound", "true"}, {"bound_time_s", "60"}});
  PlanOptions o;
  o.time_limit_s = 0.5;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = touring->Plan(s, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.usable()) << r.message;
  EXPECT_EQ(VerifyPlan(s, r), "");
  // Loose, as the machine may be shared: the bound's 60 s would show as far more.
  EXPECT_LT(wall, 0.8 + 1.0) << wall;
  ASSERT_TRUE(r.details.contains("bound_status"));
  const nlohmann::json& lower = r.details.at("lower_bound");
  if (lower.is_number()) EXPECT_LE(lower.get<double>(), r.length * (1.0 + 1e-9));
  else EXPECT_TRUE(r.details.contains("bound_message"));
  // No time at all: the bound is skipped and says so.
  o.time_limit_s = 1e-4;
  const PlanResult none = touring->Plan(s, o);
  EXPECT_TRUE(none.usable());
  EXPECT_TRUE(none.details.at("lower_bound").is_null());
  EXPECT_TRUE(none.details.at("gap").is_null());
  EXPECT_EQ(none.details.at("bound_rounds"), 0);
  EXPECT_TRUE(none.details.contains("bound_message"));
}

TEST(Touring, RefusesABoundTimeThatIsNotPositive) {
  // By key=value (the CLI and configs) and set field by field in C++: both name the key.
  for (const char* t : {"0", "-1", "nan"}) {
    try {
      Registry().Create("touring", {{"bound", "true"}, {"bound_time_s", t}});
      ADD_FAILURE() << "bound_time_s=" << t << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bound_time_s"), std::string::npos) << e.what();
    }
  }
  TouringOptions o;
  o.bound = true;
  o.bound_time_s = 0.0;
  const PlanResult r = TouringPlanner("touring", o).Plan(testing::ThesisScenarios(2, 1, 3).front());
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("bound_time_s"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace sensepath::touring
