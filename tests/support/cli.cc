#include "support/cli.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sensepath::testing {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void CliTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  dir_ = fs::temp_directory_path() / ("sensepath_" + std::string(info->test_suite_name()) + "_" +
                                      info->name() + "_" + std::to_string(::getpid()));
  fs::create_directories(dir_);
  const char* bin = std::getenv("SENSEPATH_BIN");
  bin_ = fs::absolute(bin ? bin : "build/bin/sensepath").string();
  const char* src = std::getenv("SENSEPATH_SOURCE");
  source_ = fs::absolute(src ? src : SENSEPATH_SOURCE_DIR).string();
}

void CliTest::TearDown() { fs::remove_all(dir_); }

fs::path CliTest::Write(const std::string& name, const std::string& text) {
  const fs::path p = dir_ / name;
  std::ofstream(p) << text;
  return p;
}

CliRun CliTest::Sensepath(const std::string& args, const std::string& input) {
  std::ofstream(dir_ / "in.txt") << input;
  const std::string cmd = "cd '" + dir_.string() + "' && timeout 120 '" + bin_ + "' " + args +
                          " > out.txt 2> err.txt < in.txt";
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), Slurp(dir_ / "out.txt"), Slurp(dir_ / "err.txt")};
}

void CliTest::ExpectOneLineError(const CliRun& r, const std::string& what,
                                 const std::string& context) {
  EXPECT_EQ(r.code, 2) << context << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << context << "\n" << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << context << "\n" << r.err;
}

}  // namespace sensepath::testing
