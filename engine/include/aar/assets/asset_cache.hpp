#pragma once
/// @file asset_cache.hpp
/// A cache of immutable assets read from files (the wake table, the glTF meshes), for a process
/// that runs many scenarios (the Python module, a Dask worker): each file is read and checked once
/// and shared, as a shared_ptr<const T>, by every run that uses it.
///
/// An entry is found by the asset's kind, the file's canonical path, the path as the caller gave it
/// (assets and their messages name it) and the loader's options (a mesh's reference and required
/// nodes). It holds the file's identity when it was read: device, inode, size, modification and
/// status-change times. A file whose identity differs is read again and replaces the entry. A file
/// whose modification time is less than kAssetSettleTime_s before it is read is read at every use
/// and not kept: file times are coarse (a clock tick), so two writes of the same size within one
/// tick could not be told apart. A load that throws keeps nothing: its error comes again at every
/// use.
///
/// Off by default (set_enabled): boomsim's commands read their files as they always do, and a
/// benchmark of the loaders measures the loaders. Thread-safe: lookups take a mutex; a load runs
/// outside it, so two threads that ask for the same new file at once may both read it.

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace aar {

/// A file modified less than this before it is read is not kept [s].
inline constexpr double kAssetSettleTime_s = 2.0;

/// What one kind of asset ("wake_table", "mesh") did in the cache.
struct AssetCacheStats {
  std::size_t loads = 0;    ///< files read (the cache on or off, kept or not, read or refused)
  std::size_t hits = 0;     ///< uses served from the cache without reading the file
  std::size_t entries = 0;  ///< entries held now
};

class AssetCache {
 public:
  /// The one cache of the process, which the wake table and mesh loaders use when it is enabled.
  static AssetCache& process();

  void set_enabled(bool enabled);
  bool enabled() const;

  /// The asset of kind `kind` in `file` read with `options`: the cached one if the cache is
  /// enabled and holds it for the file as it is now, otherwise `load()` (called without the lock
  /// held), kept when the cache is enabled and the file has settled.
  template <class T>
  std::shared_ptr<const T> get(const std::string& kind, const std::string& file,
                               const std::string& options,
                               const std::function<std::shared_ptr<const T>()>& load) {
    return std::static_pointer_cast<const T>(
        get_any(kind, file, options, [&load]() -> std::shared_ptr<const void> { return load(); }));
  }

  /// The statistics of every kind used so far, by kind.
  std::map<std::string, AssetCacheStats> stats() const;
  /// Drops every entry (the statistics' loads and hits stay).
  void clear();

 private:
  struct Identity {
    unsigned long long device = 0, inode = 0, size = 0;
    long long mtime_ns = 0, ctime_ns = 0;
    bool operator==(const Identity&) const = default;
  };
  struct Entry {
    Identity identity;
    std::shared_ptr<const void> asset;
  };
  std::shared_ptr<const void> get_any(const std::string& kind, const std::string& file,
                                      const std::string& options,
                                      const std::function<std::shared_ptr<const void>()>& load);

  mutable std::mutex mutex_;
  bool enabled_ = false;
  std::map<std::string, Entry> entries_;  // by kind, canonical path, given path and options
  std::map<std::string, AssetCacheStats> stats_;
};

}  // namespace aar
