#include "coopdrive/world/v2x_receiver.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <utility>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace world {

namespace its = v2x::its;
namespace gn = v2x::gn;

namespace {
constexpr std::size_t kMaxProblems = 64;
constexpr std::size_t kMaxIntersections = 256;  // intersections remembered (a city's RSUs in range: tens)
/// A message's stamp (MinuteOfTheYear + DSecond), else the reception time `now`.
double stampOf(const std::optional<its::MinuteOfTheYear>& moy, const std::optional<its::Int<0, 65535>>& ms, double now,
               const its::SpatClock& clock) {
  if (moy && ms)
    if (const auto t = its::fromItsStamp(static_cast<int>(moy->value), static_cast<int>(ms->value), clock)) return *t;
  return now;
}
std::string name(const std::pair<int, int>& k) { return std::to_string(k.first) + "/" + std::to_string(k.second); }
}  // namespace

const char* toString(RxVerdict v) {
  switch (v) {
    case RxVerdict::kAccepted: return "accepted";
    case RxVerdict::kGnMalformed: return "gn_malformed";
    case RxVerdict::kUperMalformed: return "uper_malformed";
    case RxVerdict::kUnknownPort: return "unknown_port";
    case RxVerdict::kWrongMessage: return "wrong_message";
    case RxVerdict::kFutureStamp: return "future_stamp";
    case RxVerdict::kNoMapem: return "no_mapem";
    case RxVerdict::kUnusable: return "unusable";
    case RxVerdict::kBeforeStart: return "before_start";
    case RxVerdict::kCount: break;
  }
  return "?";
}

V2xReceiver::V2xReceiver(std::shared_ptr<const map::HdMap> net, std::shared_ptr<const map::Projection> projection,
                         const V2xReceiverParams& params)
    : net_(std::move(net)), projection_(std::move(projection)), params_(params) {
  if (!net_ || !projection_) throw std::invalid_argument("[V2xReceiver] needs a map and a projection");
}

std::size_t V2xReceiver::intersectionsMatched() const {
  return static_cast<std::size_t>(std::count_if(known_.begin(), known_.end(), [](const auto& k) { return k.second.usable; }));
}
std::size_t V2xReceiver::lanesMatched() const {
  std::size_t n = 0;
  for (const auto& [k, v] : known_)
    if (v.usable) n += v.match.lanes.size();
  return n;
}
bool V2xReceiver::usable(const Key& key) const {
  const auto it = known_.find(key);
  return it != known_.end() && it->second.usable;
}
const MapemMatch* V2xReceiver::match(int region, int id) const {
  const auto it = known_.find({region, id});
  return it == known_.end() || !it->second.usable ? nullptr : &it->second.match;
}

RxVerdict V2xReceiver::receive(const std::uint8_t* data, std::size_t size, double now, double max_future_skew,
                               RxAdvice* out) {
  gn::Frame f;
  try {
    f = gn::decode(data, size);
  } catch (const gn::DecodeError&) {
    return counted(RxVerdict::kGnMalformed);
  }
  const auto future = [&](double stamp) { return std::isfinite(now) && stamp > now + max_future_skew; };
  try {
    switch (f.destination_port) {
      case gn::port::kMapem: {
        const auto m = v2x::uper::decode<its::Mapem>(f.payload);
        if (m.header.messageID != its::ItsPduHeader::kMapem) return counted(RxVerdict::kWrongMessage);
        onMapem(m);
        return counted(RxVerdict::kAccepted);
      }
      case gn::port::kSpatem: {
        const auto m = v2x::uper::decode<its::Spatem>(f.payload);
        if (m.header.messageID != its::ItsPduHeader::kSpatem) return counted(RxVerdict::kWrongMessage);
        // One stamp per intersection state; the SPATEM's is the first's.
        bool any = false, no_mapem = false;
        for (const its::IntersectionState& is : m.spat.intersections.items) {
          const double stamp = stampOf(is.moy, is.timeStamp, now, params_.clock);
          if (future(stamp)) return counted(RxVerdict::kFutureStamp);
          if (stamp < 0.0) return counted(RxVerdict::kBeforeStart);
          if (!usable(its::intersectionKey(is.id))) {
            no_mapem = true;
            continue;
          }
          any = true;
        }
        if (!any && no_mapem) return counted(RxVerdict::kNoMapem);
        onSpatem(m, now, out);
        return counted(RxVerdict::kAccepted);
      }
      case gn::port::kMavenLam: {
        const auto m = v2x::uper::decode<its::Lam>(f.payload);
        if (m.header.messageID != its::Lam::kMessageId) return counted(RxVerdict::kWrongMessage);
        const double stamp = stampOf(m.moy, m.timeStamp, now, params_.clock);
        if (future(stamp)) return counted(RxVerdict::kFutureStamp);
        if (stamp < 0.0) return counted(RxVerdict::kBeforeStart);
        return counted(onLam(m, stamp, out));
      }
      case gn::port::kCam: {
        const auto m = v2x::uper::decode<its::Cam>(f.payload);
        if (m.header.messageID != its::ItsPduHeader::kCam) return counted(RxVerdict::kWrongMessage);
        return counted(onCam(m, now + max_future_skew, out));
      }
      case gn::port::kMavenAwareness: {
        const auto m = v2x::uper::decode<its::MavenAwareness>(f.payload);
        if (m.header.messageID != its::MavenAwareness::kMessageId) return counted(RxVerdict::kWrongMessage);
        return counted(onAwareness(m, now + max_future_skew));
      }
      case gn::port::kMavenPlatoon: {
        const auto m = v2x::uper::decode<its::MavenPlatoon>(f.payload);
        if (m.header.messageID != its::MavenPlatoon::kMessageId) return counted(RxVerdict::kWrongMessage);
        return counted(onPlatoon(m, now + max_future_skew, out));
      }
      default:
        return counted(RxVerdict::kUnknownPort);
    }
  } catch (const v2x::uper::DecodeError&) {
    return counted(RxVerdict::kUperMalformed);
  }
}

void V2xReceiver::onMapem(const its::Mapem& m) {
  if (!m.map.intersections) return;
  for (const its::IntersectionGeometry& g : m.map.intersections->items) {
    const Key key = its::intersectionKey(g.id);
    if (!known_.count(key) && known_.size() >= kMaxIntersections) {  // a flood of ids: not kept, not matched
      ignored_++;
      continue;
    }
    std::vector<std::uint8_t> octets = v2x::uper::encode(g);
    Known& k = known_[key];
    if (k.octets == octets) continue;  // the same again: matched already
    auto report = [&](const std::string& p) {
      if (problems_.size() < kMaxProblems) problems_.push_back("intersection " + name(key) + ": " + p);
    };
    k.octets = std::move(octets);
    k.connections.clear();
    k.signal_of_lane.clear();
    try {
      k.match = matchMapem(g, *net_, *projection_, params_.match);
    } catch (const std::exception& e) {  // a geometry the matching cannot place: reported, never thrown
      k.match = MapemMatch();
      k.match.problems.push_back(std::string("cannot be matched: ") + e.what());
    }
    k.usable = !k.match.lanes.empty();
    if (k.usable) prepare(g, k);
    for (const std::string& p : k.match.problems) report(p);
    if (!k.usable) report("no lane matched: the MAPEM is not used");
  }
}

std::string V2xReceiver::signalOf(const std::string& from, const std::string& to) const {
  if (!net_->hasLane(from)) return {};
  std::string any;
  for (const map::Connection* c : net_->connectionsFrom(from)) {
    if (c->tl.empty()) continue;
    if (!to.empty() && net_->hasEdge(c->to_edge) &&
        net_->edge(c->to_edge).lanes.at(static_cast<std::size_t>(c->to_lane)) == to)
      return c->tl;
    if (any.empty()) any = c->tl;
  }
  return any;
}

// Once per matched MAPEM: what each SPaT and LAM of it gives in the AV's lanes (the map's
// connections looked up here, not on every SPATEM).
void V2xReceiver::prepare(const its::IntersectionGeometry& g, Known& k) const {
  for (const LaneMatch& lm : k.match.lanes) {
    if (!lm.ingress) continue;
    const std::string tl = signalOf(lm.lane, "");
    if (!tl.empty()) k.signal_of_lane[lm.mapem_lane] = {lm.lane, tl};
    const its::GenericLane* lane = nullptr;
    for (const its::GenericLane& gl : g.laneSet.items)
      if (static_cast<int>(gl.laneID) == lm.mapem_lane) lane = &gl;
    if (lane == nullptr || !lane->connectsTo) continue;
    for (const its::Connection& c : lane->connectsTo->items) {
      if (!c.signalGroup) continue;
      const std::string egress = k.match.laneOf(static_cast<int>(c.connectingLane.lane));
      if (egress.empty()) continue;  // a connection to a lane not matched: whose route it is, is unknown
      const std::string link_tl = signalOf(lm.lane, egress);
      if (link_tl.empty()) continue;  // the AV's map has no signal there: not its advice
      k.connections.push_back({lm.lane, egress, link_tl, static_cast<int>(c.signalGroup->value),
                               net_->lane(lm.lane).shape.back()});
    }
  }
}

void V2xReceiver::onSpatem(const its::Spatem& m, double now, RxAdvice* out) {
  for (const its::IntersectionState& is : m.spat.intersections.items) {
    const auto it = known_.find(its::intersectionKey(is.id));
    if (it == known_.end() || !it->second.usable) continue;
    const double stamp = stampOf(is.moy, is.timeStamp, now, params_.clock);
    // Each signal group's timing once: the state on now, the first event that has not ended (a
    // SPATEM sent a step before a switch says the next state too); the AGLOSA zones of the
    // first event that has them.
    std::map<int, its::GroupTiming> timing;
    for (const its::MovementState& ms : is.states.items) {
      const auto& events = ms.stateTimeSpeed.items;
      if (events.empty()) continue;
      its::GroupTiming t = its::groupTiming(events.front(), now, params_.clock);
      for (std::size_t e = 1; e < events.size() && t.max_end < now - 1e-3; ++e) {  // ended before now
        std::vector<v2x::GlosaZone> zones = std::move(t.zones);
        t = its::groupTiming(events[e], now, params_.clock);
        if (t.zones.empty()) t.zones = std::move(zones);
      }
      timing[static_cast<int>(ms.signalGroup)] = std::move(t);
    }
    for (const Known::Link& c : it->second.connections) {
      const auto t = timing.find(c.signal_group);
      if (t == timing.end()) continue;
      v2x::GlosaAdvice a;
      a.timestamp = stamp;
      a.intersection_id = c.tl;
      a.ingress_lane = c.ingress;
      a.egress_lanes = {c.egress};
      a.phase = t->second.phase;
      a.min_end_time = t->second.min_end;
      a.likely_end_time = t->second.likely_end;
      a.max_end_time = t->second.max_end;
      a.confidence = t->second.confidence;
      a.stop_line_x = c.stop_line.x();
      a.stop_line_y = c.stop_line.y();
      a.zones = t->second.zones;
      out->glosa.push_back(std::move(a));
    }
  }
}

RxVerdict V2xReceiver::onLam(const its::Lam& m, double stamp, RxAdvice* out) {
  bool any = false;
  for (const its::LaneAdviceItem& item : m.advice.items) {
    const auto k = known_.find(its::intersectionKey(item.intersection));
    if (k == known_.end() || !k->second.usable) continue;
    const auto from = k->second.signal_of_lane.find(static_cast<int>(item.ingressLane));
    const std::string to = k->second.match.laneOf(static_cast<int>(item.targetLane));
    if (from == k->second.signal_of_lane.end() || to.empty()) continue;
    v2x::LaneAdvice a;
    a.timestamp = stamp;
    a.intersection_id = from->second.second;
    a.ingress_lane = from->second.first;
    a.target_lane = to;
    a.trigger_distance = static_cast<double>(item.triggerDistance) / 10.0;
    a.threshold_distance = static_cast<double>(item.thresholdDistance) / 10.0;
    out->lam.push_back(std::move(a));
    any = true;
  }
  return any ? RxVerdict::kAccepted : RxVerdict::kNoMapem;
}

// ---------------------------------------------------------------- the other AVs'

namespace {
bool available(const its::Latitude& lat, const its::Longitude& lon) {
  return lat.value != 900000001 && lon.value != 1800000001;
}
}  // namespace

RxVerdict V2xReceiver::onAwareness(const its::MavenAwareness& m, double latest) {
  const double stamp = fromGenerationDeltaTime(static_cast<int>(m.generationDeltaTime), latest, params_.clock);
  if (stamp < 0.0) return RxVerdict::kBeforeStart;
  const std::uint64_t station = m.header.stationID;
  if (!params_.stations.isRunStation(station) && !awareness_.count(station)) {
    std::size_t foreign = 0;
    auto stalest = awareness_.end();
    for (auto it = awareness_.begin(); it != awareness_.end(); ++it) {
      if (params_.stations.isRunStation(it->first)) continue;
      foreign++;
      if (stalest == awareness_.end() || it->second.back().stamp < stalest->second.back().stamp) stalest = it;
    }
    if (foreign >= kMaxForeignStations) awareness_.erase(stalest);  // a flood of stations: the stalest goes
  }
  Awareness a;
  a.stamp = stamp;
  a.capable = m.platoonCapable;
  a.desire = m.platoonDesire;
  for (const its::RoadName& r : m.routeAhead.items) a.route_ahead.push_back(r.text);
  std::vector<Awareness>& kept = awareness_[station];
  // by stamp (a reordered one in its place; the same stamp again replaces it)
  auto at = std::find_if(kept.begin(), kept.end(), [&](const Awareness& k) { return k.stamp >= a.stamp - 1e-9; });
  if (at != kept.end() && std::abs(at->stamp - a.stamp) < 1e-9)
    *at = std::move(a);
  else
    kept.insert(at, std::move(a));
  if (kept.size() > kAwarenessKept) kept.erase(kept.begin());
  return RxVerdict::kAccepted;
}

RxVerdict V2xReceiver::onCam(const its::Cam& m, double latest, RxAdvice* out) {
  const its::CamParameters& p = m.cam.camParameters;
  const auto* hf = std::get_if<its::BasicVehicleContainerHighFrequency>(&p.highFrequencyContainer.value);
  const its::ReferencePosition& pos = p.basicContainer.referencePosition;
  if (hf == nullptr || !available(pos.latitude, pos.longitude) || hf->speed.speedValue.value == 16383 ||
      hf->heading.headingValue.value == 3601)
    return RxVerdict::kUnusable;
  v2x::Cam c;
  c.timestamp = fromGenerationDeltaTime(static_cast<int>(m.cam.generationDeltaTime), latest, params_.clock);
  if (c.timestamp < 0.0) return RxVerdict::kBeforeStart;
  c.sender_id = params_.stations.nameOf(m.header.stationID);
  const Eigen::Vector2d xy = projection_->toXY(
      {map::fromTenthMicroDegree(pos.latitude.value), map::fromTenthMicroDegree(pos.longitude.value)});
  c.x = xy.x();
  c.y = xy.y();
  c.heading = yawOf(*projection_, xy, static_cast<int>(hf->heading.headingValue.value));
  // Outside the projection's domain (PROJ: infinite; near a pole: no north): not usable here.
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.heading)) return RxVerdict::kUnusable;
  c.speed = static_cast<double>(hf->speed.speedValue.value) / 100.0;
  if (hf->driveDirection.value == 1) c.speed = -c.speed;  // backward
  const auto a = hf->longitudinalAcceleration.value.value;
  c.accel = a == 161 ? 0.0 : static_cast<double>(a) / 10.0;  // unavailable: none known
  const auto len = hf->vehicleLength.vehicleLengthValue.value;
  c.length = len == 1023 ? 0.0 : static_cast<double>(len) / 10.0;
  c.width = hf->vehicleWidth.value == 62 ? 0.0 : static_cast<double>(hf->vehicleWidth.value) / 10.0;
  if (p.lowFrequencyContainer)
    if (const auto* lf = std::get_if<its::BasicVehicleContainerLowFrequency>(&p.lowFrequencyContainer->value)) {
      const std::vector<bool>& b = lf->exteriorLights.bits;
      const bool left = b.size() > 2 && b[2], right = b.size() > 3 && b[3];
      c.lane_change = left && !right ? v2x::LaneChange::kLeft : right && !left ? v2x::LaneChange::kRight
                                                                             : v2x::LaneChange::kNone;  // hazard: none
    }
  // Its awareness: the one of its generation time, else the newest not after it (kept by stamp).
  const auto aw = awareness_.find(m.header.stationID);
  if (aw != awareness_.end()) {
    const Awareness* best = nullptr;
    for (const Awareness& a : aw->second)
      if (a.stamp <= c.timestamp + 1e-9) best = &a;
    if (best != nullptr && c.timestamp - best->stamp <= kAwarenessMaxAge) {
      c.platoon_capable = best->capable;
      c.platoon_desire = best->desire;
      c.route_ahead = best->route_ahead;
    }
  }
  out->cam.push_back(std::move(c));
  return RxVerdict::kAccepted;
}

RxVerdict V2xReceiver::onPlatoon(const its::MavenPlatoon& m, double latest, RxAdvice* out) {
  if (!available(m.latitude, m.longitude) || m.speed.value == 16383) return RxVerdict::kUnusable;
  v2x::PlatoonMessage q;
  q.timestamp = fromGenerationDeltaTime(static_cast<int>(m.generationDeltaTime), latest, params_.clock);
  if (q.timestamp < 0.0) return RxVerdict::kBeforeStart;
  q.sender_id = params_.stations.nameOf(m.header.stationID);
  const StationNames& n = params_.stations;
  if (m.platoonId) q.platoon_id = n.nameOf(m.platoonId->value);
  q.role = static_cast<std::uint8_t>(m.role.value);
  q.position = static_cast<std::uint8_t>(m.position.value);
  if (m.predecessor) q.predecessor = n.nameOf(m.predecessor->value);
  if (m.follower) q.follower = n.nameOf(m.follower->value);
  q.distance_state = static_cast<std::uint8_t>(m.distanceState.value);
  const Eigen::Vector2d xy =
      projection_->toXY({map::fromTenthMicroDegree(m.latitude.value), map::fromTenthMicroDegree(m.longitude.value)});
  q.x = xy.x();
  q.y = xy.y();
  if (!std::isfinite(q.x) || !std::isfinite(q.y)) return RxVerdict::kUnusable;
  q.speed = static_cast<double>(m.speed.value) / 100.0;
  q.accel = m.longitudinalAcceleration.value == 161 ? 0.0 : static_cast<double>(m.longitudinalAcceleration.value) / 10.0;
  q.time_gap = static_cast<double>(m.timeGap.value) / 100.0;
  for (const its::PlannedSpeed& s : m.trajectory.items)
    if (s.speed.value != 16383)  // unavailable: no sample
      q.trajectory.push_back({q.timestamp + static_cast<double>(s.deltaTime.value) / 100.0,
                              static_cast<double>(s.speed.value) / 100.0});
  out->platoon.push_back(std::move(q));
  return RxVerdict::kAccepted;
}

}  // namespace world
}  // namespace coopdrive
