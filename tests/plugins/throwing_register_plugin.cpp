// A plugin whose registration throws what is not a std::exception.
#include "framework/plugin.hpp"

CTRLBENCH_PLUGIN(registrar) {
  (void)registrar;
  throw 7;
}
