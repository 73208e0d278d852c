// its_pcap: the road-side unit's GeoNetworking frames as a pcap, and a pcap read back by the
// stack's own decoder, for the interoperability test against Wireshark's dissector (tshark,
// python/tests/test_tshark_interop.py) and for looking at a recording.
//
//   its_pcap rsu <net.xml> <out.pcap> [--seconds S] [--aglosa] [--pki DIR]
//       every signal of the net on its fixed-time program for S s (default 60) through
//       infra::RsuBroadcaster (10 Hz, MAPEM every 1 s): the frames into <out.pcap>, and per
//       frame one line "<frame number>\t<port>\t<JER of the message as sent>" on stdout
//   its_pcap avs <net.xml> <out.pcap> [--seconds S] [--avs N] [--pki DIR]
//       N AVs (default 3) driving the net's lanes for S s (default 20) through world::AvSender:
//       every 0.1 s each sends MAVEN's awareness message and its CAM, and every other AV its
//       platoon message; the frames into <out.pcap>, and per frame one line "<frame
//       number>\t<port>\t<JER of the message as sent>" on stdout
//   --pki DIR: each frame a GN secured packet signed as a run signs (sec::signFrame, TS 103 097)
//       with the tickets of the PKI in DIR (made there if missing, as a run makes its own:
//       "rsu", "av1".."avN"), and a fourth column {"psid", "generationTime", "signer"
//       (digest | certificate), "digest", and for a CAM "latitude", "longitude"}
//   its_pcap read <file.pcap>
//       per GeoNetworking frame "<frame number>\t<t [s]>\t<port>\t<JER>" as the stack decodes
//       it ("error: <what>" for one it cannot read; a secured packet's inner frame, not verified)
// Exit 0; 1 for a file it cannot read or write; 2 for a bad command line.
#include <algorithm>
#include <cmath>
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
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/pcap.hpp"
#include "coopdrive/v2x/uper.hpp"
#include "coopdrive/world/av_messages.hpp"
#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/pki.hpp"
#include "coopdrive/v2x/sec/secured.hpp"
#include "coopdrive/v2x/sec/secured_frames.hpp"

namespace {
using namespace coopdrive;
namespace its = v2x::its;
namespace gn = v2x::gn;

const char* kUsage =
    "usage: its_pcap rsu <net.xml> <out.pcap> [--seconds S] [--aglosa] [--pki DIR]\n"
    "       its_pcap avs <net.xml> <out.pcap> [--seconds S] [--avs N] [--pki DIR]\n"
    "       its_pcap read <file.pcap>";

std::string jer(std::uint16_t port, const std::vector<std::uint8_t>& payload) {
  switch (port) {
    case gn::port::kMapem: return v2x::uper::toJer(v2x::uper::decode<its::Mapem>(payload));
    case gn::port::kSpatem: return v2x::uper::toJer(v2x::uper::decode<its::Spatem>(payload));
    case gn::port::kMavenLam: return v2x::uper::toJer(v2x::uper::decode<its::Lam>(payload));
    case gn::port::kCam: return v2x::uper::toJer(v2x::uper::decode<its::Cam>(payload));
    case gn::port::kMavenAwareness: return v2x::uper::toJer(v2x::uper::decode<its::MavenAwareness>(payload));
    case gn::port::kMavenPlatoon: return v2x::uper::toJer(v2x::uper::decode<its::MavenPlatoon>(payload));
    default: return "error: port " + std::to_string(port) + " is not one this tool reads";
  }
}

namespace sec = v2x::sec;

/// The stations of a recording's PKI: the RSU and av1..avN.
std::unique_ptr<sec::Signer> signerOf(const std::string& pki, const std::string& name, int avs) {
  if (pki.empty()) return nullptr;
  sec::PkiSpec spec{{{"rsu", true}}, 48, 1800.0};
  for (int i = 0; i < avs; ++i) spec.stations.push_back({"av" + std::to_string(i + 1), false});
  sec::ensurePki(pki, spec);
  return std::make_unique<sec::Signer>(sec::signerOf(pki, name, {1.0, 1800.0}));
}

/// `f` signed by `signer` at t, and its fourth column (the header as sent).
std::vector<std::uint8_t> signedFrame(sec::Signer& signer, const std::vector<std::uint8_t>& f, double t, std::string* header) {
  std::vector<std::uint8_t> sent = sec::signFrame(signer, f, t);
  const auto d = v2x::oer::decode<sec::Ieee1609Dot2Data>(*gn::securedPart(sent.data(), sent.size()));
  const sec::SignedData& sd = std::get<1>(d.content.value);
  const sec::HeaderInfo& h = sd.tbsData.headerInfo;
  *header = "\t{\"psid\":" + std::to_string(h.psid.value) + ",\"generationTime\":" +
            std::to_string(h.generationTime->value) + ",\"signer\":\"" +
            (sd.signer.value.index() == 0 ? "digest" : "certificate") + "\",\"digest\":\"" + sec::toHex(signer.digest().bytes) + "\"";
  if (h.generationLocation)
    *header += ",\"latitude\":" + std::to_string(h.generationLocation->latitude.value) + ",\"longitude\":" +
               std::to_string(h.generationLocation->longitude.value);
  *header += "}";
  return sent;
}

int rsu(const std::string& net_file, const std::string& out, double seconds, bool aglosa, const std::string& pki) {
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
  std::unique_ptr<sec::Signer> signer = signerOf(pki, "rsu", 0);
  std::uint64_t n = 0;
  for (double t = 0.0; t < seconds - 1e-9; t += 0.1) {
    std::vector<std::vector<std::uint8_t>> frames;
    for (const infra::RsuSignal& s : layout.signals) {
      const auto [phase, next] = infra::fixedTimePhaseAt(net.signalPrograms().at(s.id), t);
      b.observe(s.id, t, phase, next, frames);
    }
    for (const auto& f : frames) {
      const gn::Frame g = gn::decode(f);
      std::string header;
      const std::vector<std::uint8_t> sent = signer ? signedFrame(*signer, f, t, &header) : f;
      w.write({t, sent, g.source.address.mid});
      std::cout << ++n << '\t' << g.destination_port << '\t' << jer(g.destination_port, g.payload) << header << '\n';
    }
  }
  return 0;
}

// N AVs, each on a lane of its own (the net's longest non-internal lanes), driving it end to end
// at its own speed and acceleration, turn signal on for a few seconds in turn.
int avs(const std::string& net_file, const std::string& out, double seconds, int count, const std::string& pki) {
  const map::HdMap net = map::HdMap::fromNetFile(net_file);
  std::vector<const map::Lane*> lanes;
  for (const auto& [id, lane] : net.lanes())
    if (!lane.internal && lane.shape.size() >= 2) lanes.push_back(&lane);
  std::sort(lanes.begin(), lanes.end(), [](const map::Lane* a, const map::Lane* b) {
    return a->length != b->length ? a->length > b->length : a->id < b->id;
  });
  if (lanes.size() < static_cast<std::size_t>(count))
    throw std::invalid_argument("the net has " + std::to_string(lanes.size()) + " lanes, fewer than --avs");
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) names.push_back("av" + std::to_string(i + 1));
  const world::StationNames stations(names, 2000, 1000);
  std::vector<std::unique_ptr<sec::Signer>> signers;
  for (const std::string& a : names) signers.push_back(signerOf(pki, a, count));
  const v2x::its::SpatClock clock{1800.0};
  const auto projection = map::netProjection(net_file, {44.4949, 11.3426});
  v2x::PcapWriter w(out, clock);
  std::uint64_t n = 0;
  for (double t = 0.0; t < seconds - 1e-9; t += 0.1) {
    for (int i = 0; i < count; ++i) {
      const map::Lane& lane = *lanes[static_cast<std::size_t>(i)];
      const world::AvSender sender(projection, clock, stations, stations.stationOf(names[static_cast<std::size_t>(i)]));
      const double speed = 5.0 + 2.5 * i + 0.3 * std::sin(t + i);  // [m/s]
      const double accel = 0.3 * std::cos(t + i);
      const double s = std::fmod(speed * t, std::max(1.0, lane.length - 0.5));
      // the point s along the lane's shape, and its direction
      Eigen::Vector2d p = lane.shape.front(), dir(1.0, 0.0);
      double left = s;
      for (std::size_t k = 1; k < lane.shape.size(); ++k) {
        const Eigen::Vector2d d = lane.shape[k] - lane.shape[k - 1];
        const double len = d.norm();
        if (len < 1e-9) continue;
        dir = d / len;
        if (left <= len) {
          p = lane.shape[k - 1] + left * dir;
          left = 0.0;
          break;
        }
        left -= len;
        p = lane.shape[k];
      }
      v2x::Cam c;
      c.timestamp = t;
      c.sender_id = names[static_cast<std::size_t>(i)];
      c.x = p.x();
      c.y = p.y();
      c.heading = std::atan2(dir.y(), dir.x());
      c.speed = speed;
      c.accel = accel;
      c.length = 4.5 + 0.1 * i;
      c.width = 1.8;
      c.route_ahead = {lane.edge};
      c.platoon_capable = true;
      c.platoon_desire = i % 2 == 0;
      const int phase = static_cast<int>(t / 3.0) % 3;
      c.lane_change = phase == 1 ? v2x::LaneChange::kLeft : phase == 2 ? v2x::LaneChange::kRight : v2x::LaneChange::kNone;
      std::vector<std::vector<std::uint8_t>> frames = sender.cam(c);
      if (i > 0) {
        v2x::PlatoonMessage q;
        q.timestamp = t;
        q.sender_id = c.sender_id;
        q.platoon_id = names[0];
        q.role = 2;
        q.position = static_cast<std::uint8_t>(i);
        q.predecessor = names[static_cast<std::size_t>(i - 1)];
        if (i + 1 < count) q.follower = names[static_cast<std::size_t>(i + 1)];
        q.x = c.x;
        q.y = c.y;
        q.speed = speed;
        q.accel = accel;
        q.time_gap = 1.5;
        for (int k = 0; k < 10; ++k) q.trajectory.push_back({t + 0.5 * k, speed + 0.1 * k});
        frames.push_back(sender.platoon(q));
      }
      for (const auto& f : frames) {
        const gn::Frame g = gn::decode(f);
        std::string header;
        sec::Signer* signer = signers[static_cast<std::size_t>(i)].get();
        const std::vector<std::uint8_t> sent = signer ? signedFrame(*signer, f, t, &header) : f;
        w.write({t, sent, g.source.address.mid});
        std::cout << ++n << '\t' << g.destination_port << '\t' << jer(g.destination_port, g.payload) << header << '\n';
      }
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
      // A secured packet: its inner frame, read as it is (this tool does not verify)
      const std::optional<std::vector<std::uint8_t>> inner = sec::unverifiedInner(f.data.data(), f.data.size());
      const gn::Frame g = gn::decode(inner ? *inner : f.data);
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
    if ((cmd == "rsu" || cmd == "avs") && argc >= 4) {
      double seconds = cmd == "rsu" ? 60.0 : 20.0;
      bool aglosa = false;
      std::string pki;
      int count = 3;
      for (int i = 4; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc) {
          seconds = std::atof(argv[++i]);
        } else if (a == "--aglosa" && cmd == "rsu") {
          aglosa = true;
        } else if (a == "--pki" && i + 1 < argc) {
          pki = argv[++i];
        } else if (a == "--avs" && cmd == "avs" && i + 1 < argc) {
          count = std::atoi(argv[++i]);
          if (count < 1 || count > 100) {
            std::cerr << "its_pcap: --avs must be in 1..100\n";
            return 2;
          }
        } else {
          std::cerr << "its_pcap: unknown argument '" << a << "'\n" << kUsage << '\n';
          return 2;
        }
      }
      if (!(seconds > 0.0)) {
        std::cerr << "its_pcap: --seconds must be > 0\n";
        return 2;
      }
      return cmd == "rsu" ? rsu(argv[2], argv[3], seconds, aglosa, pki) : avs(argv[2], argv[3], seconds, count, pki);
    }
    std::cerr << kUsage << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "its_pcap: " << e.what() << '\n';
    return 1;
  }
}
