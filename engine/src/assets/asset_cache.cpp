#include "aar/assets/asset_cache.hpp"

#include <sys/stat.h>

#include <ctime>
#include <filesystem>
#include <optional>
#include <system_error>

namespace aar {
namespace {

long long nanoseconds(const timespec& t) {
  return static_cast<long long>(t.tv_sec) * 1000000000LL + static_cast<long long>(t.tv_nsec);
}

}  // namespace

AssetCache& AssetCache::process() {
  static AssetCache cache;
  return cache;
}

void AssetCache::set_enabled(bool enabled) {
  const std::lock_guard<std::mutex> lock(mutex_);
  enabled_ = enabled;
  if (!enabled_) {
    entries_.clear();
  }
}

bool AssetCache::enabled() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return enabled_;
}

std::map<std::string, AssetCacheStats> AssetCache::stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, AssetCacheStats> out = stats_;
  for (auto& [kind, s] : out) {
    s.entries = 0;
  }
  for (const auto& [key, entry] : entries_) {
    ++out[key.substr(0, key.find('\n'))].entries;
  }
  return out;
}

void AssetCache::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

std::shared_ptr<const void> AssetCache::get_any(
    const std::string& kind, const std::string& file, const std::string& options,
    const std::function<std::shared_ptr<const void>()>& load) {
  // The file's identity and whether it has settled; nothing when it cannot be seen (the loader
  // then says why, with its own message).
  auto identify = [&file]() -> std::optional<std::pair<Identity, bool>> {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) {
      return std::nullopt;
    }
    Identity id;
    id.device = static_cast<unsigned long long>(st.st_dev);
    id.inode = static_cast<unsigned long long>(st.st_ino);
    id.size = static_cast<unsigned long long>(st.st_size);
    id.mtime_ns = nanoseconds(st.st_mtim);
    id.ctime_ns = nanoseconds(st.st_ctim);
    timespec now{};
    clock_gettime(CLOCK_REALTIME, &now);
    const long long settle_ns = static_cast<long long>(kAssetSettleTime_s * 1e9);
    return std::make_pair(id, nanoseconds(now) - id.mtime_ns >= settle_ns);
  };

  std::string key;
  std::optional<std::pair<Identity, bool>> before;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (enabled_) {
      std::error_code ec;
      const std::filesystem::path canonical = std::filesystem::canonical(file, ec);
      before = ec ? std::nullopt : identify();
      if (before) {
        key = kind + '\n' + canonical.string() + '\n' + file + '\n' + options;
        const auto it = entries_.find(key);
        if (it != entries_.end() && it->second.identity == before->first) {
          ++stats_[kind].hits;
          return it->second.asset;
        }
      }
    }
    ++stats_[kind].loads;  // counted before the load, which may throw
  }
  std::shared_ptr<const void> asset = load();
  const std::optional<std::pair<Identity, bool>> after = before ? identify() : std::nullopt;
  const std::lock_guard<std::mutex> lock(mutex_);
  // Kept only if the file did not change while it was read, and has settled.
  if (enabled_ && before && after && before->first == after->first && after->second) {
    entries_[key] = Entry{after->first, asset};
  } else if (!key.empty()) {
    entries_.erase(key);
  }
  return asset;
}

}  // namespace aar
