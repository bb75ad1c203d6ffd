// End-to-end: `sensepath dtspn-bench` on the oracle instances of tests/data/dtspn, and its
// refusals of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/dtspn.h"

namespace {

using sensepath::testing::CliRun;

class DtspnBenchCli : public sensepath::testing::CliTest {};

TEST_F(DtspnBenchCli, ComparesWithTheReferenceBoundsPerN) {
  const std::string dir = sensepath::testing::DtspnDataDir();
  const CliRun r = Sensepath("dtspn-bench --instances " + dir +
                             " --n 6 --per-n 1 --opt headings=8 --opt positions=8 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["instances"].size(), 1u);
  const auto& row = j["instances"][0];
  const auto tours = sensepath::testing::ReadDtspnTours();
  EXPECT_EQ(row["name"], tours.front().name);
  EXPECT_EQ(row["lower_bound"].get<double>(), tours.front().lower_bound);
  EXPECT_TRUE(row["valid"].get<bool>());
  EXPECT_FALSE(row["below_lower_bound"].get<bool>());
  EXPECT_NEAR(row["ratio_to_upper_bound"].get<double>(),
              row["length"].get<double>() / tours.front().upper_bound, 1e-12);
  ASSERT_EQ(j["summary"].size(), 1u);
  EXPECT_EQ(j["summary"][0]["n"], 6);
  EXPECT_EQ(j["summary"][0]["below_lower_bound"], 0);
}

TEST_F(DtspnBenchCli, ATourBelowTheLowerBoundIsABug) {
  // A reference whose lower bound is above any tour: the command must say so and exit 1.
  const std::string dir = sensepath::testing::DtspnDataDir();
  const auto t = sensepath::testing::ReadDtspnTours().front();
  Write("reference.csv", "name,n,turn_radius,lower_bound,upper_bound,time_s\n" + t.name + ",6," +
                             std::to_string(t.turn_radius) + ",1000,1001,1\n");
  const CliRun r = Sensepath("dtspn-bench --instances " + dir + " --reference reference.csv --opt headings=8 "
                             "--opt positions=8");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find(t.name + ": below the lower bound"), std::string::npos) << r.out;
}

TEST_F(DtspnBenchCli, RefusesBadInputWithOneLine) {
  ExpectOneLineError("dtspn-bench --instances no-such-dir", "--reference: cannot read");
  Write("bad.csv", "name,n,turn_radius\nx,6,1\n");
  ExpectOneLineError("dtspn-bench --instances . --reference bad.csv", "no column 'lower_bound'");
  Write("missing.csv", "name,n,turn_radius,lower_bound,upper_bound,time_s\nnope,6,1,1,2,3\n");
  ExpectOneLineError("dtspn-bench --instances . --reference missing.csv", "no instance file for 'nope'");
  ExpectOneLineError("dtspn-bench --instances . --json --csv", "--json and --csv exclude each other");
}

}  // namespace
