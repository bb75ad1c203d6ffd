#include "sensepath/core/scenario.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sensepath/core/error.h"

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

TEST(ScenarioJson, DesignExampleWithDefaults) {
  const auto s = ParseScenarioJson(
      R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2},
          "targets": [[1500, 800], [2100, 1900], [400, 2600]]})", "f");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].vehicle.turn_radius, 1700);
  EXPECT_EQ(s[0].vehicle.speed, 394);
  EXPECT_TRUE(s[0].sensor.is_rectangle());
  EXPECT_EQ(s[0].sensor.cross_track(), 2000);
  EXPECT_EQ(s[0].targets.size(), 3u);
  EXPECT_EQ(s[0].start.heading, 1.2);
}

TEST(ScenarioJson, PolygonSensorAndRoundTrip) {
  const auto s = ParseScenarioJson(
      R"({"vehicle": {"x": 1, "y": 2, "heading": 3, "turn_radius": 500, "speed": 50},
          "sensor": {"type": "polygon", "vertices": [[0,-100],[300,-200],[300,200],[0,100]]},
          "targets": [[10, 20]]})", "f");
  const std::string lines = ScenariosToJsonLines({s[0], s[0]});
  const auto back = ParseScenarioJson(lines, "g");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(ScenarioToJson(back[1]), ScenarioToJson(s[0]));
  EXPECT_EQ(back[1].vehicle.turn_radius, 500);
  EXPECT_FALSE(back[1].sensor.is_rectangle());
}

TEST(ScenarioJson, BadInputNamesTheField) {
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": []})").find("no targets"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0}, "targets": [[1,1]]})").find("vehicle.heading"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0, "turn_radius": 0}, "targets": [[1,1]]})").find("turn_radius"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0, "turn_radius": -5}, "targets": [[1,1]]})").find("turn_radius"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1,1e999]]})").find("number overflow"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": NaN, "y": 0, "heading": 0}, "targets": [[1,1]]})").find("malformed JSON"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1]]})").find("targets[0]"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "target": [[1,1]]})").find("unknown field 'target'"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "sensor": {"type": "circle"}, "targets": [[1,1]]})").find("sensor.type"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"vehicle\": {\"x\": 0, \"y\": 0, \"heading\": 0}, \"targets\": [[1,1]]}\n{\"vehicle\": 3}").find("t:2"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1,1]])").find("malformed"), std::string::npos);
}

TEST(TargetsTxt, ReadsConcatenatedBlocks) {
  const auto s = ParseTargetsTxt("100,200,0.5\n3\n1,2\n3,4\n5,6\n17\n\n0,0,0\n1\n9,9\n18\n", "tt");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].id, "17");
  EXPECT_EQ(s[0].targets.size(), 3u);
  EXPECT_EQ(s[0].start.y, 200);
  EXPECT_EQ(s[1].targets[0].x(), 9);
  const auto back = ParseTargetsTxt(ScenariosToTargetsTxt(s), "tt2");
  EXPECT_EQ(back[0].targets[2], s[0].targets[2]);
}

TEST(TargetsTxt, TruncatedAndMalformed) {
  auto error = [](const std::string& t) {
    try {
      ParseTargetsTxt(t, "tt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("100,200,0.5\n3\n1,2\n3,4\n").find("truncated"), std::string::npos);
  EXPECT_NE(error("100,200,0.5\n3\n1,2\n3,4\n5,6\n").find("set number"), std::string::npos);
  EXPECT_NE(error("100,200\n1\n1,2\n0\n").find("expected 3"), std::string::npos);
  EXPECT_NE(error("100,200,x\n1\n1,2\n0\n").find("not a list of numbers"), std::string::npos);
  EXPECT_NE(error("100,200,0\n0\n0\n").find("target count"), std::string::npos);
  EXPECT_NE(error("100,200,inf\n1\n1,2\n0\n").find("non-finite"), std::string::npos);
  EXPECT_NE(error("100,200,0\n1\nnan,2\n0\n").find("non-finite"), std::string::npos);
}

TEST(ReadScenarios, MissingFile) {
  try {
    ReadScenarios("/nonexistent/x.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace sensepath
