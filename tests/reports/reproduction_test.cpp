#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "reports/reproduction.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

Run run(const std::string& id, std::map<std::string, double> metrics) {
  Run r;
  r.id = id;
  r.controller = "tsm_smdo";
  r.status = "ok";
  r.dt_s = 1e-8;
  r.integrator = "exact";
  r.metrics = std::move(metrics);
  return r;
}

TEST(Reproduction, PutsThePapersTablesBesideTheReport) {
  Report r;
  r.context = {{"date", "2026-01-01T00:00:00Z"}, {"cpu", "x"}, {"git_sha", "abc"}};
  r.runs = {run("tsm_smdo/li2014/step_1um", {{"settling_time_s", 1.83e-4}, {"overshoot_pct", 0.032}}),
            run("tsm_smdo/li2014_literal/step_1um", {{"settling_time_s", std::nan("")}, {"overshoot_pct", 0.0}}),
            run("tsm_smdo/li2014/sine_20hz", {{"rmse_m", 2e-15}, {"max_abs_error_m", 1e-11}})};
  std::ostringstream os;
  write_reproduction(os, r, "r.json");
  const std::string md = os.str();
  EXPECT_THAT(md, AllOf(HasSubstr("| 1 µm | 1.40 ms | 0.183 ms | does not settle |"), HasSubstr("0.50 %"),
                        HasSubstr("| 20 Hz | 1.411e-06 | 0.0019 | 2e-09 | 4e-18 | 1e-05 |"),
                        HasSubstr("mean square error"), HasSubstr("abc")));
}

TEST(Reproduction, NeedsTheReproductionSuitesRuns) {
  Report r;
  r.runs = {run("pid/li2014/step_1um", {})};
  std::ostringstream os;
  EXPECT_THROW(write_reproduction(os, r, "r.json"), std::runtime_error);
}

}  // namespace
}  // namespace ctrlbench::report
