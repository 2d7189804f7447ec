#pragma once
/// @file plugin_loader.hpp
/// Finds and loads run-time plugins (dlopen). Plugin `NAME` is the file `aar_plugin_NAME.so`,
/// searched in this order:
///   1. every directory of the environment variable BOOMSIM_PLUGIN_PATH (colon-separated),
///   2. the directory of the running executable (build/ holds boomsim and the plugins),
///   3. the directory of the engine library itself, libaar_engine.so, when it is another one (a
///      host that is not in build/, such as the Python interpreter running the boomsim module),
///   4. any extra directories the caller passes.
/// A plugin that cannot be found or loaded is an aar::PluginError naming the plugin and every
/// path tried.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aar/sim/plugin_api.hpp"

namespace aar {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The file name of plugin `name`: "aar_plugin_<name>.so".
std::string plugin_file_name(const std::string& name);
/// The directories searched, in order (see the file comment).
std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra = {});

/// A loaded plugin library. The library is opened with RTLD_NODELETE, so code it contributed
/// (std::function columns, vtables) stays mapped for the life of the process.
class PluginLibrary {
 public:
  /// Finds and opens plugin `name`; throws PluginError (listing every path tried) if no file is
  /// found, if dlopen fails (with dlerror's text), if the entry symbol is missing, or if the ABI
  /// version or the name differ.
  static PluginLibrary load(const std::string& name,
                            const std::vector<std::filesystem::path>& extra_dirs = {});

  const std::filesystem::path& path() const { return path_; }
  const std::string& name() const { return name_; }

  /// Loads the plugin's model from its section (throws aar::InputError on a bad one). Its
  /// instances come from PluginModel::instantiate.
  std::unique_ptr<PluginModel> load_model(const PluginSetup& setup) const;

 private:
  PluginLibrary(std::string name, std::filesystem::path path, const AarPluginEntryV1* entry)
      : name_(std::move(name)), path_(std::move(path)), entry_(entry) {}
  std::string name_;
  std::filesystem::path path_;
  const AarPluginEntryV1* entry_;
};

}  // namespace aar
