// The lti controller from the command line: listed with its parameters, run from a suite, its
// design recorded in the report, and a discrete design at another period refused by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/ctrlbench_command.hpp"
#include "../common/scratch_dir.hpp"
#include "results/report.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ctrlbench::testing::run_ctrlbench;

TEST(LtiCli, ListShowsLtiAndItsArrayParameters) {
  const auto list = run_ctrlbench("list");
  EXPECT_EQ(list.code, 0);
  EXPECT_THAT(list.output, HasSubstr("lti"));
  const auto params = run_ctrlbench("list --params lti");
  EXPECT_EQ(params.code, 0);
  EXPECT_THAT(params.output, AllOf(HasSubstr("num  (array)"), HasSubstr("sos  (array)"), HasSubstr("anti_windup")));
}

TEST(LtiCli, ARunRecordsTheDiscreteDesignAndRefusesAnotherPeriod) {
  ctrlbench::testing::ScratchDir dir("lti_cli");
  const std::string suite = dir.write("lti.json", R"({"name": "lti", "plants": ["li2014"], "references": ["step_1um"],
      "controllers": [{"name": "lti", "label": "pi_notch", "params":
                         {"zeros": [[-1e4, 3e4], [-1e4, -3e4]], "poles": [0, -2e5, -2e5], "gain": 4e9, "method": "tustin"}},
                      {"name": "lti", "label": "wrong_dt", "params":
                         {"num": [1], "den": [1, -0.5], "domain": "z", "dt": 1e-6}}],
      "sim": {"dt_s": 1e-8, "duration_s": 1e-4}, "timing": {"samples": 100, "warmup": 10}})");
  const std::string out = dir.file("report.json");
  const auto r = run_ctrlbench("run " + suite + " -o " + out);
  const ctrlbench::report::Report report = ctrlbench::report::read_report(out);
  ASSERT_EQ(report.runs.size(), 2u) << r.output;
  const auto& good = report.runs[0].id.starts_with("pi_notch") ? report.runs[0] : report.runs[1];
  const auto& bad = report.runs[0].id.starts_with("pi_notch") ? report.runs[1] : report.runs[0];
  EXPECT_EQ(good.status, "ok") << good.error;
  const nlohmann::json& rec = good.controller_record;
  EXPECT_EQ(rec.at("order"), 3);
  EXPECT_EQ(rec.at("stability"), "marginal");  // the integrator
  EXPECT_EQ(rec.at("method"), "tustin");
  EXPECT_EQ(rec.at("zeros").at("e").size(), 3u);  // the pair, and tustin's zero at z = −1
  EXPECT_EQ(bad.status, "error");
  EXPECT_THAT(bad.error, HasSubstr("lti.dt = 1e-06 s is not the loop's period 1e-08 s"));
}

}  // namespace
