// A controller whose name holds '/': a case id "a/b/li2014/step_1um" would be cut in the wrong
// place by the page and by compare. Its registration must fail.
#include "framework/plugin.hpp"

namespace {
using namespace ctrlbench;

class Zero final : public Controller {
 public:
  explicit Zero(const ParamValues&) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample&) noexcept override { return 0.0; }
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) { registrar.add_controller<Zero>("test/slashed", "test plugin: '/' in its name", {}); }
