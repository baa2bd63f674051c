// same_results A.json B.json: exit 0 when the two reports hold the same results, bit for bit:
// the same runs in the same order with the same id, status, error, parameters, step count and
// metrics, the same Monte Carlo samples (every sample's status, draws and metrics, their
// aggregates) and the same pairs between controllers. Context and timing may differ (date,
// host, measured times). For the recipe tests: merged shards against one process.
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

nlohmann::json read(const char* path) {
  std::ifstream is(path);
  if (!is) throw std::runtime_error(std::string(path) + ": cannot open");
  return nlohmann::json::parse(is);
}

// A double prints as the shortest text that reads back as itself: equal text, equal bits.
bool same(const nlohmann::json& a, const nlohmann::json& b, const std::string& what) {
  if (a.dump() == b.dump()) return true;
  std::cerr << "differs: " << what << "\n  " << a.dump().substr(0, 400) << "\n  " << b.dump().substr(0, 400) << "\n";
  return false;
}

nlohmann::json results(const nlohmann::json& run) {
  return {{"id", run.at("id")},           {"status", run.at("status")},
          {"error", run.value("error", "")}, {"params", run.at("params")},
          {"steps", run.at("sim").at("steps")}, {"metrics", run.at("metrics")},
          {"samples", run.value("samples", nlohmann::json())}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: same_results A.json B.json\n";
    return 2;
  }
  try {
    const nlohmann::json a = read(argv[1]), b = read(argv[2]);
    const auto& ra = a.at("runs");
    const auto& rb = b.at("runs");
    bool ok = same(ra.size(), rb.size(), "number of runs");
    for (std::size_t i = 0; ok && i < ra.size(); ++i) {
      ok = same(results(ra[i]), results(rb[i]), "run " + std::to_string(i) + " (" + ra[i].value("id", "?") + ")");
    }
    ok = ok && same(a.value("pairs", nlohmann::json()), b.value("pairs", nlohmann::json()), "pairs");
    if (ok) {
      std::cout << "same results: " << ra.size() << " runs, " << a.value("pairs", nlohmann::json::array()).size()
                << " pairs\n";
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "same_results: " << e.what() << "\n";
    return 2;
  }
}
