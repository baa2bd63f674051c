// Loading plugins through the command line: what works, and what each failure says.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/ctrlbench_command.hpp"
#include "../common/scratch_dir.hpp"
#include "framework/build_optimization.hpp"
#include "results/report.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

using Result = ctrlbench::testing::CommandResult;

using ctrlbench::testing::run_ctrlbench;

TEST(Plugins, AGoodPluginAddsEntriesListedWithTheirOrigin) {
  const Result r = run_ctrlbench(std::string("list --plugin ") + PLUGIN_good);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("test_proportional"), HasSubstr(PLUGIN_good), HasSubstr("test_ramp"),
                              HasSubstr("pid"), HasSubstr("[built-in]")));
  const Result params = run_ctrlbench(std::string("list --params test_proportional --plugin ") + PLUGIN_good);
  EXPECT_THAT(params.output, AllOf(HasSubstr("kp"), HasSubstr("V/m")));
}

TEST(Plugins, PluginPathDirectoriesAreLoaded) {
  const ctrlbench::testing::ScratchDir scratch("plugin_path");
  const fs::path& dir = scratch.path();
  fs::copy_file(PLUGIN_good, dir / "good.so");
  const Result r = run_ctrlbench("list controllers", "CTRLBENCH_PLUGIN_PATH=" + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("test_proportional"), HasSubstr((dir / "good.so").string())));
  const Result missing = run_ctrlbench("list controllers", "CTRLBENCH_PLUGIN_PATH=/no/such/dir");
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.output, HasSubstr("CTRLBENCH_PLUGIN_PATH: /no/such/dir is not a directory"));
}

TEST(Plugins, EachLoadingErrorNamesTheFileAndTheCause) {
  const ctrlbench::testing::ScratchDir scratch("not_a_library");
  const fs::path text = scratch.path() / "text.so";
  std::ofstream(text) << "not an ELF file\n";
  const std::pair<std::string, std::string> cases[] = {
      {"/no/such/plugin.so", "plugin /no/such/plugin.so: no such file"},
      {text.string(), "not a loadable shared library"},
      {PLUGIN_no_entry, "not a ctrlbench plugin (no entry point ctrlbench_plugin_register"},
      {PLUGIN_abi_mismatch, "built for plugin ABI version 999, this ctrlbench has version 2"},
      {PLUGIN_duplicate, "controller 'pid' from " + std::string(PLUGIN_duplicate) + " is already registered (from built-in)"},
  };
  for (const auto& [path, message] : cases) {
    const Result r = run_ctrlbench("list --plugin " + path);
    EXPECT_EQ(r.code, 2) << path << ": " << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(path), HasSubstr(message)));
  }
}

// What a plugin declares is checked as the built-ins' declarations are not: a name that would
// split a case id, a default its own range refuses.
TEST(Plugins, ADeclarationThatCannotBeRunIsALoadingError) {
  const std::pair<std::string, std::string> cases[] = {
      {PLUGIN_slash_name, "\"test/slashed\" contains '/', which separates the parts of a case id"},
      {PLUGIN_bad_default, "controller 'test_bad_default' from " + std::string(PLUGIN_bad_default) +
                               ".kp: default -1 is outside its declared range (0, inf)"},
  };
  for (const auto& [path, message] : cases) {
    const Result r = run_ctrlbench("list --plugin " + path);
    EXPECT_EQ(r.code, 2) << path << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << path;
  }
}

// `--plugin` takes one path a flag: `run --plugin a.so suite.json` loaded suite.json as a
// second plugin ("not a loadable shared library") and ran nothing. Every subcommand that
// takes --plugin, with the positional argument after it.
TEST(Plugins, PluginTakesOnePathAFlagAndLeavesThePositionalsAlone) {
  const ctrlbench::testing::ScratchDir scratch("plugin_flag");
  const fs::path suite = scratch.path() / "suite.json";
  std::ofstream(suite) << R"({"name": "flag", "controllers": ["test_proportional"], "plants": ["li2014"],
      "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 1e-5}})";
  const std::string plugin = std::string(" --plugin ") + PLUGIN_good + " ";
  const Result run = run_ctrlbench("run" + plugin + suite.string() + " --no-timing -o " + (scratch.path() / "r.json").string());
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("test_proportional/li2014"));
  const Result list = run_ctrlbench("list" + plugin + "controllers --plugin " + PLUGIN_misbehaving);
  EXPECT_EQ(list.code, 0) << list.output;
  EXPECT_THAT(list.output, AllOf(HasSubstr("test_proportional"), HasSubstr("test_crashing")));  // both loaded
  // The others fail on their positional argument, named as what it is, not as a plugin.
  const std::pair<std::string, std::string> others[] = {
      {"tune" + plugin + suite.string(), suite.string() + ": tuning"},
      {"cost" + plugin + "no_such_controller", "no_such_controller is neither a suite (file or built-in) nor a registered controller"},
      {"report" + plugin + (scratch.path() / "none.json").string() + " --out " + (scratch.path() / "page").string(),
       (scratch.path() / "none.json").string()},
  };
  for (const auto& [args, message] : others) {
    const Result r = run_ctrlbench(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(message), Not(HasSubstr("not a loadable shared library")))) << args;
  }
}

// A plugin built without optimisation timed 36 ns where the built-ins' optimised code took 20,
// unmarked. Its CTRLBENCH_PLUGIN records __OPTIMIZE__; the report and the timing table say it.
TEST(Plugins, AnUnoptimisedPluginsTimingIsMarked) {
  const ctrlbench::testing::ScratchDir scratch("unoptimized");
  const fs::path suite = scratch.path() / "suite.json";
  std::ofstream(suite) << R"({"name": "opt", "controllers": ["test_proportional", "pid"], "plants": ["li2014"],
      "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 1e-5}, "timing": {"samples": 200, "warmup": 10}})";
  const auto optimized_of = [&](const char* plugin) {
    const fs::path report = scratch.path() / "report.json";
    const Result r = run_ctrlbench("run " + suite.string() + " --plugin " + plugin + " -o " + report.string());
    EXPECT_EQ(r.code, 0) << r.output;
    std::map<std::string, std::optional<bool>> out;
    for (const auto& run : ctrlbench::report::read_report(report).runs) out[run.controller] = run.timing->controller_optimized;
    out["marked in the table"] = r.output.find("* step() built without optimisation") != std::string::npos;
    return out;
  };
  const auto unoptimized = optimized_of(PLUGIN_unoptimized);
  EXPECT_EQ(unoptimized.at("test_proportional"), false);
  EXPECT_EQ(unoptimized.at("pid"), ctrlbench::library_built_optimized());  // the built-ins: libctrlbench's build
  EXPECT_EQ(unoptimized.at("marked in the table"), true);
  const auto good = optimized_of(PLUGIN_good);  // built with the flags of libctrlbench
  EXPECT_EQ(good.at("test_proportional"), ctrlbench::library_built_optimized());
  EXPECT_EQ(good.at("marked in the table"), !ctrlbench::library_built_optimized());
}

// A path without a slash names a file of the working directory, and that file is what is
// loaded: not a library of the same name that dlopen's search (LD_LIBRARY_PATH first) finds.
TEST(Plugins, APathWithoutASlashLoadsTheFileOfTheWorkingDirectory) {
  const ctrlbench::testing::ScratchDir scratch("plugin_cwd");
  fs::create_directory(scratch.path() / "work");
  fs::create_directory(scratch.path() / "libs");
  fs::copy_file(PLUGIN_good, scratch.path() / "work" / "plugin.so");
  fs::copy_file(PLUGIN_duplicate, scratch.path() / "libs" / "plugin.so");  // fails to register if loaded
  const Result r = ctrlbench::testing::run_command("cd " + (scratch.path() / "work").string() +
                                                   " && LD_LIBRARY_PATH=" + (scratch.path() / "libs").string() + " " +
                                                   CTRLBENCH_EXE + " list controllers --plugin plugin.so");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("test_proportional"));
}

TEST(Plugins, IsolateSurvivesACrashAndAHang) {
  const ctrlbench::testing::ScratchDir scratch("isolate");
  const fs::path& dir = scratch.path();
  const fs::path suite = dir / "suite.json";
  std::ofstream(suite) << R"({"name": "isolate", "controllers": ["pid", "test_crashing", "test_looping", "bl_smc"],
      "plants": ["li2014"], "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 1e-4},
      "timing": {"samples": 500, "warmup": 50}})";
  const fs::path report = dir / "report.json";
  const Result r = run_ctrlbench("run " + suite.string() + " --isolate --case-timeout 2 --plugin " + PLUGIN_misbehaving +
                       " -o " + report.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rep = ctrlbench::report::read_report(report);
  ASSERT_EQ(rep.runs.size(), 4u);
  std::map<std::string, std::string> status;
  for (const auto& run : rep.runs) status[run.controller] = run.status;
  EXPECT_EQ(status["pid"], "ok");
  EXPECT_EQ(status["bl_smc"], "ok");
  EXPECT_EQ(status["test_crashing"], "crashed");
  EXPECT_EQ(status["test_looping"], "timeout");
  for (const auto& run : rep.runs) {
    if (run.status == "ok") {
      EXPECT_TRUE(run.timing.has_value()) << run.id;
      EXPECT_TRUE(std::isfinite(run.metrics.at("rmse_m"))) << run.id;
    }
    if (run.controller == "test_crashing") {
      // SIGSEGV (11), or SIGABRT (6) where a sanitizer catches the fault and aborts.
      EXPECT_THAT(run.error, HasSubstr("killed by signal"));
    }
  }
}

// A plugin cut short (a partial download): dlopen would map it and die of SIGBUS reading
// past its end. Every length must be refused by name instead.
TEST(Plugins, ATruncatedLibraryIsRefusedNotMapped) {
  const auto size = fs::file_size(PLUGIN_good);
  std::ifstream good(PLUGIN_good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(good)), {});
  const ctrlbench::testing::ScratchDir scratch("truncated");
  const fs::path cut = scratch.path() / "cut.so";
  for (const double fraction : {0.5, 0.25, 0.9, 0.999, 0.01}) {
    const auto n = static_cast<std::size_t>(fraction * static_cast<double>(size));
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(n));
    const Result r = run_ctrlbench("list --plugin " + cut.string());
    EXPECT_EQ(r.code, 2) << n << " of " << size << " bytes: " << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(cut.string()), HasSubstr("not a loadable shared library"))) << n;
  }
  const Result fifo = run_ctrlbench("list --plugin /dev/stdin < /dev/null");
  EXPECT_EQ(fifo.code, 2) << fifo.output;
}

TEST(Plugins, ARegistrationThatThrowsANonStdValueIsALoadingError) {
  const Result r = run_ctrlbench(std::string("list --plugin ") + PLUGIN_throwing_register);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr(PLUGIN_throwing_register),
                              HasSubstr("registration failed: an exception of a type that is not std::exception")));
}

class HostilePlugin : public ::testing::Test {
 protected:
  // A suite of `controllers` (a JSON list) and pid, run with the hostile plugin.
  Result run_suite(const std::string& controllers, const std::string& flags) const {
    std::ofstream(dir_ / "suite.json") << R"({"name": "hostile", "controllers": )" << controllers
                                       << R"(, "plants": ["li2014"], "references": ["step_1um"],
        "sim": {"dt_s": 1e-8, "duration_s": 1e-4}, "timing": {"samples": 500, "warmup": 50, "repetitions": 3}})";
    return run_ctrlbench("run " + (dir_ / "suite.json").string() + " " + flags + " --plugin " + PLUGIN_hostile + " --plugin " +
               PLUGIN_misbehaving + " -o " + (dir_ / "report.json").string());
  }
  std::map<std::string, ctrlbench::report::Run> runs() const {
    std::map<std::string, ctrlbench::report::Run> out;
    for (auto& r : ctrlbench::report::read_report(dir_ / "report.json").runs) out[r.controller] = r;
    return out;
  }
  ctrlbench::testing::ScratchDir scratch_{"hostile_plugin"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(HostilePlugin, ExceptionsOfAnyTypeInAnyPhaseAreTheirCasesErrors) {
  for (const char* flags : {"", "--isolate"}) {
    const Result r = run_suite(R"(["test_throwing_constructor", "pid", "test_throwing_in_timing"])", flags);
    ASSERT_EQ(r.code, 0) << flags << r.output;
    auto by = runs();
    ASSERT_EQ(by.size(), 3u);
    EXPECT_EQ(by["pid"].status, "ok") << flags;
    EXPECT_TRUE(by["pid"].timing.has_value()) << flags;
    EXPECT_EQ(by["test_throwing_constructor"].status, "error") << flags;
    EXPECT_THAT(by["test_throwing_constructor"].error, HasSubstr("not std::exception")) << flags;
    EXPECT_EQ(by["test_throwing_in_timing"].status, "error") << flags;
    EXPECT_THAT(by["test_throwing_in_timing"].error, AllOf(HasSubstr("timing: "), HasSubstr("not std::exception")))
        << flags;
    EXPECT_TRUE(std::isfinite(by["test_throwing_in_timing"].metrics.at("rmse_m"))) << flags;  // the simulation stands
    fs::remove(dir_ / "report.json");
  }
}

TEST_F(HostilePlugin, ExitFromStepIsNeverASilentSuccess) {
  const Result alone = run_suite(R"(["pid", "test_exiting"])", "--threads 1");
  EXPECT_EQ(alone.code, 3) << alone.output;
  EXPECT_THAT(alone.output, AllOf(HasSubstr("exit() was called during the run"), HasSubstr("Rerun with --isolate")));
  EXPECT_FALSE(fs::exists(dir_ / "report.json"));

  const Result isolated = run_suite(R"(["pid", "test_exiting"])", "--isolate");
  ASSERT_EQ(isolated.code, 0) << isolated.output;
  auto by = runs();
  EXPECT_EQ(by["pid"].status, "ok");
  EXPECT_EQ(by["test_exiting"].status, "crashed");
  EXPECT_THAT(by["test_exiting"].error, HasSubstr("called exit() instead of returning"));
}

TEST_F(HostilePlugin, ACrashWithoutIsolationSaysToRerunWithIsolate) {
  const Result r = run_suite(R"(["test_crashing"])", "");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("ctrlbench: crashed during the run"), HasSubstr("rerun with --isolate")));
  EXPECT_FALSE(fs::exists(dir_ / "report.json"));
}

}  // namespace
