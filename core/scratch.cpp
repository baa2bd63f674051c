#include "core/scratch.hpp"

#include <pthread.h>
#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <system_error>

namespace ctrlbench {
namespace {

struct ScratchRegistry {
  std::mutex mutex;
  std::vector<std::filesystem::path> paths;
  std::vector<pid_t> children;
};

// Leaked on purpose: the interrupt thread may use it while static destructors run. Held
// across fork, so that a child (an isolated case, which writes its trace through a scratch
// temporary) never inherits it locked by a thread that the fork did not copy.
ScratchRegistry& registry() {
  static ScratchRegistry* r = [] {
    auto* created = new ScratchRegistry;
    ::pthread_atfork([] { registry().mutex.lock(); }, [] { registry().mutex.unlock(); },
                     [] { registry().mutex.unlock(); });
    return created;
  }();
  return *r;
}

template <class T>
void erase_one(std::vector<T>& v, const T& x) {
  const auto it = std::find(v.begin(), v.end(), x);
  if (it != v.end()) v.erase(it);
}

}  // namespace

ScratchPath::ScratchPath(std::filesystem::path path) : path_(std::move(path)) {
  std::lock_guard lock(registry().mutex);
  registry().paths.push_back(path_);
}

ScratchPath::~ScratchPath() {
  if (owned_) {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::lock_guard lock(registry().mutex);
  erase_one(registry().paths, path_);
}

void ScratchPath::release() {
  owned_ = false;
  std::lock_guard lock(registry().mutex);
  erase_one(registry().paths, path_);
}

std::filesystem::path make_scratch_directory(const std::filesystem::path& parent, const std::string& prefix) {
  std::string templ = (parent.empty() ? std::filesystem::path(".") : parent) / (prefix + ".XXXXXX");
  if (::mkdtemp(templ.data()) == nullptr) {
    throw std::runtime_error("cannot create a scratch directory in " + parent.string() + ": " + std::strerror(errno));
  }
  return templ;
}

void register_child(pid_t pid) {
  std::lock_guard lock(registry().mutex);
  registry().children.push_back(pid);
}

void unregister_child(pid_t pid) {
  std::lock_guard lock(registry().mutex);
  erase_one(registry().children, pid);
}

void discard_scratch_and_children() {
  // Never unlocked: nothing registers, or forks, between this and the exit that follows.
  std::unique_lock lock(registry().mutex);
  lock.release();
  for (const pid_t pid : registry().children) ::kill(-pid, SIGKILL);
  for (const auto& p : registry().paths) {
    std::error_code ignored;
    std::filesystem::remove_all(p, ignored);
  }
  registry().paths.clear();
}

std::vector<std::filesystem::path> registered_scratch() {
  std::lock_guard lock(registry().mutex);
  return registry().paths;
}

}  // namespace ctrlbench
