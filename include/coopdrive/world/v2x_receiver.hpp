#pragma once
// The AV's side of the road-side unit's messages (issue 20, D3.3 3.2.2): GeoNetworking frames
// with BTP-B in, the advice the world model reads out, in the AV's own HD map lanes.
//  - MAPEM (port 2003): each IntersectionGeometry is matched to the HD map by geometry
//    (world::matchMapem), once per content: the same octets again are not matched again. A
//    geometry of which no lane matches is reported (problems()) and not used.
//  - SPATEM (port 2004): for an intersection whose MAPEM matched, each matched ingress lane gets
//    one v2x::GlosaAdvice per connection of the MAPEM to a matched egress lane, with the
//    timing and AGLOSA zones of the connection's signal group; the intersection id is the AV
//    map's traffic light of that lane, its stop line the AV map's lane end. A SPATEM of an
//    intersection without a MAPEM yet is counted (no_mapem) and not used.
//  - MAVEN LAM (port 2190, its/lam.hpp): ingress and target lane through the same match.
//  - The other AVs' (world/av_messages.hpp): a CAM (port 2001) gives a v2x::Cam, completed by
//    the sender's MAVEN awareness message (port 2191; platoon flags, route ahead): the one with
//    the CAM's generation time, else the newest not after it, if at most kAwarenessMaxAge older
//    (else it is not platoon capable, no route; the last kAwarenessKept of each station are
//    kept, so a reordered pair still joins); a MAVEN platoon message (port 2192) gives a
//    v2x::PlatoonMessage. Both name stations by params.stations. The run's own stations are
//    always remembered; of the others at most kMaxForeignStations (the stalest forgotten).
// Stamps: the message's MinuteOfTheYear + DSecond (its::SpatClock); TimeMarks are read nearest
// the receiver's clock. ROS-free; one per AV (not thread-safe).

// STL
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/map/geo.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/its/spat_timing.hpp"
#include "coopdrive/v2x/messages.hpp"
#include "coopdrive/world/av_messages.hpp"
#include "coopdrive/world/mapem_match.hpp"

namespace coopdrive {
namespace world {

/// What became of a frame.
enum class RxVerdict : std::uint8_t {
  kAccepted = 0,   ///< decoded (a MAPEM: matched or reported; a SPATEM / LAM: its advice out)
  kGnMalformed,    ///< not a GN + BTP-B frame this stack reads (gn::DecodeError)
  kUperMalformed,  ///< the payload does not decode as its port's message (uper::DecodeError)
  kUnknownPort,    ///< a BTP port this receiver does not read
  kWrongMessage,   ///< the ITS PDU header's messageID is not its port's
  kFutureStamp,    ///< stamped later than the receiver's clock + its skew
  kNoMapem,        ///< SPaT / LAM of an intersection with no matched MAPEM (yet)
  kUnusable,       ///< a CAM / platoon message without a finite position, speed or heading, or a CAM
                   ///< not a vehicle's
  kBeforeStart,    ///< stamped before simulation time 0: not of this run
  kCount
};
const char* toString(RxVerdict v);

struct RxAdvice {
  std::vector<v2x::GlosaAdvice> glosa;
  std::vector<v2x::LaneAdvice> lam;
  std::vector<v2x::Cam> cam;
  std::vector<v2x::PlatoonMessage> platoon;
};

struct V2xReceiverParams {
  MapemMatchParams match;
  v2x::its::SpatClock clock;
  StationNames stations;  ///< the run's AVs (their station ids)
};

/// [s] A CAM takes the platoon flags and route of its sender's awareness message at most this
/// much older (both go out together; a lost one leaves the one before, at most a CAM interval).
constexpr double kAwarenessMaxAge = 2.0;
constexpr std::size_t kAwarenessKept = 8;          ///< awareness messages kept per station
constexpr std::size_t kMaxForeignStations = 256;   ///< stations not of the run remembered

class V2xReceiver {
 public:
  V2xReceiver(std::shared_ptr<const map::HdMap> net, std::shared_ptr<const map::Projection> projection,
              const V2xReceiverParams& params);

  /// One GN frame, received at `now` [s] simulation time; its advice appended to `out`.
  /// Never throws on input.
  RxVerdict receive(const std::uint8_t* data, std::size_t size, double now, double max_future_skew, RxAdvice* out);

  std::uint64_t count(RxVerdict v) const { return counts_[static_cast<std::size_t>(v)]; }
  /// Intersections (region, id) whose MAPEM matched, and the MAPEM lanes matched in all.
  std::size_t intersectionsMatched() const;
  std::size_t lanesMatched() const;
  /// What the matches reported (first 64), e.g. "intersection 0/3: lane 7: matches nothing ...".
  const std::vector<std::string>& problems() const { return problems_; }
  /// MAPEM intersections not kept because 256 others already are (a flood of ids).
  std::uint64_t ignoredIntersections() const { return ignored_; }
  /// The match of intersection (region, id), or null.
  const MapemMatch* match(int region, int id) const;

 private:
  struct Known {
    /// One connection of the MAPEM in the AV's lanes, with its signal group.
    struct Link {
      std::string ingress, egress, tl;  ///< the AV map's lanes and traffic light
      int signal_group = 0;
      Eigen::Vector2d stop_line{0.0, 0.0};  ///< [m] the AV map's end of the ingress lane
    };
    std::vector<std::uint8_t> octets;   ///< the geometry's UPER octets: the same again is not re-matched
    MapemMatch match;
    bool usable = false;
    std::vector<Link> connections;      ///< what a SPATEM of it gives, in the MAPEM's lane order
    std::map<int, std::pair<std::string, std::string>> signal_of_lane;  ///< MAPEM ingress lane -> (AV lane, its light)
  };
  using Key = std::pair<int, int>;
  void prepare(const v2x::its::IntersectionGeometry& g, Known& k) const;
  bool usable(const Key& key) const;
  void onMapem(const v2x::its::Mapem& m);
  void onSpatem(const v2x::its::Spatem& m, double now, RxAdvice* out);
  RxVerdict onLam(const v2x::its::Lam& m, double stamp, RxAdvice* out);
  RxVerdict onCam(const v2x::its::Cam& m, double latest, RxAdvice* out);
  RxVerdict onAwareness(const v2x::its::MavenAwareness& m, double latest);
  RxVerdict onPlatoon(const v2x::its::MavenPlatoon& m, double latest, RxAdvice* out);
  /// The AV map's traffic light for lane `from` (towards `to` if given), or "".
  std::string signalOf(const std::string& from, const std::string& to) const;
  RxVerdict counted(RxVerdict v) {
    counts_[static_cast<std::size_t>(v)]++;
    return v;
  }

  std::shared_ptr<const map::HdMap> net_;
  std::shared_ptr<const map::Projection> projection_;
  V2xReceiverParams params_;
  std::map<Key, Known> known_;
  struct Awareness {
    double stamp = 0.0;
    bool capable = false, desire = false;
    std::vector<std::string> route_ahead;
  };
  /// By station: its last kAwarenessKept awareness messages, by stamp.
  std::map<std::uint64_t, std::vector<Awareness>> awareness_;
  std::vector<std::string> problems_;
  std::uint64_t ignored_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(RxVerdict::kCount)> counts_{};
};

}  // namespace world
}  // namespace coopdrive
