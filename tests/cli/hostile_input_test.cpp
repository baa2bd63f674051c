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

}  // namespace
}  // namespace ctrlbench::testing
