// Reading callgrind's dumps: the client request's label and the region's count, and the
// absolute count per step measure_cost makes of a stand-in valgrind's dumps of known slope.
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"
#include "bench/builtins.hpp"
#include "bench/cost/cost.hpp"

namespace ctrlbench {
namespace {

using ::testing::HasSubstr;

// The header of a dump valgrind 3.19 wrote after CALLGRIND_DUMP_STATS_AT("region/1000").
constexpr const char* kDump =
    "version: 1\ncreator: callgrind-3.19.0\npid: 30909\ncmd:  ./t\npart: 1\n\n"
    "desc: I1 cache: \ndesc: D1 cache: \ndesc: LL cache: \n\n"
    "desc: Timerange: Basic block 0 - 30546\ndesc: Trigger: Client Request: region/1000\n\n"
    "positions: line\nevents: Ir\nsummary: 7018\n\n\ntotals: 7018\n";

TEST(CallgrindDump, LabelAndCount) {
  const CallgrindDump d = parse_callgrind_dump(kDump, "callgrind.out.1");
  EXPECT_EQ(d.label, "region/1000");
  EXPECT_EQ(d.instructions, 7018.0);
}

TEST(CallgrindDump, ADumpWithoutLabelOrCountIsRefusedNamingTheFile) {
  try {
    parse_callgrind_dump("events: Ir\nsummary: 12\n", "callgrind.out.3");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("callgrind.out.3: no 'desc: Trigger: Client Request:' line"));
  }
  EXPECT_THROW(parse_callgrind_dump("desc: Trigger: Client Request: x\n", "f"), std::runtime_error);
  EXPECT_THROW(parse_callgrind_dump("desc: Trigger: Client Request: x\nsummary: many\n", "f"), std::runtime_error);
}

// A stand-in for valgrind, first on PATH: it writes the dumps callgrind would for case 0,
// each region's count a fixed set-up plus a known count per step (step: 500 + 43 a step,
// loop: 9000 + 121.5 a step), and runs nothing.
class FakeValgrind {
 public:
  FakeValgrind() : old_path_(getenv("PATH") ? getenv("PATH") : "") {
    const std::filesystem::path script = dir_.path() / "valgrind";
    std::ofstream(script) << R"(#!/bin/sh
for a in "$@"; do case $a in --callgrind-out-file=*) out=${a#--callgrind-out-file=} ;; esac; done
n=1
for region in "step 100 4800" "step 200 9100" "loop 100 21150" "loop 200 33300"; do
  set -- $region
  printf 'version: 1\ndesc: Trigger: Client Request: ctrlbench-cost 0 %s %s\nevents: Ir\nsummary: %s\n' "$1" "$2" "$3" > "$out.$n"
  n=$((n + 1))
done
)";
    std::filesystem::permissions(script, std::filesystem::perms::owner_all);
    setenv("PATH", (dir_.path().string() + ":" + old_path_).c_str(), 1);
  }
  ~FakeValgrind() { setenv("PATH", old_path_.c_str(), 1); }

 private:
  ctrlbench::testing::ScratchDir dir_{"fake_valgrind"};
  std::string old_path_;
};

TEST(MeasureCost, ACountPerStepIsTheSlopeBetweenTheTwoRegionsNotTheirRatio) {
#if defined(__SANITIZE_ADDRESS__) || !__has_include(<valgrind/callgrind.h>)
  GTEST_SKIP() << "cost needs a build with valgrind's headers and without AddressSanitizer";
#endif
  const Registries reg = builtin_registries();
  const Suite s = parse_suite(nlohmann::json::parse(R"({"name": "c", "controllers": ["pid"], "plants": ["li2014"],
                                                        "references": ["step_1um"]})"),
                              "cost suite", reg);
  const FakeValgrind valgrind;
  const report::Report r = measure_cost(s, expand_cases(s, ""), reg, 100, {"true"});
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].status, "ok") << r.runs[0].error;
  ASSERT_TRUE(r.runs[0].timing.has_value());
  EXPECT_EQ(r.runs[0].timing->instructions_per_step, 43.0);        // (9100 − 4800) / 100
  EXPECT_EQ(r.runs[0].timing->loop_instructions_per_step, 121.5);  // (33300 − 21150) / 100
}

}  // namespace
}  // namespace ctrlbench
