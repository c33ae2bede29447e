#include "runtime_module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace landsim::orchestrator {

const RuntimeModule& runtime() {
  static const RuntimeModule* module = [] {
    const std::string path =
        (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "landsim-runtime.so").string();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error("cannot load the distributed runtime: " + std::string(dlerror()));
    using Entry = const RuntimeModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "landsim_runtime_module"));
    if (!entry) throw std::runtime_error("cannot load the distributed runtime: " + std::string(dlerror()));
    return entry();
  }();
  return *module;
}

}  // namespace landsim::orchestrator
