// The ctrlbench command against input written by an adversary: nothing runs that the user
// did not ask for, nothing is written where it should not be, every refusal is exit 2 with
// the cause named and no report.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/run_command.hpp"
#include "hostile_fixture.hpp"

namespace ctrlbench::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

TEST_F(Hostile, ANewlineInAnyNameOrLabelIsRefusedBeforeAnythingRuns) {
  const std::string payload = R"(p\nsystem(\"touch pwned\")\n#)";
  const std::string fields[][3] = {
      {"controllers", R"([{"name": "pid", "label": "PAYLOAD"}])", "controllers[0].label"},
      {"plants", R"([{"name": "li2014", "label": "PAYLOAD"}])", "plants[0].label"},
      {"references", R"([{"name": "step_1um", "label": "PAYLOAD"}])", "references[0].label"},
      {"controllers", R"(["PAYLOAD"])", "controllers[0]"},
      {"controllers", R"([{"name": "PAYLOAD"}])", "controllers[0].name"},
      {"name", R"("PAYLOAD")", "name"},
  };
  for (const auto& [key, value, where] : fields) {
    std::string v = value;
    v.replace(v.find("PAYLOAD"), 7, payload);
    write("inj.json", quick_suite({{key, v}}));
    const CommandResult r = in_dir("run inj.json -o report.json --html page");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(where + ": control character U+000A"), HasSubstr("inj.json")));
    EXPECT_FALSE(fs::exists(dir_ / "pwned")) << where;
    EXPECT_FALSE(fs::exists(dir_ / "report.json")) << where;
    EXPECT_FALSE(fs::exists(dir_ / "page")) << where;
  }
}

TEST_F(Hostile, HostileButPrintableLabelsAreDrawnAsThemselves) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  // Quotes that end gnuplot strings of either kind, its command substitution, a comment.
  const std::string label = R"(' ; system(\"touch pwned\") ; ` touch pwned ` \" # \\)";
  write("q.json", quick_suite({{"controllers", R"([{"name": "pid", "label": ")" + label + R"("}])"}}));
  const CommandResult r = in_dir("run q.json -o report.json --html page");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "pwned"));
  std::ifstream svg(dir_ / "page/fig/step_1um_y.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr(R"(<title>' ; system("touch pwned") ; ` touch pwned ` " # \/li2014</title>)"));
}

TEST_F(Hostile, TheOutputDirectoryNeverReachesTheScript) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  write("q.json", quick_suite());
  ASSERT_EQ(in_dir("run q.json --no-timing -o report.json").code, 0);
  const CommandResult r = in_dir("report report.json --out \"$(printf 'pg\\nsystem(\"touch pwned\")\\n#')\"");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "pwned"));
  EXPECT_TRUE(fs::exists(dir_ / "pg\nsystem(\"touch pwned\")\n#" / "fig" / "step_1um_y.svg"));
}

TEST_F(Hostile, StepCountsOutOfReachAreParseErrors) {
  const std::string sims[][2] = {
      {R"({"dt_s": 1e-300})", "references[0]: sim.duration_s/sim.dt_s"},
      {R"({"dt_s": 1e-8, "duration_s": 1e308})", "references[0]: sim.duration_s/sim.dt_s"},
      {R"({"dt_s": 1e-9, "duration_s": 1000})", "more than the 10000000000 a case may have"},  // 1e12 steps
      {R"({"dt_s": 1e-8, "duration_s": 1e-4, "seeds": [1, 2, 1]})", "sim.seeds[2]: 1 is also sim.seeds[0]"},
  };
  for (const auto& [sim, message] : sims) {
    write("s.json", quick_suite({{"sim", sim}}));
    const CommandResult r = in_dir("run s.json -o report.json");
    EXPECT_EQ(r.code, 2) << sim << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << sim;
    EXPECT_FALSE(fs::exists(dir_ / "report.json"));
  }
}

TEST_F(Hostile, UnboundedJsonIsRefusedWithItsCause) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');  // overflowed the stack
  const std::string cases[][2] = {
      {quick_suite({{"description", deep}}), "nested deeper than 32 levels"},
      {quick_suite({{"description", R"([["a"]])"}}), "description: expected a string"},
      {quick_suite({{"description", "\"" + std::string(5000, 'x') + "\""}}), "description: 5000 bytes, more than the 4096"},
      {R"({"name": "q", "name": "r", "controllers": ["pid"], "plants": ["li2014"], "references": ["step_1um"]})",
       "duplicate key \"name\""},
  };
  for (const auto& [text, message] : cases) {
    write("s.json", text);
    const CommandResult r = in_dir("run s.json -o report.json");
    EXPECT_EQ(r.code, 2) << message << r.output.substr(0, 300);
    EXPECT_THAT(r.output, HasSubstr(message));
    EXPECT_FALSE(fs::exists(dir_ / "report.json"));
  }
  for (const char* special : {"/dev/zero", "/tmp", "/dev/null"}) {
    const CommandResult r = in_dir(std::string("run ") + special + " -o report.json");
    EXPECT_EQ(r.code, 2) << special << r.output;
    EXPECT_THAT(r.output, HasSubstr("not a regular file")) << special;
    const CommandResult c = in_dir(std::string("compare ") + special + " " + special);
    EXPECT_EQ(c.code, 2) << special << c.output;
    EXPECT_THAT(c.output, HasSubstr("not a regular file")) << special;
  }
}

TEST_F(Hostile, TheReportIsNeverWrittenThroughASymlinkOrOverADevice) {
  write("q.json", quick_suite());
  write("victim", "precious");
  fs::create_symlink(dir_ / "victim", dir_ / "report.json");
  const CommandResult r = in_dir("run q.json --no-timing -o report.json");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is a symbolic link; refusing to write through it"));
  std::ifstream victim(dir_ / "victim");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(victim), {}), "precious");
  const CommandResult full = in_dir("run q.json --no-timing -o /dev/full");
  EXPECT_EQ(full.code, 2) << full.output;
  EXPECT_THAT(full.output, HasSubstr("/dev/full: exists and is not a regular file"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

}  // namespace
}  // namespace ctrlbench::testing
