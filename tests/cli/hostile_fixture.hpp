#pragma once
// A scratch directory to run ctrlbench in, and a small suite to vary.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "../common/run_command.hpp"

namespace ctrlbench::testing {

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ctrlbench_hostile_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  /// `args` of ctrlbench, run by the shell in the scratch directory.
  CommandResult in_dir(const std::string& args) const {
    return run_command("cd '" + dir_.string() + "' && " + CTRLBENCH_EXE + " " + args);
  }
  /// A suite of one short case; `overrides` (top-level key: JSON value) replace its members.
  static std::string quick_suite(const std::map<std::string, std::string>& overrides = {}) {
    std::map<std::string, std::string> m = {
        {"name", R"("q")"},
        {"controllers", R"(["pid"])"},
        {"plants", R"(["li2014"])"},
        {"references", R"(["step_1um"])"},
        {"sim", R"({"dt_s": 1e-8, "duration_s": 1e-4})"},
        {"timing", R"({"samples": 200, "warmup": 20})"},
    };
    for (const auto& [k, v] : overrides) m[k] = v;
    std::string s;
    for (const auto& [k, v] : m) {
      s += s.empty() ? "{" : ", ";
      s += "\"" + k + "\": " + v;
    }
    return s + "}";
  }
  std::filesystem::path dir_;
};

}  // namespace ctrlbench::testing
