// map_load: what loading the HD map costs, parsed vs from the map cache
// (HdMap::load, docs/scenarios.md "The map cache").
//
//   map_load [--reps N] [--cache-dir DIR] NET.net.xml...
//
// Per net, N times each (interleaved, so load drifts hit every variant alike):
//   parse        HdMap::fromNetFile
//   parse+write  HdMap::loadThroughCacheDir on an empty folder (first starter of a run)
//   cache read   HdMap::loadThroughCacheDir with the file there (every other node)
//   process hit  HdMap::load again in the same process
// and prints median, p99 and max [ms], plus the cache file's size. Every
// cache-read map is checked against the parse (lane and connection counts and
// the shapes' points): the bench exits 1 if one differs.
// DIR (default: a fresh folder under the system temp dir) is emptied per rep.

// STL
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

// POSIX
#include <unistd.h>

#include "coopdrive/map/hd_map.hpp"

namespace {

using coopdrive::map::HdMap;
using coopdrive::map::MapLoadInfo;
namespace fs = std::filesystem;

double millisecondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// Nearest-rank quantile of sorted samples.
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(k, v.size() - 1)];
}

bool samePoints(const HdMap& a, const HdMap& b) {
  if (a.lanes().size() != b.lanes().size() || a.connections().size() != b.connections().size() ||
      a.edges().size() != b.edges().size() || a.junctions().size() != b.junctions().size())
    return false;
  for (const auto& [id, l] : a.lanes()) {
    if (!b.hasLane(id)) return false;
    const auto& s = b.lane(id).shape;
    if (s.size() != l.shape.size()) return false;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s[k] != l.shape[k]) return false;
  }
  return true;
}

void row(const char* what, const std::vector<double>& t) {
  std::printf("  %-12s median %7.3f  p99 %7.3f  max %7.3f ms\n", what, quantile(t, 0.5), quantile(t, 0.99),
              *std::max_element(t.begin(), t.end()));
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 20;
  fs::path dir = fs::temp_directory_path() / ("map_load_bench." + std::to_string(::getpid()));
  std::vector<std::string> nets;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--reps" && a + 1 < argc) {
      reps = std::atoi(argv[++a]);
    } else if (arg == "--cache-dir" && a + 1 < argc) {
      dir = argv[++a];
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "usage: map_load [--reps N] [--cache-dir DIR] NET.net.xml...\n");
      return 2;
    } else {
      nets.push_back(arg);
    }
  }
  if (nets.empty() || reps < 1) {
    std::fprintf(stderr, "usage: map_load [--reps N >= 1] [--cache-dir DIR] NET.net.xml...\n");
    return 2;
  }
  bool ok = true;
  try {
    for (const std::string& net : nets) {
      std::vector<double> parse, first, cached, process;
      const HdMap reference = HdMap::fromNetFile(net);
      std::uintmax_t cache_bytes = 0;
      for (int r = 0; r < reps; ++r) {
        fs::remove_all(dir);
        parse.push_back(millisecondsOf([&] { (void)HdMap::fromNetFile(net); }));
        MapLoadInfo info;
        first.push_back(millisecondsOf([&] { (void)HdMap::loadThroughCacheDir(net, dir.string(), &info); }));
        if (info.source != MapLoadInfo::Source::kParsed || !info.warning.empty()) {
          std::fprintf(stderr, "%s: the first load did not parse and write (%s)\n", net.c_str(), info.warning.c_str());
          ok = false;
        }
        cache_bytes = fs::file_size(info.cache_file);
        HdMap from_cache;
        cached.push_back(millisecondsOf([&] { from_cache = HdMap::loadThroughCacheDir(net, dir.string(), &info); }));
        if (info.source != MapLoadInfo::Source::kCacheFile || !samePoints(reference, from_cache)) {
          std::fprintf(stderr, "%s: the cache read did not give the parsed map\n", net.c_str());
          ok = false;
        }
        HdMap::clearProcessCache();
        (void)HdMap::load(net, "");
        process.push_back(millisecondsOf([&] { (void)HdMap::load(net, ""); }));
      }
      std::printf("%s (%ju bytes; cache file %ju bytes; %zu lanes, %zu connections; %d reps)\n", net.c_str(),
                  fs::file_size(net), cache_bytes, reference.lanes().size(), reference.connections().size(), reps);
      row("parse", parse);
      row("parse+write", first);
      row("cache read", cached);
      row("process hit", process);
      std::printf("  cache read / parse (medians): %.2f\n", quantile(cached, 0.5) / quantile(parse, 0.5));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "map_load: %s\n", e.what());
    ok = false;
  }
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  return ok ? 0 : 1;
}
