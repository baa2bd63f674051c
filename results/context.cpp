#include "results/context.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

#include "core/build_info.hpp"

namespace ctrlbench::report {
namespace {

std::string cpu_model() {
  std::ifstream is("/proc/cpuinfo");
  std::string line;
  while (std::getline(is, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

nlohmann::json build_context() {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  return {{"date", utc_now()},
          {"host", host},
          {"cpu", cpu_model()},
          {"cores", std::thread::hardware_concurrency()},
          {"compiler", build_info::kCompiler},
          {"flags", build_info::kFlags},
          {"build_type", build_info::kBuildType},
          {"ctrlbench_version", build_info::kVersion},
          {"git_sha", build_info::kGitSha}};
}

}  // namespace ctrlbench::report
