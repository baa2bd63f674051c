#include "framework/build_optimization.hpp"

namespace ctrlbench {

bool library_built_optimized() noexcept {
#ifdef __OPTIMIZE__
  return true;
#else
  return false;
#endif
}

}  // namespace ctrlbench
