// A case assembled once (bench/case.hpp): the params each component gets, the run's identity,
// the resolved params a report records, and the components built from them.
#include <gtest/gtest.h>

#include "bench/case.hpp"
#include "bench/builtins.hpp"

namespace ctrlbench {
namespace {

const Registries& reg() {
  static const Registries r = builtin_registries();
  return r;
}

Suite two_by_two(const char* integrator) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "t",
    "controllers": ["tsm_smdo", {"name": "pid", "label": "pid_fast", "params": {"kp": 2.0},
                                 "shortened": {"kp": 3.0}}],
    "plants": ["li2014", {"name": "li2014", "label": "exact", "params": {"integrator": "exact"}}],
    "references": [{"name": "staircase", "params": {"count": 100}, "shortened": {"count": 10}}],
    "sim": {"seeds": [0, 7]}})");
  if (integrator) j["sim"]["integrator"] = integrator;
  return parse_suite(j, "t.json", reg());
}

const Case& case_named(const std::vector<Case>& cases, const std::string& id) {
  for (const Case& c : cases) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no case " + id);
}

TEST(CaseAssembly, ShortenedParamsApplyUnlessFullAndTheSuitesIntegratorOnlyWhereAPlantNamesNone) {
  const Suite s = two_by_two("odeint_dopri5");
  const auto cases = expand_cases(s, "");
  ASSERT_EQ(cases.size(), 2u * 2u * 1u * 2u);
  const Case& c = case_named(cases, "pid_fast/li2014/staircase/7");
  const CaseParams shortened = case_params(s, c, false);
  EXPECT_EQ(shortened.controller, (nlohmann::json{{"kp", 3.0}}));
  EXPECT_EQ(shortened.reference, (nlohmann::json{{"count", 10}}));
  EXPECT_EQ(shortened.plant, (nlohmann::json{{"integrator", "odeint_dopri5"}}));
  const CaseParams full = case_params(s, c, true);
  EXPECT_EQ(full.controller, (nlohmann::json{{"kp", 2.0}}));
  EXPECT_EQ(full.reference, (nlohmann::json{{"count", 100}}));
  // A plant that names its integrator keeps it; without a suite integrator nothing is added.
  EXPECT_EQ(case_params(s, case_named(cases, "pid_fast/exact/staircase/7"), true).plant,
            (nlohmann::json{{"integrator", "exact"}}));
  EXPECT_EQ(case_params(two_by_two(nullptr), c, true).plant, nlohmann::json::object());
}

TEST(CaseAssembly, TheRunCarriesTheCasesIdentityAndItsResolvedParams) {
  const Suite s = two_by_two(nullptr);
  const auto cases = expand_cases(s, "");
  const Case& c = case_named(cases, "pid_fast/exact/staircase/7");
  const report::Run run = case_run(s, c);
  EXPECT_EQ(run.id, "pid_fast/exact/staircase/7");
  EXPECT_EQ(run.controller, "pid");
  EXPECT_EQ(run.plant, "li2014");
  EXPECT_EQ(run.reference, "staircase");
  EXPECT_EQ(run.seed, 7u);
  EXPECT_EQ(run.dt_s, s.sim.dt_s);
  EXPECT_TRUE(run.status.empty());
  const CaseParams p = case_params(s, c, false);
  const nlohmann::json resolved = resolved_params(s, c, reg(), p);
  // Every declared parameter, with the case's values where it gives them.
  EXPECT_EQ(resolved.at("controller").size(), reg().controllers.get("pid").specs.size());
  EXPECT_EQ(resolved.at("controller").at("kp"), 3.0);
  EXPECT_EQ(resolved.at("plant").at("integrator"), "exact");
  EXPECT_EQ(resolved.at("reference").at("count"), 10);
  const CaseObjects o = build_case(s, c, reg(), p);
  ASSERT_TRUE(o.plant && o.controller && o.reference);
  EXPECT_EQ(o.plant->plant().integrator(), "exact");
}

TEST(CaseAssembly, BadParamsAreRefusedByTheFactoriesNamingTheField) {
  const Suite s = two_by_two(nullptr);
  const auto cases = expand_cases(s, "");
  const Case& c = case_named(cases, "pid_fast/li2014/staircase/0");
  CaseParams p = case_params(s, c, false);
  p.controller["kp"] = "high";
  try {
    build_case(s, c, reg(), p);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pid.kp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ctrlbench
