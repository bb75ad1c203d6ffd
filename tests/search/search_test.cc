// The search layer on its own: every method on analytic objectives with known optima (with and
// without an exact gradient), periodic and clamped bounds, budgets and their honest statuses,
// the order sequence, and a toy parameterization defined here alone run through the planner
// template (every method) and through a landscape.
#include <gtest/gtest.h>

#include <thread>

#include <cmath>
#include <set>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/registry.h"
#include "sensepath/search/bracket.h"
#include "sensepath/search/bracket_boundary.h"
#include "sensepath/search/grid.h"
#include "sensepath/search/ipopt.h"
#include "sensepath/search/landscape.h"
#include "sensepath/search/nlopt.h"
#include "sensepath/search/orders.h"
#include "sensepath/search/parabola.h"
#include "sensepath/search/planner.h"

namespace sensepath::search {
namespace {

// 1 - cos is smooth and periodic; its minimum sits at c, exactly.
double Bump(double x, double c) { return 1.0 - std::cos(x - c); }

// A coupled periodic bowl with its minimum 3 at (c0, c1); the second centre is near the
// 0 / 2 pi seam, so a search must wrap to reach it.
Objective PeriodicBowl(double c0, double c1, bool with_gradient) {
  Objective f;
  f.value = [=](const std::vector<double>& x) {
    return 3.0 + Bump(x[0], c0) + 2.0 * Bump(x[1], c1) + 0.5 * Bump(x[0] - x[1], c0 - c1);
  };
  if (with_gradient)
    f.value_and_gradient = [=](const std::vector<double>& x, double* g) {
      g[0] = std::sin(x[0] - c0) + 0.5 * std::sin(x[0] - x[1] - (c0 - c1));
      g[1] = 2.0 * std::sin(x[1] - c1) - 0.5 * std::sin(x[0] - x[1] - (c0 - c1));
      return 3.0 + Bump(x[0], c0) + 2.0 * Bump(x[1], c1) + 0.5 * Bump(x[0] - x[1], c0 - c1);
    };
  return f;
}

double AngleGap(double a, double b) { return std::abs(WrapPi(a - b)); }

using Method = std::function<SearchReport(Evaluator&)>;

std::vector<std::pair<std::string, Method>> EveryMethod() {
  Nlopt::Options slsqp;
  slsqp.algorithm = "LD_SLSQP";
  slsqp.local_algorithm = "none";
  Nlopt::Options lbfgs = slsqp, mma = slsqp;
  lbfgs.algorithm = "LD_LBFGS";
  mma.algorithm = "LD_MMA";
  Grid::Options fine;
  fine.resolution_deg = 0.5;
  return {
      {"grid", [=](Evaluator& e) { return Grid::Run(fine, e, 1); }},
      {"bracket", [](Evaluator& e) { return Bracket::Run({}, e, 1); }},
      {"bracket-boundary", [](Evaluator& e) { return BracketBoundary::Run({}, e, 1); }},
      {"parabola", [](Evaluator& e) { return Parabola::Run({}, e, 1); }},
      {"nlopt", [](Evaluator& e) { return Nlopt::Run({}, e, 1); }},
      {"nlopt LD_SLSQP", [=](Evaluator& e) { return Nlopt::Run(slsqp, e, 1); }},
      {"nlopt LD_LBFGS", [=](Evaluator& e) { return Nlopt::Run(lbfgs, e, 1); }},
      {"nlopt LD_MMA", [=](Evaluator& e) { return Nlopt::Run(mma, e, 1); }},
      {"ipopt", [](Evaluator& e) { return Ipopt::Run({}, e, 1); }},
  };
}

TEST(SearchMethods, EachFindsTheKnownMinimumWithAndWithoutAGradient) {
  const double c0 = 1.0, c1 = 6.2;  // c1 is 0.083 below 2 pi
  for (bool gradient : {false, true})
    for (const auto& [name, run] : EveryMethod()) {
      Evaluator e(PeriodicBowl(c0, c1, gradient), SearchBounds::Angles(2));
      const SearchReport r = run(e);
      const double tol = name == "grid" ? Radians(0.5) : 1e-3;
      EXPECT_LT(AngleGap(e.best_x()[0], c0), tol) << name << " gradient " << gradient;
      EXPECT_LT(AngleGap(e.best_x()[1], c1), tol) << name << " gradient " << gradient;
      EXPECT_NEAR(e.best_f(), 3.0, name == "grid" ? 1e-4 : 1e-6) << name << " gradient " << gradient;
      // DIRECT (nlopt's default) has no convergence test: it always ends at its budget.
      if (name != "nlopt") {
        EXPECT_NE(r.status, PlanStatus::kEvaluationLimit)
            << name << " gradient " << gradient << ": " << r.message;
      }
    }
}

TEST(SearchMethods, TheExactGradientSavesEvaluations) {
  for (const char* algorithm : {"LD_SLSQP", "LD_LBFGS"}) {
    Nlopt::Options o;
    o.algorithm = algorithm;
    o.local_algorithm = "none";
    Evaluator fd(PeriodicBowl(1.0, 2.0, false), SearchBounds::Angles(2));
    Evaluator exact(PeriodicBowl(1.0, 2.0, true), SearchBounds::Angles(2));
    Nlopt::Run(o, fd, 1);
    Nlopt::Run(o, exact, 1);
    EXPECT_NEAR(exact.best_f(), 3.0, 1e-9) << algorithm;
    EXPECT_LT(exact.evaluations(), fd.evaluations()) << algorithm;  // 1 against 2 d + 1 a point
  }
  Evaluator fd(PeriodicBowl(1.0, 2.0, false), SearchBounds::Angles(2));
  Evaluator exact(PeriodicBowl(1.0, 2.0, true), SearchBounds::Angles(2));
  EXPECT_FALSE(fd.has_gradient());
  EXPECT_TRUE(exact.has_gradient());
  // To Ipopt's own convergence test: the default stall test stops it a little earlier (on this
  // bowl at 1.4e-9 above the minimum), as it is meant to on the kinked string lengths.
  Ipopt::Options converge;
  converge.stall_iterations = 0;
  Ipopt::Run(converge, fd, 1);
  Ipopt::Run(converge, exact, 1);
  EXPECT_NEAR(exact.best_f(), 3.0, 1e-9);
  EXPECT_LT(exact.evaluations(), fd.evaluations());
}

// Experiments and Python threads run plans in parallel in one process; Debian's Ipopt (with the
// sequential MUMPS) crashes when two solves overlap, so this fails by crashing if the method
// lets them.
TEST(SearchMethods, IpoptSolvesFromSeveralThreadsAtOnce) {
  std::vector<double> best(4, 0.0);
  std::vector<std::thread> threads;
  for (size_t k = 0; k < best.size(); ++k)
    threads.emplace_back([&best, k] {
      for (int repeat = 0; repeat < 5; ++repeat) {
        Evaluator e(PeriodicBowl(1.0 + 0.1 * k, 2.0, false), SearchBounds::Angles(2));
        Ipopt::Run({}, e, 1);
        best[k] = e.best_f();
      }
    });
  for (auto& t : threads) t.join();
  for (double f : best) EXPECT_NEAR(f, 3.0, 1e-6);
}

// The stall test counts only iterations without progress: on a smooth bowl Ipopt improves at
// every iteration until it is close, so it runs past stall_iterations and converges.
TEST(SearchMethods, IpoptStallTestCountsOnlyIterationsWithoutProgress) {
  Ipopt::Options o;
  o.stall_iterations = 3;
  o.stall_tol = 1e-12;
  Evaluator e(PeriodicBowl(1.0, 6.2, true), SearchBounds::Angles(2));
  const SearchReport r = Ipopt::Run(o, e, 1);
  EXPECT_GT(r.iterations, o.stall_iterations);
  EXPECT_NEAR(e.best_f(), 3.0, 1e-9);
}

// Ipopt keeps one application per problem size and re-solves with it: problems of other sizes
// and with other options in between, and clamped after periodic bounds, each find their own
// minimum.
TEST(SearchMethods, IpoptResolvesProblemsOfEverySizeInTurn) {
  for (int round = 0; round < 3; ++round) {
    for (int d : {1, 3, 2}) {
      for (int history : {1, 4}) {
        Objective f;
        f.value = [d](const std::vector<double>& x) {
          double v = 2.0;
          for (int i = 0; i < d; ++i) v += Bump(x[i], 0.5 + i);
          return v;
        };
        Ipopt::Options o;
        o.history = history;
        Evaluator e(f, SearchBounds::Angles(d));
        Ipopt::Run(o, e, 1);
        EXPECT_NEAR(e.best_f(), 2.0, 1e-6) << "d " << d << " history " << history;
        for (int i = 0; i < d; ++i) EXPECT_LT(AngleGap(e.best_x()[i], 0.5 + i), 1e-3) << d;
      }
    }
    Objective bowl;
    bowl.value = [](const std::vector<double>& x) { return (x[0] - 5.0) * (x[0] - 5.0) + (x[1] + 4.0) * (x[1] + 4.0); };
    Evaluator clamped(bowl, SearchBounds{{-1.0, -1.0}, {2.0, 2.0}, false});
    Ipopt::Run({}, clamped, 1);
    EXPECT_NEAR(clamped.best_x()[0], 2.0, 1e-6);
    EXPECT_NEAR(clamped.best_x()[1], -1.0, 1e-6);
  }
}

// A re-solve starts afresh: the same problem gives the same points, to the last bit, whatever
// was solved in between (plans do not depend on what the process planned before).
TEST(SearchMethods, IpoptResolveDoesNotDependOnEarlierSolves) {
  auto solve = [](double c0, double c1, std::vector<std::vector<double>>* trace) {
    Evaluator e(PeriodicBowl(c0, c1, true), SearchBounds::Angles(2), 0, nullptr, trace);
    Ipopt::Run({}, e, 1);
    return e.best_f();
  };
  std::vector<std::vector<double>> first, again, other;
  const double f = solve(1.0, 6.2, &first);
  solve(4.0, 0.3, &other);
  EXPECT_EQ(solve(1.0, 6.2, &again), f);
  EXPECT_EQ(again, first);
}

TEST(SearchMethods, ClampedBoundsHoldTheMinimumOnTheBound) {
  // f decreases towards x = 2 and y = -1 beyond the box [-1, 2]^2 (not periodic): the best
  // point is the corner (2, -1).
  Objective f;
  f.value = [](const std::vector<double>& x) { return (x[0] - 5.0) * (x[0] - 5.0) + (x[1] + 4.0) * (x[1] + 4.0); };
  const SearchBounds box{{-1.0, -1.0}, {2.0, 2.0}, false};
  for (const auto& [name, run] : EveryMethod()) {
    if (name.find("LD_") != std::string::npos) continue;  // no gradient given here
    Evaluator e(f, box);
    run(e);
    EXPECT_NEAR(e.best_x()[0], 2.0, 1e-6) << name;
    EXPECT_NEAR(e.best_x()[1], -1.0, 1e-6) << name;
    EXPECT_EQ(e.Normalize({7.0, -3.0}), (std::vector<double>{2.0, -1.0}));
  }
  // Periodic bounds wrap instead.
  Evaluator wrap(f, SearchBounds::Angles(1));
  EXPECT_NEAR(wrap.Normalize({kTwoPi + 0.25})[0], 0.25, 1e-15);
  EXPECT_NEAR(wrap.Normalize({-0.25})[0], kTwoPi - 0.25, 1e-15);
}

TEST(SearchMethods, BudgetsEndTheSearchWithTheirStatusAndName) {
  const Objective f = PeriodicBowl(1.0, 6.2, false);
  auto limited = [&](const char* what, const Method& run, const std::string& names) {
    Evaluator e(f, SearchBounds::Angles(2));
    const SearchReport r = run(e);
    EXPECT_EQ(r.status, PlanStatus::kEvaluationLimit) << what;
    EXPECT_NE(r.message.find(names), std::string::npos) << what << ": " << r.message;
    EXPECT_FALSE(e.best_x().empty()) << what;  // the best point so far is kept
  };
  Bracket::Options bracket;
  bracket.max_iterations = 1;
  limited("bracket", [&](Evaluator& e) { return Bracket::Run(bracket, e, 1); }, "max_iterations");
  BracketBoundary::Options boundary;
  boundary.max_iterations = 2;
  limited("boundary", [&](Evaluator& e) { return BracketBoundary::Run(boundary, e, 1); }, "max_iterations");
  Parabola::Options parabola;
  parabola.max_sweeps = 1;  // the coupling term needs more than one sweep
  limited("parabola", [&](Evaluator& e) { return Parabola::Run(parabola, e, 1); }, "max_sweeps");
  Nlopt::Options nlopt;
  nlopt.max_evaluations = 30;
  limited("nlopt", [&](Evaluator& e) { return Nlopt::Run(nlopt, e, 1); }, "max_evaluations");
  Nlopt::Options polish;
  polish.algorithm = "LN_BOBYQA";
  polish.local_evaluations = 3;
  limited("nlopt polish", [&](Evaluator& e) { return Nlopt::Run(polish, e, 1); }, "local_evaluations");
  Ipopt::Options ipopt;
  ipopt.max_iterations = 1;
  limited("ipopt", [&](Evaluator& e) { return Ipopt::Run(ipopt, e, 1); }, "max_iterations");

  // The evaluator's own budgets: evaluations, and time (the first point is always evaluated).
  Evaluator capped(f, SearchBounds::Angles(2), 50);
  Bracket::Run({}, capped, 1);
  EXPECT_EQ(capped.evaluations(), 50);
  EXPECT_EQ(capped.status(), PlanStatus::kEvaluationLimit);
  PlanOptions instant;
  instant.time_limit_s = 1e-9;
  Budget budget(instant);
  Evaluator timed(f, SearchBounds::Angles(2), 0, &budget);
  Nlopt::Run({}, timed, 1);
  EXPECT_EQ(timed.status(), PlanStatus::kTimeLimit);
  EXPECT_EQ(timed.evaluations(), 1);
  // A grid that cannot finish is refused before any work.
  Evaluator huge(f, SearchBounds::Angles(6));
  Grid::Options fine;
  fine.resolution_deg = 0.1;
  EXPECT_THROW(Grid::Run(fine, huge, 1), InputError);
  EXPECT_EQ(huge.evaluations(), 0);
}

TEST(SearchOrders, LazySequenceOfEveryPermutationOrTheFixedOne) {
  OrderSequence all("", 4);
  EXPECT_EQ(all.size(), 24.0);
  std::set<std::vector<int>> seen;
  std::vector<int> o, previous;
  while (all.Next(&o)) {
    if (!previous.empty()) {
      EXPECT_LT(previous, o);  // lexicographic
    }
    seen.insert(o);
    previous = o;
  }
  EXPECT_EQ(seen.size(), 24u);
  EXPECT_FALSE(all.Next(&o));
  EXPECT_EQ(OrderSequence("", 40).size(), std::tgamma(41.0));  // 8e47: counted, never built
  OrderSequence fixed("2,0,1", 3);
  ASSERT_TRUE(fixed.Next(&o));
  EXPECT_EQ(o, (std::vector<int>{2, 0, 1}));
  EXPECT_FALSE(fixed.Next(&o));
  EXPECT_THROW(OrderSequence("0,0,1", 3), InputError);
}

// ---- a toy parameterization, defined in this file alone ----

// A sum of periodic bumps, one per target, centred where the order puts them; its path is a
// straight flight over the targets, longer by the objective's value.
struct Bumps {
  struct Options {
    double spread = 0.5;  ///< centre of variable k: 0.3 + spread * order[k]
    void Declare(OptionSet& set) { set.Add("spread", &spread, "bump spacing (rad)", 0.0, 1.0); }
    bool IsValid(std::string*) const { return true; }
  };
  class Param : public Parameterization {
   public:
    Param(const Options& o, const Scenario& s) : o_(o), s_(s) {}
    int targets() const override { return static_cast<int>(s_.targets.size()); }
    int dim() const override { return targets(); }
    std::string variables() const override { return "bumps"; }
    Objective For(const std::vector<int>& order) const override {
      Objective f;
      f.value = [this, order](const std::vector<double>& x) {
        double v = 0.0;
        for (size_t k = 0; k < x.size(); ++k) v += Bump(x[k], Centre(order, k));
        return v + 0.1 * order[0] + 0.01 * order[1];  // order 0, 1, 2 is the best
      };
      return f;
    }
    Path PathAt(const std::vector<int>& order, const std::vector<double>& x) const override {
      Path p(s_.start, s_.vehicle.turn_radius);
      p.Append(SegmentKind::kStraight, 4000.0 + For(order).value(x));
      return p;
    }
    double Centre(const std::vector<int>& order, size_t k) const { return 0.3 + o_.spread * order[k]; }

   private:
    Options o_;
    Scenario s_;
  };
  static std::unique_ptr<Parameterization> Make(const Options& o, const Scenario& s) {
    return std::make_unique<Param>(o, s);
  }
};

Scenario TargetsAhead() {
  Scenario s;
  s.start = {0.0, 0.0, 0.0};
  s.targets = {{1000.0, 0.0}, {2000.0, 0.0}, {3000.0, 0.0}};
  return s;
}

TEST(ToyParameterization, RunsThroughEveryMethodAsAPlannerAndThroughALandscape) {
  PlannerRegistry planners;
  planners.Add<SearchPlanner<Grid, Bumps>>("bumps-grid", "toy, grid");
  planners.Add<SearchPlanner<Bracket, Bumps>>("bumps-bracket", "toy, bracketing");
  planners.Add<SearchPlanner<BracketBoundary, Bumps>>("bumps-boundary", "toy, bracketing boundary");
  planners.Add<SearchPlanner<Parabola, Bumps>>("bumps-parabola", "toy, parabola");
  planners.Add<SearchPlanner<Nlopt, Bumps>>("bumps-nlopt", "toy, NLopt");
  planners.Add<SearchPlanner<Ipopt, Bumps>>("bumps-ipopt", "toy, Ipopt");
  const Scenario s = TargetsAhead();
  for (const std::string& name : planners.names()) {
    // The planner's options: the method's, then order, then the parameterization's.
    const auto* entry = planners.Find(name);
    const auto options = entry->describe();
    EXPECT_EQ(options.back().key, "spread") << name;
    EXPECT_EQ(options[options.size() - 2].key, "order") << name;
    KeyValues kv{{"spread", "0.25"}};
    if (name == "bumps-grid") kv["resolution_deg"] = "5";
    const PlanResult r = planners.Create(name, kv)->Plan(s);
    ASSERT_TRUE(r.usable()) << name << ": " << r.message;
    EXPECT_EQ(r.details["order"].get<std::vector<int>>(), (std::vector<int>{0, 1, 2})) << name;
    const auto x = r.details["bumps"].get<std::vector<double>>();
    ASSERT_EQ(x.size(), 3u);
    for (size_t k = 0; k < 3; ++k)
      EXPECT_LT(AngleGap(x[k], 0.3 + 0.25 * k), name == "bumps-grid" ? Radians(2.5) : 3e-3) << name;
    EXPECT_EQ(r.details["orders_searched"].get<int>(), 6) << name;
  }
  // The registry builds it by name with its options, and a landscape sweeps it.
  ParameterizationRegistry params;
  params.Add<Bumps>("bumps", "toy");
  const auto p = params.Create("bumps", s, {{"spread", "0.25"}});
  EXPECT_EQ(p->dim(), 3);
  EXPECT_THROW(params.Create("bumps", s, {{"spread", "7"}}), InputError);
  EXPECT_THROW(params.Create("nothing", s), InputError);
  const Landscape l = EvaluateLandscape(p->For({0, 1, 2}), {0.3, 0.55, 0.8}, 1, 360, -1, 0, 0.0, kTwoPi);
  ASSERT_EQ(l.values.size(), 360u);
  size_t arg = 0;
  for (size_t i = 0; i < l.values.size(); ++i)
    if (l.values[i] < l.values[arg]) arg = i;
  EXPECT_NEAR(l.axis0[arg], 0.55, Radians(1.0));
  EXPECT_NEAR(l.values[arg], 0.01, 1e-3);  // the order term of 0, 1, 2
}

}  // namespace
}  // namespace sensepath::search
