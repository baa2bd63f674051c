// The layers of cmake/layers.txt, checked on the tree: no file includes a header of a folder on
// its own line or below it, each folder's target_link_libraries names exactly the folders its
// files include, and plugin code (examples/, the test plugins) includes only what the SDK
// installs. The checker runs first on a small planted tree, so that it is seen to find what it
// is for.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Folder → its line in the layer file (0 at the bottom).
std::map<std::string, int> read_layers(const fs::path& file) {
  std::map<std::string, int> rank;
  std::istringstream in(read_text(file));
  std::string line;
  int level = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string folder;
    while (words >> folder) rank[folder] = level;
    ++level;
  }
  return rank;
}

bool is_source(const fs::path& p) {
  const auto ext = p.extension().string();
  return ext == ".hpp" || ext == ".cpp" || ext == ".h" || ext == ".in";
}

/// Every `#include "..."` of a file, as written. (Parsed by hand: GCC 12's <regex> trips
/// -Wmaybe-uninitialized under the sanitizers.)
std::vector<std::string> quoted_includes(const fs::path& p) {
  std::vector<std::string> out;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string hash, rest;
    words >> hash;
    if (hash == "#") words >> hash, hash = "#" + hash;
    if (hash != "#include") continue;
    words >> std::ws;
    std::getline(words, rest);
    if (rest.size() < 2 || rest.front() != '"') continue;
    const auto close = rest.find('"', 1);
    if (close != std::string::npos) out.push_back(rest.substr(1, close - 1));
  }
  return out;
}

std::string first_component(const std::string& include) {
  const auto slash = include.find('/');
  return slash == std::string::npos ? std::string() : include.substr(0, slash);
}

/// The folders `folder`'s target_link_libraries calls name (ctrlbench_<folder> of a layer).
std::set<std::string> linked_layers(const fs::path& cmake_file, const std::string& folder,
                                    const std::map<std::string, int>& rank) {
  const std::string text = read_text(cmake_file);
  const std::string call = "target_link_libraries(";
  std::set<std::string> out;
  for (auto at = text.find(call); at != std::string::npos; at = text.find(call, at + 1)) {
    const auto end = text.find(')', at);
    std::istringstream args(text.substr(at + call.size(), end - at - call.size()));
    std::string target, word;
    args >> target;
    if (target != "ctrlbench_" + folder) continue;
    while (args >> word) {
      if (word.rfind("ctrlbench_", 0) == 0 && rank.count(word.substr(10))) out.insert(word.substr(10));
    }
  }
  return out;
}

/// What is wrong with the tree at `root`, one line a finding.
std::vector<std::string> layering_findings(const fs::path& root) {
  const auto rank = read_layers(root / "cmake" / "layers.txt");
  std::vector<std::string> findings;
  for (const auto& [folder, level] : rank) {
    std::set<std::string> used;
    if (!fs::is_directory(root / folder)) {
      findings.push_back(folder + ": in cmake/layers.txt but not a folder");
      continue;
    }
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      if (!entry.is_regular_file() || !is_source(entry.path())) continue;
      const auto file = fs::relative(entry.path(), root).string();
      for (const auto& include : quoted_includes(entry.path())) {
        const auto target = first_component(include);
        if (!rank.count(target)) {
          findings.push_back(file + ": includes \"" + include + "\", not under a folder of cmake/layers.txt");
          continue;
        }
        if (target == folder) continue;
        used.insert(target);
        if (rank.at(target) >= level)
          findings.push_back(file + ": includes \"" + include + "\" of layer " + std::to_string(rank.at(target)) +
                             ", not below its own (" + std::to_string(level) + ")");
      }
    }
    const auto cmake_file = root / folder / "CMakeLists.txt";
    if (folder == "microbench") continue;  // an executable of the whole library, not a layer library
    const auto linked = linked_layers(cmake_file, folder, rank);
    for (const auto& u : used)
      if (!linked.count(u)) findings.push_back(folder + "/CMakeLists.txt: ctrlbench_" + folder + " uses " + u + " but does not link ctrlbench_" + u);
    for (const auto& l : linked)
      if (!used.count(l)) findings.push_back(folder + "/CMakeLists.txt: ctrlbench_" + folder + " links ctrlbench_" + l + " but includes nothing of it");
  }
  return findings;
}

/// Includes of plugin code outside what ctrlbench::sdk installs (core/, framework/).
std::vector<std::string> plugin_findings(const fs::path& root, const std::vector<fs::path>& files) {
  std::vector<std::string> findings;
  for (const auto& f : files)
    for (const auto& include : quoted_includes(root / f)) {
      const auto target = first_component(include);
      if (target != "core" && target != "framework")
        findings.push_back(f.string() + ": includes \"" + include + "\", which the SDK does not install");
    }
  return findings;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += "  " + l + "\n";
  return out;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

TEST(Layering, TheCheckerFindsAPlantedUpwardIncludeAndEveryLinkMismatch) {
  ctrlbench::testing::ScratchDir dir("layering");
  const fs::path root = dir.path();
  write(root / "cmake/layers.txt", "# bottom first\nlow\nmid other\nhigh\n");
  write(root / "low/a.hpp", "#include \"low/b.hpp\"\n");
  write(root / "low/CMakeLists.txt", "ctrlbench_layer_library(low a.cpp)\n");
  write(root / "other/o.hpp", "\n");
  write(root / "other/CMakeLists.txt", "ctrlbench_layer_library(other o.cpp)\n");
  // mid: includes low (linked) and high (upward) and other (beside it); links low and high.
  write(root / "mid/m.cpp", "#include \"low/a.hpp\"\n  #  include \"high/h.hpp\"\n#include \"other/o.hpp\"\n");
  write(root / "mid/CMakeLists.txt",
        "ctrlbench_layer_library(mid m.cpp)\ntarget_link_libraries(ctrlbench_mid PUBLIC ctrlbench_low\n"
        "  ctrlbench_high)\n");
  // high: uses mid without linking it, links low without using it, includes an unknown folder.
  write(root / "high/h.hpp", "#include \"mid/m.hpp\"\n#include \"nowhere/x.hpp\"\n");
  write(root / "high/CMakeLists.txt", "target_link_libraries(ctrlbench_high PUBLIC ctrlbench_low ctrlbench_base)\n");
  const auto found = layering_findings(root);
  const std::set<std::string> got(found.begin(), found.end());
  const std::set<std::string> want{
      "mid/m.cpp: includes \"high/h.hpp\" of layer 2, not below its own (1)",
      "mid/m.cpp: includes \"other/o.hpp\" of layer 1, not below its own (1)",
      "mid/CMakeLists.txt: ctrlbench_mid uses other but does not link ctrlbench_other",
      "high/h.hpp: includes \"nowhere/x.hpp\", not under a folder of cmake/layers.txt",
      "high/CMakeLists.txt: ctrlbench_high uses mid but does not link ctrlbench_mid",
      "high/CMakeLists.txt: ctrlbench_high links ctrlbench_low but includes nothing of it",
  };
  EXPECT_EQ(got, want) << joined(found);
  EXPECT_EQ(plugin_findings(root, {"mid/m.cpp"}),
            (std::vector<std::string>{"mid/m.cpp: includes \"low/a.hpp\", which the SDK does not install",
                                      "mid/m.cpp: includes \"high/h.hpp\", which the SDK does not install",
                                      "mid/m.cpp: includes \"other/o.hpp\", which the SDK does not install"}));
}

TEST(Layering, EveryIncludeOfTheTreeGoesDownAndEveryFolderLinksExactlyWhatItIncludes) {
  const fs::path root = CTRLBENCH_SOURCE_DIR;
  const auto findings = layering_findings(root);
  EXPECT_TRUE(findings.empty()) << joined(findings);
  // The check saw the real tree: every layer of the file is a folder with sources.
  const auto rank = read_layers(root / "cmake" / "layers.txt");
  EXPECT_GE(rank.size(), 10u);
  EXPECT_EQ(rank.at("core"), 0);
  EXPECT_LT(rank.at("framework"), rank.at("controllers"));
  EXPECT_LT(rank.at("framework"), rank.at("lti"));  // linear systems: below what runs them
  EXPECT_LT(rank.at("lti"), rank.at("controllers"));
  EXPECT_LT(rank.at("lti"), rank.at("plants"));
  EXPECT_LT(rank.at("bench"), rank.at("reports"));
  EXPECT_LT(rank.at("compare"), rank.at("cli"));
}

TEST(Layering, PluginCodeIncludesOnlyTheInstalledSdk) {
  const fs::path root = CTRLBENCH_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const auto* dir : {"examples", "tests/plugins"})
    for (const auto& entry : fs::recursive_directory_iterator(root / dir))
      if (entry.is_regular_file() && entry.path().extension() == ".cpp" &&
          (std::string(dir) == "examples" || entry.path().filename().string().ends_with("_plugin.cpp")))
        files.push_back(fs::relative(entry.path(), root));
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 8u);  // the example and the test plugins
  const auto findings = plugin_findings(root, files);
  EXPECT_TRUE(findings.empty()) << joined(findings);
}

}  // namespace
