// its_bench: encode and decode time of the ETSI ITS UPER codec (include/coopdrive/v2x/uper.hpp)
// per message type, with Google Benchmark, on the same frames the pycrate side of
// coopdrive_tools.bench.its times (coopdrive bench its runs both side by side).
//
//   its_bench --frames FILE [benchmark flags]   FILE: "<type>\t<UPER hex>" lines (its_codec random)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace uper = coopdrive::v2x::uper;
namespace its = coopdrive::v2x::its;

namespace {
std::map<std::string, std::vector<std::vector<std::uint8_t>>> g_frames;

std::vector<std::uint8_t> unhex(const std::string& h) {
  std::vector<std::uint8_t> b;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) b.push_back(static_cast<std::uint8_t>(std::stoi(h.substr(i, 2), nullptr, 16)));
  return b;
}

/// One iteration: every frame of the type once (the time per message is the counter).
template <class T>
void decodeAll(benchmark::State& state, const std::string& type) {
  const auto& frames = g_frames[type];
  for (auto _ : state) {
    for (const auto& f : frames) benchmark::DoNotOptimize(uper::decode<T>(f));
  }
  state.counters["messages"] = static_cast<double>(frames.size());
}

template <class T>
void encodeAll(benchmark::State& state, const std::string& type) {
  std::vector<T> values;
  for (const auto& f : g_frames[type]) values.push_back(uper::decode<T>(f));
  for (auto _ : state) {
    for (const T& v : values) benchmark::DoNotOptimize(uper::encode(v));
  }
  state.counters["messages"] = static_cast<double>(values.size());
}
}  // namespace

int main(int argc, char** argv) {
  std::string file;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      file = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (file.empty()) {
    std::cerr << "usage: its_bench --frames FILE [benchmark flags]\n";
    return 2;
  }
  std::ifstream in(file);
  if (!in) {
    std::cerr << "its_bench: cannot read " << file << "\n";
    return 1;
  }
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos) g_frames[line.substr(0, tab)].push_back(unhex(line.substr(tab + 1)));
  }
  if (g_frames.count("cam")) {
    benchmark::RegisterBenchmark("decode/cam", [](benchmark::State& s) { decodeAll<its::Cam>(s, "cam"); });
    benchmark::RegisterBenchmark("encode/cam", [](benchmark::State& s) { encodeAll<its::Cam>(s, "cam"); });
  }
  if (g_frames.count("spatem")) {
    benchmark::RegisterBenchmark("decode/spatem", [](benchmark::State& s) { decodeAll<its::Spatem>(s, "spatem"); });
    benchmark::RegisterBenchmark("encode/spatem", [](benchmark::State& s) { encodeAll<its::Spatem>(s, "spatem"); });
  }
  if (g_frames.count("mapem")) {
    benchmark::RegisterBenchmark("decode/mapem", [](benchmark::State& s) { decodeAll<its::Mapem>(s, "mapem"); });
    benchmark::RegisterBenchmark("encode/mapem", [](benchmark::State& s) { encodeAll<its::Mapem>(s, "mapem"); });
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
