// A plugin built against a future SDK: its ABI version is not this ctrlbench's.
namespace ctrlbench {
class Registrar;
}
extern "C" __attribute__((visibility("default"))) int ctrlbench_plugin_abi_version() { return 999; }
extern "C" __attribute__((visibility("default"))) void ctrlbench_plugin_register(ctrlbench::Registrar&) {}
