#include "sensepath/core/plan_result.h"

#include <gtest/gtest.h>

#include "sensepath/core/error.h"
#include "sensepath/core/planner.h"

namespace sensepath {
namespace {

TEST(Budget, NoMemoryLimitMeansTheDefaultNotNone) {
  // A tree search told nothing about memory must still stop before the kernel kills it (an
  // LRTA* run with a narrow footprint grew to 24 GB before this default existed).
  const double mb = DefaultMemoryLimitMb();
  EXPECT_GT(mb, 100.0);
  const Budget unset{PlanOptions{}};
  const int64_t bytes_per_node = 44;
  const auto nodes_of = [&](double megabytes) {
    return static_cast<int64_t>(megabytes * 1024 * 1024 / bytes_per_node);
  };
  EXPECT_FALSE(unset.NodesExceeded(nodes_of(0.9 * mb), bytes_per_node));
  EXPECT_TRUE(unset.NodesExceeded(nodes_of(1.1 * mb), bytes_per_node));
  PlanOptions explicit_limit;
  explicit_limit.memory_limit_mb = 10;
  const Budget ten{explicit_limit};
  EXPECT_FALSE(ten.NodesExceeded(nodes_of(9), bytes_per_node));
  EXPECT_TRUE(ten.NodesExceeded(nodes_of(11), bytes_per_node));
}

TEST(PlanResult, JsonRoundTripFollowsSchema) {
  PlanResult r;
  r.planner = "x";
  r.status = PlanStatus::kTimeLimit;
  r.path = Path({1, 2, 1.2}, 1700);
  r.path.Append(SegmentKind::kLeft, 300);
  r.path.Append(SegmentKind::kStraight, 300);
  r.length = 600;
  r.turn_radius = 1700;
  r.order = {1, 0};
  r.visits = {{1, 10, 10 / 394.0}, {0, 500, 500 / 394.0}};
  const auto j = ToJson(r);
  EXPECT_EQ(j["schema"], "sensepath.plan/1");
  EXPECT_EQ(j["status"], "time_limit");
  EXPECT_EQ(j["segments"][0]["kind"], "L");
  EXPECT_EQ(j["segments"][1]["length"], 300.0);
  EXPECT_DOUBLE_EQ(j["length_rt"].get<double>(), 600.0 / 1700);
  for (const char* k : {"wall_s", "time_to_best_s", "evaluations", "nodes_expanded", "peak_nodes", "iterations"})
    EXPECT_TRUE(j["stats"].contains(k)) << k;
  const PlanResult back = PlanResultFromJson(j);
  EXPECT_EQ(back.status, PlanStatus::kTimeLimit);
  EXPECT_EQ(back.path.segments().size(), 2u);
  EXPECT_EQ(back.order, r.order);
  EXPECT_EQ(back.visits[1].s, 500);
}

TEST(PlanResult, RejectsBadPlans) {
  PlanResult r;
  r.turn_radius = 1700;
  r.path = Path({0, 0, 0}, 1700);
  auto j = ToJson(r);
  j["segments"] = {{{"kind", "X"}, {"length", 1}}};
  EXPECT_THROW(PlanResultFromJson(j), InputError);
  j["segments"] = {{{"kind", "L"}, {"length", -1}}};
  EXPECT_THROW(PlanResultFromJson(j), InputError);
  j = ToJson(r);
  j["schema"] = "other";
  EXPECT_THROW(PlanResultFromJson(j), InputError);
  j = ToJson(r);
  j["status"] = "weird";
  EXPECT_THROW(PlanResultFromJson(j), InputError);
}

}  // namespace
}  // namespace sensepath
