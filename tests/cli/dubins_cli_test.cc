// End-to-end tests of `sensepath dubins` and of the constrained-end planners' option errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using sensepath::testing::CliRun;

class DubinsCli : public sensepath::testing::CliTest {};

TEST_F(DubinsCli, WritesLengthAndWordPerLine) {
  const CliRun r = Sensepath("dubins",
                          "0,0,0,1000,0,0,1700\n"
                          "# a comment and a blank line get an empty line\n\n"
                          "0,0,0,0,8500,3.141592653589793,1700\n");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string a, comment, blank, b, rest;
  std::getline(in, a);
  std::getline(in, comment);
  std::getline(in, blank);
  std::getline(in, b);
  EXPECT_EQ(comment, "");
  EXPECT_EQ(blank, "");
  EXPECT_FALSE(std::getline(in, rest)) << "output line k answers input line k";
  EXPECT_NEAR(std::stod(a.substr(0, a.find(','))), 1000.0, 1e-9);
  EXPECT_TRUE(a.ends_with(",LSL") || a.ends_with(",RSR")) << a;
  // A left U-turn with a 5100 ft straight: pi * 1700 + 5100.
  EXPECT_NEAR(std::stod(b.substr(0, b.find(','))), 3.141592653589793 * 1700 + 5100, 1e-6);
  EXPECT_TRUE(b.ends_with(",LSL")) << b;
}

TEST_F(DubinsCli, AllWritesSixLengths) {
  const CliRun r = Sensepath("dubins --all", "0,0,0,10,0,3.141592653589793,1700\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), ','), 5) << r.out;
  EXPECT_NE(r.out.find("inf"), std::string::npos) << r.out;  // the mixed words do not exist
}

TEST_F(DubinsCli, AbsurdHeadingsAndBinaryGarbageAreRefusedPrintably) {
  ExpectOneLineError(Sensepath("dubins", "0,0,1e16,1,1,1,1700\n"), "h0 must be within +-1e6 rad");
  ExpectOneLineError(Sensepath("dubins", "0,0,0,1,1,-1e308,1700\n"), "h1 must be within +-1e6 rad");
  // 1e291 turning radii apart: the squared distance overflowed and the length was infinite.
  ExpectOneLineError(Sensepath("dubins", "0,0,6.283185307179586,1e-9,0,0,1e-300\n"),
                     "coordinates must be within 1e9 turning radii");
  EXPECT_EQ(Sensepath("dubins", "0,0,0,1.7e12,0,0,1700\n").code, 0) << "1e9 turning radii is still fine";
  const CliRun r = Sensepath("dubins", std::string("0,0,\x01\x1b[31m\xff", 11) + ",1,1,1,1700\n");
  ExpectOneLineError(r, "line 1");
  EXPECT_NE(r.err.find("\\x01\\x1B[31m\\xFF"), std::string::npos) << r.err;
  for (char c : r.err) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7f)) << int(c);
}

TEST_F(DubinsCli, BadLinesAreOneLineErrorsNamingTheLine) {
  ExpectOneLineError(Sensepath("dubins", "0,0,0,1,1,1,1700\n0,0,x,1,1,1,1700\n"), "line 2");
  ExpectOneLineError(Sensepath("dubins", "0,0,0,1,1,1\n"), "line 1: expected 7");
  ExpectOneLineError(Sensepath("dubins", "0,0,0,1,1,1,0\n"), "rho must be positive");
  ExpectOneLineError(Sensepath("dubins", "0,0,0,1,1,nan,1700\n"), "non-finite");
  ExpectOneLineError(Sensepath("dubins", "0,0,0,1,1,1,1700,\n"), "expected 7");
}

TEST_F(DubinsCli, PlannersPlanVerifyAndRejectBadOptions) {
  std::ofstream(dir_ / "s.json") << R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2},
    "targets": [[1500, 800], [2100, 1900], [400, 2600]]})";
  for (const char* planner : {"dubins-global", "dubins-bracket", "dubins-reduced", "dubins-nlopt"}) {
    const CliRun p = Sensepath(std::string("plan --scenario s.json --json --planner ") + planner);
    ASSERT_EQ(p.code, 0) << planner << p.err;
    std::ofstream(dir_ / "plan.json") << p.out;
    const CliRun v = Sensepath("verify --scenario s.json --plan plan.json");
    EXPECT_EQ(v.code, 0) << planner << v.out << v.err;
    EXPECT_TRUE(nlohmann::json::parse(p.out)["details"].contains("headings")) << planner;
  }
  const std::string plan = "plan --scenario s.json --planner ";
  ExpectOneLineError(Sensepath(plan + "dubins-global --opt resolution_deg=-1"), "resolution_deg");
  // 3! 360^2 = 777,600 strings: over a cap of 1000 is refused, never run (6 targets at 1 deg
  // would be 4e15 strings under the default cap of 2e10).
  ExpectOneLineError(Sensepath(plan + "dubins-global --opt max_strings=1000"), "max_strings");
  ExpectOneLineError(Sensepath(plan + "dubins-nlopt --opt algorithm=GN_NOPE"),
                     "unknown NLopt algorithm 'GN_NOPE'");
  ExpectOneLineError(Sensepath(plan + "dubins-nlopt --opt max_evaluations=0"), "max_evaluations");
  ExpectOneLineError(Sensepath(plan + "dubins-bracket --opt order=0,0,1"), "permutation");
}

TEST_F(DubinsCli, LinkagePlansPassSensepathVerify) {
  // §2.3: the sensor, not the vehicle, passes over each target; `sensepath verify` re-flies it.
  std::ofstream(dir_ / "s.json") << R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2},
    "targets": [[1500, 800], [2100, 1900], [400, 2600]]})";
  for (const char* planner : {"linkage-global", "linkage-bracket", "linkage-nlopt", "linkage-ipopt"}) {
    for (const char* offset : {"both", "zero"}) {
      const CliRun p = Sensepath(std::string("plan --scenario s.json --json --planner ") + planner +
                                 " --opt offset=" + offset +
                                 (std::string(planner) == "linkage-global" ? " --opt resolution_deg=20" : ""));
      ASSERT_EQ(p.code, 0) << planner << p.err;
      std::ofstream(dir_ / "plan.json") << p.out;
      const CliRun v = Sensepath("verify --scenario s.json --plan plan.json");
      EXPECT_EQ(v.code, 0) << planner << " " << offset << v.out << v.err;
      EXPECT_EQ(nlohmann::json::parse(p.out)["details"]["phi1"].size(), 3u) << planner;
    }
  }
  // The offset as a search variable too (2n variables), by the planner made for many variables.
  const CliRun f = Sensepath("plan --scenario s.json --json --planner linkage-nlopt --opt offset=free");
  ASSERT_EQ(f.code, 0) << f.err;
  std::ofstream(dir_ / "plan.json") << f.out;
  EXPECT_EQ(Sensepath("verify --scenario s.json --plan plan.json").code, 0);
  EXPECT_EQ(nlohmann::json::parse(f.out)["details"]["phi1_theta"].size(), 6u);
  const std::string plan = "plan --scenario s.json --planner ";
  ExpectOneLineError(Sensepath(plan + "linkage-bracket --opt offset=free"), "over the limit");
  ExpectOneLineError(Sensepath(plan + "linkage-bracket --opt offset=sideways"), "offset");
  ExpectOneLineError(Sensepath(plan + "linkage-bracket --opt standoff=600"), "standoff");
  ExpectOneLineError(Sensepath(plan + "linkage-global --opt resolution_deg=0.5"), "max_strings");
}

}  // namespace
