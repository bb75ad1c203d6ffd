// The scenario formats beyond the thesis: closed tours, free start, disk regions, disk sensors
// and the DTSPN instance format; every older file still reads and writes back byte for byte.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sensepath/core/error.h"
#include "sensepath/core/scenario.h"

namespace sensepath {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseScenarioJson(text, "t");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string DtspnErrorOf(const std::string& text, double turn_radius = 1.0) {
  try {
    ParseDtspn(text, "d.txt", turn_radius);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// One line, naming `what`.
void ExpectError(const std::string& message, const std::string& what) {
  EXPECT_NE(message.find(what), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(ScenarioFormats, ClosedTourWithFreeStartDiskRegionsAndDiskSensor) {
  const auto s = ParseScenarioJson(
      R"({"tour": "closed", "vehicle": {"turn_radius": 0.5},
          "sensor": {"type": "disk", "radius": 0.3},
          "targets": [[1, 2, 0.25], [3, 4], [5, 6, 1]]})", "f");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].closed());
  EXPECT_TRUE(s[0].free_start);
  EXPECT_EQ(s[0].vehicle.turn_radius, 0.5);
  EXPECT_TRUE(s[0].sensor.is_disk());
  EXPECT_FALSE(s[0].sensor.is_rectangle());
  EXPECT_EQ(s[0].sensor.radius(), 0.3);
  ASSERT_EQ(s[0].regions.size(), 3u);
  EXPECT_EQ(s[0].region(0), 0.25);
  EXPECT_EQ(s[0].region(1), 0.0);  // sensed by the disk sensor
  EXPECT_EQ(s[0].region(2), 1.0);
  EXPECT_TRUE(s[0].has_regions());
  EXPECT_TRUE(s[0].uses_sensor());
}

TEST(ScenarioFormats, OpenIsTheDefaultAndAClosedTourMayKeepItsStart) {
  const auto open = ParseScenarioJson(
      R"({"tour": "open", "vehicle": {"x": 1, "y": 2, "heading": 3}, "targets": [[1, 1]]})", "f");
  EXPECT_FALSE(open[0].closed());
  EXPECT_FALSE(open[0].has_regions());
  EXPECT_TRUE(open[0].regions.empty());
  const auto closed = ParseScenarioJson(
      R"({"tour": "closed", "vehicle": {"x": 1, "y": 2, "heading": 3}, "targets": [[1, 1]]})", "f");
  EXPECT_TRUE(closed[0].closed());
  EXPECT_FALSE(closed[0].free_start);
  EXPECT_EQ(closed[0].start.heading, 3);
  // Written back, "open" is left out (it is the default), "closed" is kept.
  EXPECT_FALSE(ScenarioToJson(open[0]).contains("tour"));
  EXPECT_EQ(ScenarioToJson(closed[0])["tour"], "closed");
}

TEST(ScenarioFormats, NewFieldsRoundTripExactly) {
  const std::string text =
      "{\"tour\": \"closed\", \"vehicle\": {\"turn_radius\": 0.1, \"speed\": 2},"
      " \"sensor\": {\"type\": \"disk\", \"radius\": 0.123456789012345},"
      " \"targets\": [[0.1, 0.2, 0.3], [1e-7, -3.5], [2.5, 1.25, 1e-3]]}\n"
      "{\"tour\": \"closed\", \"vehicle\": {\"x\": 0.1, \"y\": 0.7, \"heading\": 6.1},"
      " \"targets\": [[4, 5], [6, 7, 8]]}\n";
  const auto first = ParseScenarioJson(text, "f");
  const std::string lines = ScenariosToJsonLines(first);
  const auto second = ParseScenarioJson(lines, "f");
  EXPECT_EQ(ScenariosToJsonLines(second), lines);
  ASSERT_EQ(second.size(), 2u);
  EXPECT_TRUE(second[0].free_start);
  EXPECT_EQ(second[0].sensor.radius(), 0.123456789012345);
  EXPECT_EQ(second[0].regions, (std::vector<double>{0.3, 0.0, 1e-3}));
  EXPECT_FALSE(second[1].free_start);
  EXPECT_EQ(second[1].start.y, 0.7);
  EXPECT_EQ(second[1].regions, (std::vector<double>{0.0, 8.0}));
}

TEST(ScenarioFormats, AFileWrittenBeforeTheNewFieldsIsWrittenBackByteForByte) {
  // A scenario set committed long before closed tours and regions existed.
  const std::string path =
      std::string(SENSEPATH_SOURCE_DIR) + "/experiments/configs/data/three-targets.jsonl";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  const auto scenarios = ParseScenarioJson(text.str(), path);
  ASSERT_EQ(scenarios.size(), 3u);
  EXPECT_EQ(ScenariosToJsonLines(scenarios), text.str());
  for (const auto& s : scenarios) {
    EXPECT_FALSE(s.closed());
    EXPECT_FALSE(s.has_regions());
  }
}

TEST(ScenarioFormats, BadInputIsOneLineNamingTheField) {
  // A free start on an open tour (explicit or by default).
  ExpectError(ErrorOf(R"({"vehicle": {"turn_radius": 1}, "targets": [[1, 1]]})"), "vehicle.x is missing");
  ExpectError(ErrorOf(R"({"tour": "open", "vehicle": {}, "targets": [[1, 1]]})"),
              "only a closed tour may leave its start free");
  // A closed tour gives all of the pose or none.
  ExpectError(ErrorOf(R"({"tour": "closed", "vehicle": {"x": 1, "y": 2}, "targets": [[1, 1]]})"),
              "vehicle.heading is missing");
  ExpectError(ErrorOf(R"({"tour": "round", "vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1]]})"),
              "scenario.tour must be \"open\" or \"closed\"");
  ExpectError(ErrorOf(R"({"tour": 1, "vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1]]})"),
              "scenario.tour");
  // Region radii.
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1, 0]]})"),
              "targets[0]: region radius r must be a positive number");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1], [1, 1, -2]]})"),
              "targets[1]: region radius r must be a positive number");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1, "r"]]})"),
              "targets[0] must be an [x, y, r] triple of numbers");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1, 1e999]]})"),
              "number overflow");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1, 1, 1]]})"),
              "targets[0] must be an [x, y] pair of numbers or [x, y, r]");
  // Disk sensor.
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "sensor": {"type": "disk"}, "targets": [[1, 1]]})"),
              "sensor.radius is missing");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "sensor": {"type": "disk", "radius": 0}, "targets": [[1, 1]]})"),
              "sensor.radius must be a positive number");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "sensor": {"type": "disk", "radius": 1, "along_track": 2}, "targets": [[1, 1]]})"),
              "sensor: unknown field 'along_track'");
  ExpectError(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "sensor": {"type": "circle"}, "targets": [[1, 1]]})"),
              "\"rectangle\", \"polygon\" or \"disk\"");
  // A closed tour keeps its turn radius's checks.
  ExpectError(ErrorOf(R"({"tour": "closed", "vehicle": {"turn_radius": -1}, "targets": [[1, 1]]})"),
              "vehicle.turn_radius must be positive");
}

TEST(ScenarioFormats, ValidateHoldsScenariosBuiltInCode) {
  Scenario s;
  s.targets = {{1, 1}, {2, 2}};
  s.free_start = true;
  ExpectError([&] {
    try {
      s.Validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), "free start on an open tour");
  s.tour = Tour::kClosed;
  EXPECT_NO_THROW(s.Validate());
  s.regions = {1.0};
  EXPECT_THROW(s.Validate(), InputError);  // one radius per target
  s.regions = {1.0, std::nan("")};
  EXPECT_THROW(s.Validate(), InputError);
  s.regions = {0.0, 2.0};
  EXPECT_NO_THROW(s.Validate());
}

TEST(ScenarioFormats, TargetsTxtCannotHoldClosedToursOrRegions) {
  Scenario s;
  s.targets = {{1, 1}};
  s.tour = Tour::kClosed;
  EXPECT_THROW(ScenariosToTargetsTxt({s}), InputError);
  s.tour = Tour::kOpen;
  s.regions = {3.0};
  EXPECT_THROW(ScenariosToTargetsTxt({s}), InputError);
}

TEST(Dtspn, ReadsRegionsAsAClosedTourWithFreeStart) {
  // The first lines of Behdani and Smith's instance 6-1 with delta 0.25, as OptimalDTSPN reads it.
  const Scenario s = ParseDtspn("4.86392 0.149846 0.25\n1.46245 3.64452 0.25\n\n  2.35701\t1.65899 0.5  \n",
                                "d.txt", 0.25);
  EXPECT_EQ(s.id, "d.txt");
  EXPECT_TRUE(s.closed());
  EXPECT_TRUE(s.free_start);
  EXPECT_EQ(s.vehicle.turn_radius, 0.25);
  ASSERT_EQ(s.targets.size(), 3u);
  EXPECT_EQ(s.targets[1], Eigen::Vector2d(1.46245, 3.64452));
  EXPECT_EQ(s.regions, (std::vector<double>{0.25, 0.25, 0.5}));
  EXPECT_FALSE(s.uses_sensor());
  // As JSON it is the same scenario.
  const auto back = ParseScenarioJson(ScenariosToJsonLines({s}), "j");
  EXPECT_EQ(ScenariosToJsonLines(back), ScenariosToJsonLines({s}));
  EXPECT_TRUE(back[0].free_start);
}

TEST(Dtspn, BadInstancesAreOneLineNamingTheLine) {
  ExpectError(DtspnErrorOf("1 2 0.5\n3 4\n"), "d.txt:2: expected 3 numbers \"x y r\"");
  ExpectError(DtspnErrorOf("1 2 0.5 7\n"), "d.txt:1: expected 3 numbers");
  ExpectError(DtspnErrorOf("1,2,0.5\n"), "d.txt:1: '1,2,0.5' is not an \"x y r\" line of numbers");
  ExpectError(DtspnErrorOf("1 2 0\n"), "d.txt:1: region radius r must be positive");
  ExpectError(DtspnErrorOf("1 2 -1\n"), "region radius r must be positive");
  ExpectError(DtspnErrorOf("1 nan 1\n"), "d.txt:1: non-finite number");
  ExpectError(DtspnErrorOf("inf 2 1\n"), "non-finite number");
  ExpectError(DtspnErrorOf("\n  \n"), "d.txt: no regions");
  ExpectError(DtspnErrorOf("1 2 1\n", 0.0), "turn radius must be a positive number");
  ExpectError(DtspnErrorOf("1 2 1\n", std::nan("")), "turn radius must be a positive number");
}

TEST(Dtspn, IsReadOnlyWhenAskedFor) {
  const std::string path = std::string(SENSEPATH_SOURCE_DIR) +
                           "/tests/data/dtspn/instances/dtspn-06-01-025-1.txt";
  const Scenario s = ReadScenario(path, ScenarioFormat::kDtspn, 0.25);
  EXPECT_EQ(s.targets.size(), 6u);
  EXPECT_EQ(s.region(5), 0.25);
  // By content it reads as targets.txt, whose first line needs commas.
  EXPECT_THROW(ReadScenario(path), InputError);
  EXPECT_THROW(ReadScenario(path, ScenarioFormat::kDtspn, 0.0), InputError);
  EXPECT_EQ(ScenarioFormatFromString("dtspn", "--format"), ScenarioFormat::kDtspn);
  ExpectError([] {
    try {
      ScenarioFormatFromString("csv", "--format");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), "--format must be auto, json, targets or dtspn, not 'csv'");
}

}  // namespace
}  // namespace sensepath
