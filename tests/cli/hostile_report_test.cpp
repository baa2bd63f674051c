// A report as input, written by an adversary: `report` bounds what it simulates again as `run`
// bounds a suite, and a report that cannot be understood is exit 2 naming the file and the field.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/have_tool.hpp"
#include "hostile_fixture.hpp"

namespace ctrlbench::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

class HostileReport : public Hostile {
 protected:
  // A report of one short case (quick_suite), as JSON to edit.
  nlohmann::json good_report() {
    write("q.json", quick_suite());
    const CommandResult r = in_dir("run q.json --no-timing -o good.json");
    EXPECT_EQ(r.code, 0) << r.output;
    nlohmann::json j;
    std::ifstream(dir_ / "good.json") >> j;
    return j;
  }
  void write_json(const std::string& name, const nlohmann::json& j) { write(name, j.dump()); }
};

// The report's suite says 5e9 steps of one row each: the page would simulate them again. It is
// refused as the same run would be, before anything is simulated, unless --force.
TEST_F(HostileReport, ReportAppliesRunsLimitsToTheSuiteItSimulatesAgain) {
  nlohmann::json forged = good_report();
  forged["suite"]["sim"] = {{"dt_s", 1e-8}, {"duration_s", 50}, {"decimation", 1}};
  write_json("forged.json", forged);
  const std::string refused[][2] = {
      {"report forged.json --out page", "forged.json: the run needs about "},
      {"report good.json --out page --max-steps 1000", "the run has 1e+04 steps, more than --max-steps 1e+03; pass --force"},
  };
  for (const auto& [args, message] : refused) {
    const CommandResult r = in_dir(args);
    EXPECT_EQ(r.code, 2) << args << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr("estimate: 1 case, "), HasSubstr(message), Not(HasSubstr("simulating"))))
        << args;
    EXPECT_FALSE(fs::exists(dir_ / "page/index.html")) << args;
  }
  if (!have_tool("gnuplot")) GTEST_SKIP() << "gnuplot is not installed: the forced page is not drawn";
  const CommandResult forced = in_dir("report good.json --out page --max-steps 1000 --force");
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_TRUE(fs::exists(dir_ / "page/index.html"));
}

}  // namespace
}  // namespace ctrlbench::testing
