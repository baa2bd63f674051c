#include "bench/builtins.hpp"

namespace ctrlbench {

Registries builtin_registries() {
  Registries r;
  register_builtin_controllers(r.controllers);
  register_builtin_plants(r.plants);
  register_builtin_references(r.references);
  return r;
}

}  // namespace ctrlbench
