// pcap recordings of GeoNetworking frames (v2x/pcap.hpp): what is written reads back frame for
// frame (time to the microsecond, the sender's MAC, the GN frame); a file that is not a pcap,
// a truncated one and one of another link type are refused naming the file; frames that are
// not GeoNetworking are skipped and counted.
#include <gtest/gtest.h>

// STL
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/pcap.hpp"

using namespace coopdrive::v2x;
namespace fs = std::filesystem;

namespace {
std::string tmp(const std::string& name) {
  return (fs::temp_directory_path() / ("coopdrive_pcap_" + std::to_string(::getpid()) + "_" + name)).string();
}
std::vector<std::uint8_t> gnFrame(std::uint64_t mid, std::size_t payload) {
  gn::Frame f;
  f.source.address.mid = mid;
  f.destination_port = gn::port::kSpatem;
  f.payload.assign(payload, 0x5A);
  return gn::encode(f);
}
std::string expectRefused(const std::string& path) {
  try {
    readPcap(path, {});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was read";
  return "";
}
}  // namespace

TEST(Pcap, WhatIsWrittenReadsBackFrameForFrame) {
  const std::string path = tmp("round.pcap");
  const its::SpatClock clock{1234.5};
  std::vector<CapturedFrame> sent;
  {
    PcapWriter w(path, clock);
    std::mt19937 rng(3);
    for (int i = 0; i < 200; ++i) {
      CapturedFrame f{0.1 * i + 1e-6 * (rng() % 1000), gnFrame(rng() & 0xFFFFFFFFFFFFull, rng() % 400), 0};
      f.source_mac = gn::decode(f.data).source.address.mid;
      w.write(f);
      sent.push_back(f);
    }
    EXPECT_EQ(w.written(), 200u);
  }
  const PcapContents got = readPcap(path, clock);
  ASSERT_EQ(got.frames.size(), sent.size());
  EXPECT_EQ(got.skipped, 0u);
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_NEAR(got.frames[i].t, sent[i].t, 1.5e-6);
    EXPECT_EQ(got.frames[i].data, sent[i].data);
    EXPECT_EQ(got.frames[i].source_mac, sent[i].source_mac);
  }
  fs::remove(path);
}

TEST(Pcap, BrokenFilesAreRefusedNamingThem) {
  const std::string missing = tmp("missing.pcap");
  EXPECT_NE(expectRefused(missing).find(missing), std::string::npos);

  const std::string text = tmp("text.pcap");
  std::ofstream(text) << "not a capture at all\n";
  EXPECT_NE(expectRefused(text).find(text), std::string::npos);

  const std::string cut = tmp("cut.pcap");
  {
    PcapWriter w(cut, {});
    for (int i = 0; i < 10; ++i) w.write({0.1 * i, gnFrame(7, 100), 7});
  }
  fs::resize_file(cut, fs::file_size(cut) - 50);  // the last frame cut in half
  EXPECT_NE(expectRefused(cut).find(cut), std::string::npos);

  // A capture of another link type (raw IP, 101): not GeoNetworking over Ethernet.
  const std::string raw = tmp("raw.pcap");
  {
    std::ofstream f(raw, std::ios::binary);
    const std::uint32_t h[6] = {0xa1b2c3d4u, 0x00040002u, 0, 0, 65535, 101};
    f.write(reinterpret_cast<const char*>(h), sizeof h);
  }
  EXPECT_NE(expectRefused(raw).find("not Ethernet"), std::string::npos);
  for (const auto& p : {text, cut, raw}) fs::remove(p);
}

TEST(Pcap, FramesThatAreNotGeoNetworkingAreSkippedAndCounted) {
  const std::string path = tmp("mixed.pcap");
  {
    std::ofstream f(path, std::ios::binary);
    const std::uint32_t h[6] = {0xa1b2c3d4u, 0x00040002u, 0, 0, 65535, 1};
    f.write(reinterpret_cast<const char*>(h), sizeof h);
    auto frame = [&](std::uint16_t ethertype, std::vector<std::uint8_t> body) {
      std::vector<std::uint8_t> b(12, 0xFF);
      b.push_back(static_cast<std::uint8_t>(ethertype >> 8));
      b.push_back(static_cast<std::uint8_t>(ethertype & 0xFF));
      b.insert(b.end(), body.begin(), body.end());
      const std::uint32_t r[4] = {static_cast<std::uint32_t>(kPcapEpoch + 10), 0, static_cast<std::uint32_t>(b.size()),
                                  static_cast<std::uint32_t>(b.size())};
      f.write(reinterpret_cast<const char*>(r), sizeof r);
      f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    };
    frame(0x0800, std::vector<std::uint8_t>(40, 0x45));  // IPv4
    frame(kEtherTypeGeoNetworking, gnFrame(9, 20));
  }
  const PcapContents got = readPcap(path, {});
  EXPECT_EQ(got.skipped, 1u);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_DOUBLE_EQ(got.frames[0].t, 10.0);
  EXPECT_EQ(got.frames[0].data, gnFrame(9, 20));
  fs::remove(path);
}
