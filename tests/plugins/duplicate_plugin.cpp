// A plugin that registers a name the built-ins already have.
#include "framework/plugin.hpp"

namespace {
class Zero final : public ctrlbench::Controller {
 public:
  explicit Zero(const ctrlbench::ParamValues&) {}
  void reset(const ctrlbench::NominalModel&, double) override {}
  double step(const ctrlbench::Sample&) noexcept override { return 0.0; }
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) { registrar.add_controller<Zero>("pid", "a second pid", {}); }
