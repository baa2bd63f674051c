// Controllers that crash or never return, for --isolate: the suite must survive them.
#include <csignal>

#include "framework/plugin.hpp"

namespace {
using namespace ctrlbench;

class Crashing final : public Controller {
 public:
  explicit Crashing(const ParamValues&) {}
  void reset(const NominalModel&, double) override { calls_ = 0; }
  double step(const Sample&) noexcept override {
    if (++calls_ == 1000) std::raise(SIGSEGV);  // a segmentation fault, 1000 steps in
    return 0.0;
  }

 private:
  int calls_ = 0;
};

class Looping final : public Controller {
 public:
  explicit Looping(const ParamValues&) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample&) noexcept override {
    for (volatile int forever = 1; forever;) {
    }
    return 0.0;
  }
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) {
  registrar.add_controller<Crashing>("test_crashing", "test plugin: segfaults after 1000 steps", {});
  registrar.add_controller<Looping>("test_looping", "test plugin: never returns from step()", {});
}
