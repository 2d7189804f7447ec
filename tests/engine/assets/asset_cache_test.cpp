// The asset cache: one load per file while it is enabled and the file is unchanged, a load again
// for a changed, touched or freshly written file, nothing kept from a failed load or while
// disabled, and one shared immutable asset across threads.
#include "aar/assets/asset_cache.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/test_support.hpp"

namespace aar::test {
namespace {

namespace fs = std::filesystem;

// Sets the file's modification time `age_s` in the past, so that it has settled.
void settle(const fs::path& p, double age_s) {
  fs::last_write_time(p, fs::file_time_type::clock::now() -
                             std::chrono::duration_cast<fs::file_time_type::duration>(
                                 std::chrono::duration<double>(age_s)));
}

struct Counting {
  int calls = 0;
  std::shared_ptr<const std::string> operator()(const fs::path& p) {
    ++calls;
    return std::make_shared<const std::string>(read_file(p));
  }
};

std::shared_ptr<const std::string> get(AssetCache& cache, const fs::path& p, Counting& load,
                                       const std::string& options = "") {
  return cache.get<std::string>("text", p.string(), options, [&] { return load(p); });
}

TEST(AssetCache, ASettledFileIsReadOnceAndShared) {
  TempDir dir;
  write_file(dir / "a.txt", "alpha");
  settle(dir / "a.txt", 60);
  AssetCache cache;
  cache.set_enabled(true);
  Counting load;
  const auto first = get(cache, dir / "a.txt", load);
  const auto second = get(cache, dir / "a.txt", load);
  EXPECT_EQ(load.calls, 1);
  EXPECT_EQ(first.get(), second.get());
  EXPECT_EQ(*second, "alpha");
  EXPECT_EQ(cache.stats().at("text").loads, 1u);
  EXPECT_EQ(cache.stats().at("text").hits, 1u);
  EXPECT_EQ(cache.stats().at("text").entries, 1u);
  // Other options, or the same file by another path, are other entries.
  get(cache, dir / "a.txt", load, "other");
  get(cache, dir / "." / "a.txt", load);
  EXPECT_EQ(load.calls, 3);
}

TEST(AssetCache, AChangedOrTouchedFileIsReadAgain) {
  TempDir dir;
  const fs::path p = dir / "a.txt";
  write_file(p, "alpha");
  settle(p, 60);
  AssetCache cache;
  cache.set_enabled(true);
  Counting load;
  get(cache, p, load);
  write_file(p, "gamma");  // the same size
  settle(p, 50);
  EXPECT_EQ(*get(cache, p, load), "gamma");
  EXPECT_EQ(load.calls, 2);
  settle(p, 40);  // touched only
  get(cache, p, load);
  EXPECT_EQ(load.calls, 3);
  get(cache, p, load);
  EXPECT_EQ(load.calls, 3);
  // Replaced by another file (a new inode) with an old time.
  write_file(dir / "b.txt", "delta");
  fs::rename(dir / "b.txt", p);
  settle(p, 40);
  EXPECT_EQ(*get(cache, p, load), "delta");
  EXPECT_EQ(load.calls, 4);
  EXPECT_EQ(cache.stats().at("text").entries, 1u);
}

TEST(AssetCache, AFreshFileIsNotKept) {
  TempDir dir;
  write_file(dir / "a.txt", "alpha");  // modified just now
  AssetCache cache;
  cache.set_enabled(true);
  Counting load;
  get(cache, dir / "a.txt", load);
  get(cache, dir / "a.txt", load);
  EXPECT_EQ(load.calls, 2);
  EXPECT_EQ(cache.stats().at("text").entries, 0u);
}

TEST(AssetCache, AFailedLoadKeepsNothingAndADisabledCacheReadsEveryTime) {
  TempDir dir;
  write_file(dir / "a.txt", "alpha");
  settle(dir / "a.txt", 60);
  AssetCache cache;
  cache.set_enabled(true);
  int calls = 0;
  for (int i = 0; i < 2; ++i) {
    EXPECT_THROW(cache.get<std::string>("text", (dir / "a.txt").string(), "",
                                        [&]() -> std::shared_ptr<const std::string> {
                                          ++calls;
                                          throw std::runtime_error("bad");
                                        }),
                 std::runtime_error);
  }
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(cache.stats().at("text").loads, 2u);
  EXPECT_EQ(cache.stats().at("text").entries, 0u);

  // A file that cannot be seen goes to the loader every time (which says why, in a real loader).
  int missing = 0;
  for (int i = 0; i < 2; ++i) {
    cache.get<std::string>("text", (dir / "missing.txt").string(), "", [&] {
      ++missing;
      return std::make_shared<const std::string>("");
    });
  }
  EXPECT_EQ(missing, 2);

  cache.set_enabled(false);
  Counting off;
  get(cache, dir / "a.txt", off);
  get(cache, dir / "a.txt", off);
  EXPECT_EQ(off.calls, 2);
  EXPECT_EQ(cache.stats().at("text").entries, 0u);
}

TEST(AssetCache, ThreadsShareOneAsset) {
  TempDir dir;
  write_file(dir / "a.txt", "alpha");
  settle(dir / "a.txt", 60);
  AssetCache cache;
  cache.set_enabled(true);
  std::atomic<int> calls{0};
  auto load = [&]() {
    ++calls;
    return std::make_shared<const std::string>("alpha");
  };
  cache.get<std::string>("text", (dir / "a.txt").string(), "", load);
  std::vector<std::thread> threads;
  std::vector<const std::string*> seen(8, nullptr);
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 100; ++i) {
        seen[t] = cache.get<std::string>("text", (dir / "a.txt").string(), "", load).get();
      }
    });
  }
  for (auto& th : threads) {
    th.join();
  }
  EXPECT_EQ(calls.load(), 1);
  for (const std::string* s : seen) {
    EXPECT_EQ(s, seen[0]);
  }
  EXPECT_EQ(cache.stats().at("text").hits, 800u);
}

}  // namespace
}  // namespace aar::test
