#pragma once
// A scratch directory to run ctrlbench in, and a small suite to vary.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "../common/run_command.hpp"
#include "../common/scratch_dir.hpp"

namespace ctrlbench::testing {

class Hostile : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) const { return scratch_.write(name, text); }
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
  ScratchDir scratch_{"hostile"};
  const std::filesystem::path& dir_ = scratch_.path();
};

}  // namespace ctrlbench::testing
