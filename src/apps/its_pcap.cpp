// its_pcap: the road-side unit's GeoNetworking frames as a pcap, and a pcap read back by the
// stack's own decoder, for the interoperability test against Wireshark's dissector (tshark,
// python/tests/test_tshark_interop.py) and for looking at a recording.
//
//   its_pcap rsu <net.xml> <out.pcap> [--seconds S] [--aglosa]
//       every signal of the net on its fixed-time program for S s (default 60) through
//       infra::RsuBroadcaster (10 Hz, MAPEM every 1 s): the frames into <out.pcap>, and per
//       frame one line "<frame number>\t<port>\t<JER of the message as sent>" on stdout
//   its_pcap read <file.pcap>
//       per GeoNetworking frame "<frame number>\t<t [s]>\t<port>\t<JER>" as the stack decodes
//       it ("error: <what>" for one it cannot read)
// Exit 0; 1 for a file it cannot read or write; 2 for a bad command line.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "coopdrive/infra/rsu_broadcast.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/net_projection.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/pcap.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace {
using namespace coopdrive;
namespace its = v2x::its;
namespace gn = v2x::gn;

const char* kUsage =
    "usage: its_pcap rsu <net.xml> <out.pcap> [--seconds S] [--aglosa]\n"
    "       its_pcap read <file.pcap>";

std::string jer(std::uint16_t port, const std::vector<std::uint8_t>& payload) {
  switch (port) {
    case gn::port::kMapem: return v2x::uper::toJer(v2x::uper::decode<its::Mapem>(payload));
    case gn::port::kSpatem: return v2x::uper::toJer(v2x::uper::decode<its::Spatem>(payload));
    case gn::port::kMavenLam: return v2x::uper::toJer(v2x::uper::decode<its::Lam>(payload));
    default: return "error: port " + std::to_string(port) + " is not one this tool reads";
  }
}

int rsu(const std::string& net_file, const std::string& out, double seconds, bool aglosa) {
  const map::HdMap net = map::HdMap::fromNetFile(net_file);
  infra::RsuLayout layout;
  layout.broadcast_rate = 10.0;
  for (const auto& [id, prog] : net.signalPrograms()) layout.signals.push_back(infra::rsuSignal(net, id));
  std::optional<infra::AglosaParams> a;
  if (aglosa) {
    a.emplace();
    a->zone_bounds = {0.0, 50.0, 100.0, 150.0, 200.0, 250.0, 300.0};
    a->min_speed = 3.0;
    a->horizon = 180.0;
    a->arrival_delay = 1.5;
    a->validate();
  }
  infra::RsuBroadcastParams bp;
  bp.clock.utc_second_of_hour_at_zero = 1800.0;  // TimeMarks away from 0
  // The net's own projection, else a tangent plane (config/v2x.yaml's default origin).
  infra::RsuBroadcaster b(net, layout, a, map::netProjection(net_file, {44.4949, 11.3426}), bp);
  v2x::PcapWriter w(out, bp.clock);
  std::uint64_t n = 0;
  for (double t = 0.0; t < seconds - 1e-9; t += 0.1) {
    std::vector<std::vector<std::uint8_t>> frames;
    for (const infra::RsuSignal& s : layout.signals) {
      const auto [phase, next] = infra::fixedTimePhaseAt(net.signalPrograms().at(s.id), t);
      b.observe(s.id, t, phase, next, frames);
    }
    for (const auto& f : frames) {
      const gn::Frame g = gn::decode(f);
      w.write({t, f, g.source.address.mid});
      std::cout << ++n << '\t' << g.destination_port << '\t' << jer(g.destination_port, g.payload) << '\n';
    }
  }
  return 0;
}

int read(const std::string& file) {
  const v2x::PcapContents c = v2x::readPcap(file, {});
  std::uint64_t n = 0;
  for (const v2x::CapturedFrame& f : c.frames) {
    std::cout << ++n << '\t' << f.t << '\t';
    try {
      const gn::Frame g = gn::decode(f.data);
      std::cout << g.destination_port << '\t' << jer(g.destination_port, g.payload) << '\n';
    } catch (const std::exception& e) {
      std::cout << "-\terror: " << e.what() << '\n';
    }
  }
  if (c.skipped > 0) std::cerr << "its_pcap: " << c.skipped << " frames that are not GeoNetworking skipped\n";
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kUsage << '\n';
    return 0;
  }
  try {
    const std::string cmd = argc >= 2 ? argv[1] : "";
    if (cmd == "read" && argc == 3) return read(argv[2]);
    if (cmd == "rsu" && argc >= 4) {
      double seconds = 60.0;
      bool aglosa = false;
      for (int i = 4; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc) {
          seconds = std::atof(argv[++i]);
        } else if (a == "--aglosa") {
          aglosa = true;
        } else {
          std::cerr << "its_pcap: unknown argument '" << a << "'\n" << kUsage << '\n';
          return 2;
        }
      }
      if (!(seconds > 0.0)) {
        std::cerr << "its_pcap: --seconds must be > 0\n";
        return 2;
      }
      return rsu(argv[2], argv[3], seconds, aglosa);
    }
    std::cerr << kUsage << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "its_pcap: " << e.what() << '\n';
    return 1;
  }
}
