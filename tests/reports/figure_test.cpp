// Figures: any text becomes a title and nothing else, whatever it contains.
#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/have_tool.hpp"
#include "../common/scratch_dir.hpp"
#include "reports/page/figure.hpp"

namespace ctrlbench::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string read(const fs::path& p) {
  std::ifstream is(p);
  std::stringstream s;
  s << is.rdbuf();
  return s.str();
}

// What the SVG terminal writes for text: XML's escapes of & and <.
std::string as_svg_text(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '&' ? std::string("&amp;") : c == '<' ? std::string("&lt;") : std::string(1, c);
  return out;
}

// Titles an adversary would try: quotes of both kinds (leading, trailing, doubled),
// backslashes and escapes, gnuplot's command substitution (`...`), macros (@x), sprintf
// formats, a script's comment and continuation, XML, unicode, and a very long label.
const std::vector<std::string> kHostile = {
    "'",  "\"", "''", "'leading", "trailing'", "\"leading", "a\\b", "\\", "\\\\'", "\\n", "\\042",
    "`touch pwned_backquote`", "@pwned", "$pwned", "%s%n%d", "a # comment", "a \\", "; system('touch pwned_semicolon')",
    "' ; system(\"touch pwned_quote\") ; '", "<script>alert(1)</script>", "&amp;", "µ ω ξ → 🎛️ Ünïcødé",
    "{/Symbol a}^2_x", std::string(120, 'L') + "'\"", "plot", "reset",
};

class FigureTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::current_path(dir_); }  // a command that ran would leave its file here
  void TearDown() override { fs::current_path(fs::temp_directory_path()); }
  ctrlbench::testing::ScratchDir scratch_{"figure"};
  const fs::path& dir_ = scratch_.path();
};

// The inner text of a quoted gnuplot string may hold only [A-Za-z0-9 ._+,:()/-] and escapes
// \ooo. (Checked by hand, not with std::regex: GCC 12 warns inside <regex> under ASan.)
static bool only_safe_characters_and_octal_escapes(const std::string& inner) {
  const std::string safe = " ._+,:()/-";
  const auto octal = [](char c) { return c >= '0' && c <= '7'; };
  for (std::size_t i = 0; i < inner.size(); ++i) {
    const char c = inner[i];
    if (std::isalnum(static_cast<unsigned char>(c)) || safe.find(c) != std::string::npos) continue;
    if (c != '\\' || i + 3 >= inner.size() || !octal(inner[i + 1]) || !octal(inner[i + 2]) ||
        !octal(inner[i + 3]))
      return false;
    i += 3;
  }
  return true;
}

TEST(GnuplotString, KeepsOnlyAFixedSafeSetAndEscapesTheRestAsOctal) {
  for (const std::string& s : kHostile) {
    const std::string q = gnuplot_string(s);
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '"');
    EXPECT_EQ(q.back(), '"');
    const std::string inner = q.substr(1, q.size() - 2);
    EXPECT_TRUE(only_safe_characters_and_octal_escapes(inner)) << s << " -> " << q;
  }
  EXPECT_EQ(gnuplot_string("a'b"), "\"a\\047b\"");
  EXPECT_EQ(gnuplot_string("µ"), "\"\\302\\265\"");
}

TEST_F(FigureTest, EveryHostileTitleIsDrawnAsItselfAndRunsNothing) {
  if (!ctrlbench::testing::have_tool("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  Figure f;
  f.title = kHostile[18];
  f.xlabel = kHostile[3];
  f.ylabel = kHostile[6];
  for (std::size_t i = 0; i < kHostile.size(); ++i) {
    f.series.push_back({kHostile[i], "#0072B2", Series::Style::line, 1.5, {0.0, 1.0, 2.0}, {0.0, double(i), 1.0}});
  }
  f.markers.push_back({1.0, "budget 'x' \"y\"", "#CC0000"});
  // The target's own name is hostile too: it never appears in the script.
  const fs::path svg = dir_ / "fig' \"`touch pwned_name`\".svg";
  draw_svg(f, svg);
  const std::string text = read(svg);
  EXPECT_THAT(text, HasSubstr("</svg>"));
  for (std::size_t i = 0; i < kHostile.size(); ++i) {
    EXPECT_THAT(text, HasSubstr("<title>" + as_svg_text(kHostile[i]) + "</title>")) << "series " << i;
  }
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path(), svg) << "left behind or created: " << e.path();
  }
}

TEST_F(FigureTest, RefusesAColourThatIsNotHexAndCleansUp) {
  Figure f;
  f.series.push_back({"a", "red' ; system('touch pwned')", Series::Style::line, 1.5, {0.0}, {0.0}});
  EXPECT_THROW(draw_svg(f, dir_ / "x.svg"), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(FigureTest, AFailingGnuplotLeavesNoTargetAndNoScratch) {
  if (!ctrlbench::testing::have_tool("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  Figure f;
  f.log_x = true;  // every x is 0 or negative: gnuplot refuses the log scale
  f.series.push_back({"a", "#000000", Series::Style::line, 1.5, {-1.0, 0.0}, {0.0, 1.0}});
  EXPECT_THROW(draw_svg(f, dir_ / "x.svg"), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

// The SVG goes through the result-file writer: a symlink planted at the target is refused
// (not followed, not replaced), and so is a directory of that name, whose content survives.
TEST_F(FigureTest, NeverWritesThroughASymlinkNorOverADirectory) {
  if (!ctrlbench::testing::have_tool("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  std::ofstream(dir_ / "victim") << "precious";
  fs::create_symlink(dir_ / "victim", dir_ / "x.svg");
  fs::create_directory(dir_ / "d.svg");
  std::ofstream(dir_ / "d.svg/mine") << "mine";
  Figure f;
  f.series.push_back({"a", "#000000", Series::Style::line, 1.5, {0.0, 1.0}, {0.0, 1.0}});
  auto error_of = [&](const fs::path& svg) {
    try {
      draw_svg(f, svg);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error_of(dir_ / "x.svg"), HasSubstr("x.svg: is a symbolic link; refusing to write through it"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "x.svg"));
  EXPECT_EQ(read(dir_ / "victim"), "precious");
  EXPECT_THAT(error_of(dir_ / "d.svg"), HasSubstr("d.svg: exists and is not a regular file (a directory)"));
  EXPECT_EQ(read(dir_ / "d.svg/mine"), "mine");
  std::size_t entries = 0;
  for (auto it = fs::directory_iterator(dir_); it != fs::directory_iterator(); ++it) ++entries;
  EXPECT_EQ(entries, 3u);  // victim, x.svg, d.svg: no scratch left
}

// A gnuplot that hangs (here a stand-in first on PATH that sleeps and keeps a child) is killed
// with its process group at the timeout, and leaves nothing behind.
TEST_F(FigureTest, AGnuplotThatHangsIsKilledAtTheTimeoutWithItsChildren) {
  const ctrlbench::testing::ScratchDir bin("hanging_gnuplot");
  const std::string pids = bin.file("pids");
  const std::string script = bin.write("gnuplot", "#!/bin/sh\nsleep 300 &\necho $$ $! > " + pids + "\nwait\n");
  fs::permissions(script, fs::perms::owner_all);
  const std::string old_path = std::getenv("PATH");
  ::setenv("PATH", (bin.path().string() + ":" + old_path).c_str(), 1);
  Figure f;
  f.series.push_back({"a", "#000000", Series::Style::line, 1.5, {0.0, 1.0}, {0.0, 1.0}});
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  try {
    draw_svg(f, dir_ / "x.svg", 0.5);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::setenv("PATH", old_path.c_str(), 1);
  EXPECT_THAT(error, HasSubstr("gnuplot did not finish within 0.5 s and was killed"));
  EXPECT_GE(waited_s, 0.5);
  EXPECT_LT(waited_s, 30.0);  // far below the sleep: it did not wait for the script to end
  EXPECT_TRUE(fs::is_empty(dir_));
  std::ifstream is(pids);
  pid_t shell = 0, sleeper = 0;
  ASSERT_TRUE(is >> shell >> sleeper) << "the stand-in did not start";
  // Killed: gone, or a zombie its new parent (init) has not reaped yet.
  for (const pid_t pid : {shell, sleeper}) {
    bool gone = false;
    for (int i = 0; i < 500 && !gone; ++i) {
      std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
      const std::string text((std::istreambuf_iterator<char>(stat)), {});
      gone = text.empty() || text.find(") Z") != std::string::npos;
      if (!gone) ::usleep(10000);
    }
    EXPECT_TRUE(gone) << "pid " << pid << " survived";
    if (!gone) ::kill(pid, SIGKILL);
  }
}

}  // namespace
}  // namespace ctrlbench::report
