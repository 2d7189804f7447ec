#include "aar/sim/plugin_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <system_error>

namespace aar {

std::string plugin_file_name(const std::string& name) {
  return "aar_plugin_" + name + ".so";
}

std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra) {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("BOOMSIM_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':')) {
      if (!item.empty()) dirs.emplace_back(item);
    }
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path());
  // The engine library's own folder: this function is in it.
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&plugin_file_name), &info) != 0 &&
      info.dli_fname != nullptr) {
    const std::filesystem::path lib = std::filesystem::weakly_canonical(info.dli_fname, ec);
    if (!ec && std::find(dirs.begin(), dirs.end(), lib.parent_path()) == dirs.end()) {
      dirs.push_back(lib.parent_path());
    }
  }
  for (const auto& d : extra) dirs.push_back(d);
  return dirs;
}

PluginLibrary PluginLibrary::load(const std::string& name,
                                  const std::vector<std::filesystem::path>& extra_dirs) {
  const std::string file = plugin_file_name(name);
  const auto dirs = plugin_search_path(extra_dirs);
  std::ostringstream tried;
  for (const auto& d : dirs) {
    const auto candidate = d / file;
    tried << "\n  " << candidate.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(candidate, ec)) continue;
    void* h = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (h == nullptr) {
      const char* why = dlerror();
      throw PluginError("plugin '" + name + "': cannot load " + candidate.string() + ": " +
                        (why ? why : "unknown dlopen error"));
    }
    const auto* entry = static_cast<const AarPluginEntryV1*>(dlsym(h, AAR_PLUGIN_ENTRY_SYMBOL));
    if (entry == nullptr) {
      throw PluginError("plugin '" + name + "': " + candidate.string() + " has no symbol " +
                        AAR_PLUGIN_ENTRY_SYMBOL + " (not a boomsim plugin)");
    }
    if (entry->abi_version != kAarPluginAbiVersion) {
      throw PluginError("plugin '" + name + "': " + candidate.string() + " was built for ABI " +
                        std::to_string(entry->abi_version) + ", this engine has ABI " +
                        std::to_string(kAarPluginAbiVersion) + "; rebuild it");
    }
    if (entry->name == nullptr || name != entry->name) {
      throw PluginError("plugin '" + name + "': " + candidate.string() + " calls itself '" +
                        (entry->name ? entry->name : "") + "'");
    }
    return PluginLibrary(name, candidate, entry);
  }
  throw PluginError(
      "plugin '" + name + "' not found: no file " + file +
      " in any of these directories (set BOOMSIM_PLUGIN_PATH to add one):" + tried.str());
}

std::unique_ptr<PluginModel> PluginLibrary::load_model(const PluginSetup& setup) const {
  return std::unique_ptr<PluginModel>(entry_->load(setup));
}

}  // namespace aar
