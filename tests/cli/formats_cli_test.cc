// End-to-end: DTSPN instances, closed tours and disk regions through `plan`, `verify`,
// `landscape` and `planners`.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "sensepath/core/planner.h"
#include "support/cli.h"
#include "support/dtspn.h"

namespace {

namespace fs = std::filesystem;
using sensepath::testing::CliRun;

class FormatsCli : public sensepath::testing::CliTest {
 protected:
  // The first oracle instance (6 regions of radius 0.25, turn radius 0.25) and its published
  // tour as a plan file.
  void SetUp() override {
    CliTest::SetUp();
    tour_ = sensepath::testing::ReadDtspnTours().front();
    instance_ = sensepath::testing::DtspnDataDir() + "/" + tour_.name + ".txt";
    sensepath::PlanResult plan = sensepath::testing::DtspnTourPlan(tour_);
    sensepath::FillFromPath(sensepath::testing::DtspnScenario(tour_), plan);
    plan_ = sensepath::ToJson(plan);
    Write("tour.json", plan_.dump());
  }
  std::string Dtspn(double turn_radius = 0.25) const {
    return "--scenario " + instance_ + " --format dtspn --turn-radius " + std::to_string(turn_radius);
  }

  sensepath::testing::DtspnTour tour_;
  std::string instance_;
  nlohmann::json plan_;
};

TEST_F(FormatsCli, VerifyAcceptsThePublishedTourAsAClosedTour) {
  const CliRun r = Sensepath("verify " + Dtspn() + " --plan tour.json");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("valid: 6 targets sensed, closed tour back at its start"), std::string::npos) << r.out;
}

TEST_F(FormatsCli, VerifyRejectsAnEditedLengthRtAndTheWrongTurnRadius) {
  nlohmann::json j = plan_;
  j["length_rt"] = 99;
  Write("edited.json", j.dump());
  CliRun r = Sensepath("verify " + Dtspn() + " --plan edited.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("invalid: stated length_rt 99 differs"), std::string::npos) << r.out;
  r = Sensepath("verify " + Dtspn(0.5) + " --plan tour.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("plan.turn_radius differs"), std::string::npos) << r.out;
  // The last segment cut short: still every region, but not back at the start.
  j = plan_;
  auto& last = j["segments"].back();
  last["length"] = last["length"].get<double>() * 0.999;
  j["length"] = j["length"].get<double>() - 0.001 * last["length"].get<double>() / 0.999;
  j["length_rt"] = j["length"].get<double>() / 0.25;
  Write("short.json", j.dump());
  r = Sensepath("verify " + Dtspn() + " --plan short.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("the closed tour ends at"), std::string::npos) << r.out;
}

TEST_F(FormatsCli, DtspnIsReadOnlyWhenAskedForWithItsTurnRadius) {
  ExpectOneLineError("plan --scenario " + instance_ + " --format dtspn --planner lrta",
                     "--format dtspn needs --turn-radius");
  ExpectOneLineError("plan --scenario " + instance_ + " --planner lrta",
                     "a DTSPN instance needs --format dtspn");
  ExpectOneLineError("plan --scenario " + instance_ + " --format dtspn --turn-radius -1 --planner lrta",
                     "--turn-radius must be a positive number");
  ExpectOneLineError("plan --scenario " + instance_ + " --format csv --planner lrta",
                     "--format must be auto, json, targets or dtspn");
  Write("s.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1]]})");
  ExpectOneLineError("plan --scenario s.json --turn-radius 1 --planner lrta",
                     "--turn-radius applies to --format dtspn only");
  ExpectOneLineError("verify --scenario s.json --turn-radius 1 --plan tour.json",
                     "--turn-radius applies to --format dtspn only");
  // Every planner of the thesis refuses a closed tour, in one line.
  ExpectOneLineError("plan " + Dtspn() + " --planner lrta", "lrta: closed tours are not supported");
  ExpectOneLineError("plan " + Dtspn() + " --planner dubins-global",
                     "dubins-global: closed tours are not supported");
  ExpectOneLineError("landscape " + Dtspn() + " --param dubins",
                     "landscape: closed tours are not supported");
}

TEST_F(FormatsCli, OpenPathsThroughDiskRegionsPlanAndVerify) {
  Write("regions.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2, "turn_radius": 1},
    "sensor": {"type": "disk", "radius": 0.4},
    "targets": [[1.5, 0.8, 0.2], [2.1, 1.9], [0.4, 2.6, 0.3]]})");
  const CliRun r = Sensepath("plan --scenario regions.json --planner dubins-bracket --json --svg p.svg");
  ASSERT_EQ(r.code, 0) << r.err;
  // The drawing shows the two regions (radius 0.2 and 0.3 Rt) and the disk sensor at the
  // sensing of the middle target.
  const std::string svg = sensepath::testing::Slurp(dir_ / "p.svg");
  const auto count = [&svg](const std::string& needle) {
    size_t n = 0;
    for (size_t at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("fill=\"#888\" fill-opacity=\"0.08\""), 2u) << svg;  // the regions
  EXPECT_EQ(count("fill-opacity=\"0.06\" stroke=\""), 1u) << svg;      // the disk sensor
  EXPECT_EQ(count("<polygon fill="), 0u) << svg;                           // no footprint
  Write("plan.json", r.out);
  const CliRun v = Sensepath("verify --scenario regions.json --plan plan.json");
  EXPECT_EQ(v.code, 0) << v.out;
  ExpectOneLineError("plan --scenario regions.json --planner lrta",
                     "lrta: disk regions (targets [x, y, r]) are not supported");
  ExpectOneLineError("landscape --scenario regions.json --param linkage",
                     "disk sensors and disk regions are not supported");
}

TEST_F(FormatsCli, PlannersListTheirCapabilities) {
  const CliRun r = Sensepath("planners --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j.empty());
  for (const auto& e : j) {
    ASSERT_TRUE(e.contains("capabilities")) << e["name"];
    for (const char* k : {"open_paths", "closed_tours", "free_start", "footprints", "disk_sensor", "disk_regions"})
      EXPECT_TRUE(e["capabilities"][k].is_boolean()) << e["name"] << " " << k;
  }
  // touring's optional lower bound is listed with its defaults (README, touring options).
  const auto touring = std::find_if(j.begin(), j.end(), [](const auto& e) { return e["name"] == "touring"; });
  ASSERT_NE(touring, j.end());
  std::map<std::string, nlohmann::json> options;
  for (const auto& o : (*touring)["options"]) options[o["key"]] = o;
  ASSERT_TRUE(options.count("bound") && options.count("bound_time_s"));
  EXPECT_EQ(options["bound"]["type"], "bool");
  EXPECT_EQ(options["bound"]["default"], "false");
  EXPECT_EQ(options["bound_time_s"]["type"], "real");
  const CliRun text = Sensepath("planners");
  EXPECT_NE(text.out.find("serves: open paths, footprints, disk sensor, disk regions"), std::string::npos);
}

}  // namespace
