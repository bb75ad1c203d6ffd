#include "sensepath/core/options.h"

#include <gtest/gtest.h>

#include <limits>

#include "sensepath/core/error.h"

namespace sensepath {
namespace {

struct Demo {
  double step = 0.5;
  int count = 3;
  bool flag = false;
  std::string mode = "a";
  void Declare(OptionSet& set) {
    set.Add("step", &step, "a real", 0.0, 1.0);
    set.Add("count", &count, "an int", 1);
    set.Add("flag", &flag, "a bool");
    set.Add("mode", &mode, "a choice", {"a", "b"});
  }
};

std::string ApplyError(const KeyValues& kv) {
  Demo d;
  OptionSet set;
  d.Declare(set);
  try {
    set.Apply(kv, "demo");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, ParseKeyValues) {
  const auto kv = ParseKeyValues({"a=1", "b=x=y", "c="});
  EXPECT_EQ(kv.at("a"), "1");
  EXPECT_EQ(kv.at("b"), "x=y");
  EXPECT_EQ(kv.at("c"), "");
  EXPECT_THROW(ParseKeyValues({"noequals"}), InputError);
  EXPECT_THROW(ParseKeyValues({"=1"}), InputError);
  EXPECT_THROW(ParseKeyValues({"a=1", "a=2"}), InputError);
}

TEST(Options, AppliesAndDescribes) {
  Demo d;
  OptionSet set;
  d.Declare(set);
  EXPECT_EQ(set.Describe()[0].default_value, "0.5");
  set.Apply({{"step", "0.25"}, {"count", "7"}, {"flag", "true"}, {"mode", "b"}}, "demo");
  EXPECT_EQ(d.step, 0.25);
  EXPECT_EQ(d.count, 7);
  EXPECT_TRUE(d.flag);
  EXPECT_EQ(d.mode, "b");
  EXPECT_EQ(set.ToJson()["count"], 7);
}

TEST(Options, ErrorsNameTheKey) {
  EXPECT_NE(ApplyError({{"nope", "1"}}).find("unknown option 'nope'"), std::string::npos);
  EXPECT_NE(ApplyError({{"step", "abc"}}).find("step"), std::string::npos);
  EXPECT_NE(ApplyError({{"step", "2"}}).find("must be in"), std::string::npos);
  EXPECT_NE(ApplyError({{"step", "nan"}}).find("not a finite number"), std::string::npos);
  EXPECT_NE(ApplyError({{"count", "1.5"}}).find("not an integer"), std::string::npos);
  EXPECT_NE(ApplyError({{"count", "0"}}).find("count"), std::string::npos);
  EXPECT_NE(ApplyError({{"flag", "maybe"}}).find("flag"), std::string::npos);
  EXPECT_NE(ApplyError({{"mode", "c"}}).find("not one of"), std::string::npos);
}

TEST(Options, CheckHoldsFieldsSetInCodeToTheDeclaredRanges) {
  Demo d;
  OptionSet set;
  d.Declare(set);
  EXPECT_EQ(set.Check(), "");
  d.step = 2.0;
  EXPECT_EQ(set.Check(), "option step: must be in [0, 1], got 2");
  d.step = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(set.Check(), "option step: must be a finite number, got nan");
  d.step = 0.5;
  d.count = 0;
  EXPECT_EQ(set.Check(), "option count: must be in [1, inf], got 0");
  d.count = 3;
  d.mode = "c";
  EXPECT_EQ(set.Check(), "option mode: 'c' is not one of: a, b");
}

TEST(Options, DescribeGivesTheAllowedRange) {
  Demo d;
  OptionSet set;
  d.Declare(set);
  const auto info = set.Describe();
  EXPECT_EQ(info[0].range, "[0, 1]");
  EXPECT_EQ(info[1].range, "[1, inf]");
  EXPECT_EQ(info[2].range, "true|false");
  EXPECT_EQ(info[3].range, "a|b");
}

}  // namespace
}  // namespace sensepath
