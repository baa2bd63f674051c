// Reading callgrind's dumps: the client request's label and the region's count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ctrlbench
