// Suite files: what a user gets for each kind of mistake, and how cases are formed.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"
#include "bench/suite.hpp"

namespace ctrlbench {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const Registries& reg() {
  static const Registries r = builtin_registries();
  return r;
}

nlohmann::json minimal() {
  return nlohmann::json::parse(R"({"name": "t", "controllers": ["pid"], "plants": ["li2014"],
                                   "references": ["step_1um"]})");
}

// The ConfigError message `f` throws, or "(no error)".
template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string error_of(const nlohmann::json& j) {
  return message_of([&] { parse_suite(j, "s.json", reg()); });
}

TEST(Suite, MalformedJsonGivesLineAndColumn) {
  const ctrlbench::testing::ScratchDir scratch("malformed_suite");
  const auto path = scratch.path() / "suite.json";
  std::ofstream(path) << "{\n  \"name\": \"t\",\n  \"controllers\": [\"pid\",]\n}\n";
  EXPECT_THAT(message_of([&] { load_suite(path.string(), reg()); }),
              AllOf(HasSubstr(path.string()), HasSubstr("line 3"), HasSubstr("column")));
}

TEST(Suite, MissingFileIsNamed) {
  EXPECT_THAT(message_of([] { load_suite("no/such/suite.json", reg()); }),
              HasSubstr("no/such/suite.json: cannot open"));
}

TEST(Suite, UnknownKeysAreNamedWithTheirPath) {
  auto j = minimal();
  j["simm"] = nlohmann::json::object();
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("s.json: simm: unknown key"), HasSubstr("sim, timing")));
  j = minimal();
  j["sim"] = {{"dt", 1e-8}};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("s.json"), HasSubstr("unknown parameter 'dt'"), HasSubstr("dt_s")));
  j = minimal();
  j["controllers"] = {{{"name", "pid"}, {"parms", {}}}};
  EXPECT_THAT(error_of(j), HasSubstr("controllers[0].parms: unknown key"));
  j = minimal();
  j["controllers"] = {{{"name", "pid"}, {"params", {{"kq", 1.0}}}}};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("controllers[0]"), HasSubstr("unknown parameter 'kq'")));
}

TEST(Suite, WrongTypesSayWhatWasExpected) {
  auto j = minimal();
  j["sim"] = {{"dt_s", "1e-8"}};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("sim.dt_s"), HasSubstr("expected a number in s"), HasSubstr("string")));
  j = minimal();
  j["sim"] = {{"dt_s", -1e-8}};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("sim.dt_s = -1e-08"), HasSubstr("(0, inf)")));
  j = minimal();
  j["plants"] = "li2014";
  EXPECT_THAT(error_of(j), HasSubstr("plants: expected a list, got string"));
  j = minimal();
  j["sim"] = {{"seeds", {1, -2}}};
  EXPECT_THAT(error_of(j), HasSubstr("sim.seeds[1]: expected a non-negative integer"));
  j = minimal();
  j["budget"] = {{"fraction", 0.0}};
  EXPECT_THAT(error_of(j), HasSubstr("budget.fraction"));
}

TEST(Suite, UnknownNamesListTheKnownOnes) {
  auto j = minimal();
  j["references"] = {"step_5um"};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("references[0]"), HasSubstr("unknown reference 'step_5um'"),
                                 HasSubstr("step_1um"), HasSubstr("sine_5hz")));
  j = minimal();
  j.erase("plants");
  EXPECT_THAT(error_of(j), HasSubstr("plants: missing"));
}

TEST(Suite, EmptyCrossProductIsAnError) {
  auto j = minimal();
  j["controllers"] = nlohmann::json::array();
  EXPECT_THAT(error_of(j), HasSubstr("controllers: empty list"));
  const Suite s = parse_suite(minimal(), "s.json", reg());
  EXPECT_THAT(message_of([&] { expand_cases(s, "bl_smc"); }),
              HasSubstr("no case to run matches --filter \"bl_smc\""));
}

TEST(Suite, CasesAreTheCrossProductWithLabelsAndSeeds) {
  auto j = minimal();
  j["controllers"] = {"pid", {{"name", "pid"}, {"label", "pid_ff"}, {"params", {{"feedforward", true}}}}};
  j["references"] = {"step_1um", "sine_5hz"};
  j["sim"] = {{"seeds", {3, 4}}};
  const Suite s = parse_suite(j, "s.json", reg());
  const auto cases = expand_cases(s, "");
  ASSERT_EQ(cases.size(), 8u);
  EXPECT_EQ(cases[0].id, "pid/li2014/step_1um/3");
  EXPECT_EQ(cases[2].id, "pid_ff/li2014/step_1um/3");
  EXPECT_EQ(expand_cases(s, "pid_ff/.*/sine").size(), 2u);
}

TEST(Suite, DuplicateEntriesNeedALabel) {
  auto j = minimal();
  j["controllers"] = {"pid", "pid"};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("controllers[1]"), HasSubstr("appears twice")));
}

TEST(Suite, ExplicitCasesReferToEntries) {
  auto j = minimal();
  j["controllers"] = {"pid", "bl_smc"};
  j["cases"] = {{{"controller", "bl_smc"}, {"plant", "li2014"}, {"reference", "step_1um"}},
                {{"controller", "pid"}, {"plant", "li2014"}, {"reference", "step_1um"}}};
  const auto cases = expand_cases(parse_suite(j, "s.json", reg()), "");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].id, "bl_smc/li2014/step_1um");
  j["cases"] = {{{"controller", "tsm"}, {"plant", "li2014"}, {"reference", "step_1um"}}};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("cases[0].controller"), HasSubstr("\"tsm\" is not in the suite")));
}

// A trace file's name: the seed always (it appeared only with two seeds or more), a hash suffix
// only for a clash within the suite (a '+' alone got one), the same whatever --filter keeps.
TEST(Suite, TraceFileNamesFollowOneRule) {
  auto j = minimal();
  j["controllers"] = {{{"name", "pid"}, {"label", "pid+ff"}}, "bl_smc"};
  const auto one_seed = expand_cases(parse_suite(j, "s.json", reg()), "");
  ASSERT_EQ(one_seed.size(), 2u);
  EXPECT_EQ(one_seed[0].id, "pid+ff/li2014/step_1um");
  EXPECT_EQ(one_seed[0].trace_stem, "pid_ff__li2014__step_1um__0");
  EXPECT_EQ(one_seed[1].trace_stem, "bl_smc__li2014__step_1um__0");
  j["sim"] = {{"seeds", {3, 4}}};
  const auto two_seeds = expand_cases(parse_suite(j, "s.json", reg()), "");
  EXPECT_EQ(two_seeds[1].trace_stem, "pid_ff__li2014__step_1um__4");
  j["controllers"] = {{{"name", "pid"}, {"label", "pid+ff"}}, {{"name", "pid"}, {"label", "pid ff"}}};
  const auto clash = expand_cases(parse_suite(j, "s.json", reg()), "");
  EXPECT_EQ(clash[0].trace_stem.substr(0, 28), "pid_ff__li2014__step_1um__3~");
  EXPECT_NE(clash[0].trace_stem, clash[2].trace_stem);
  const auto filtered = expand_cases(parse_suite(j, "s.json", reg()), "pid\\+ff");
  ASSERT_EQ(filtered.size(), 2u);
  EXPECT_EQ(filtered[0].trace_stem, clash[0].trace_stem);  // the suite's names, not the filter's
}

// A controller listed and forgotten in `cases` ran nowhere, silently, exit 0: now the entry and
// the two ways out are named. Plants and references alike.
TEST(Suite, ExplicitCasesUseEveryEntry) {
  auto j = minimal();
  j["controllers"] = {"pid", "bl_smc"};
  j["cases"] = {{{"controller", "bl_smc"}, {"plant", "li2014"}, {"reference", "step_1um"}}};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("s.json: controllers[0]"), HasSubstr("\"pid\" is used by no entry of cases"),
                                 HasSubstr("add a case with \"controller\": \"pid\""),
                                 HasSubstr("remove it from controllers")));
  j["controllers"] = {"bl_smc"};
  j["references"] = {"step_1um", "sine_5hz"};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("references[1]"), HasSubstr("\"sine_5hz\" is used by no entry")));
  j["references"] = {"step_1um"};
  j["plants"] = {"li2014", "li2014_literal"};
  EXPECT_THAT(error_of(j), AllOf(HasSubstr("plants[1]"), HasSubstr("\"li2014_literal\" is used by no entry")));
}

TEST(Suite, ShortenedParamsApplyUnlessFull) {
  ComponentSpec c{"stair_100x10nm", {{"stair_m", 2e-8}}, "", {{"count", 10}}};
  EXPECT_EQ(effective_params(c, false), (nlohmann::json{{"stair_m", 2e-8}, {"count", 10}}));
  EXPECT_EQ(effective_params(c, true), (nlohmann::json{{"stair_m", 2e-8}}));
}

}  // namespace
}  // namespace ctrlbench
