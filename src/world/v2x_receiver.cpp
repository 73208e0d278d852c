#include "coopdrive/world/v2x_receiver.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <utility>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace world {

namespace its = v2x::its;
namespace gn = v2x::gn;

namespace {
constexpr std::size_t kMaxProblems = 64;
constexpr std::size_t kMaxIntersections = 256;  // intersections remembered (a city's RSUs in range: tens)
std::pair<int, int> keyOf(const its::IntersectionReferenceID& id) {
  return {id.region ? static_cast<int>(id.region->value) : 0, static_cast<int>(id.id)};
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
  // The message's stamp (MinuteOfTheYear + DSecond), else the reception time.
  auto stampOf = [&](const std::optional<its::MinuteOfTheYear>& moy, const std::optional<its::Int<0, 65535>>& ms) {
    if (moy && ms)
      if (const auto t = its::fromItsStamp(static_cast<int>(moy->value), static_cast<int>(ms->value), params_.clock))
        return *t;
    return now;
  };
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
          const double stamp = stampOf(is.moy, is.timeStamp);
          if (future(stamp)) return counted(RxVerdict::kFutureStamp);
          if (match(keyOf(is.id).first, keyOf(is.id).second) == nullptr) {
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
        const double stamp = stampOf(m.moy, m.timeStamp);
        if (future(stamp)) return counted(RxVerdict::kFutureStamp);
        return counted(onLam(m, stamp, out));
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
    const Key key = keyOf(g.id);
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
    k.geometry = g;
    try {
      k.match = matchMapem(g, *net_, *projection_, params_.match);
    } catch (const std::exception& e) {  // a geometry the matching cannot place: reported, never thrown
      k.match = MapemMatch();
      k.match.problems.push_back(std::string("cannot be matched: ") + e.what());
    }
    k.usable = !k.match.lanes.empty();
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

void V2xReceiver::onSpatem(const its::Spatem& m, double now, RxAdvice* out) {
  for (const its::IntersectionState& is : m.spat.intersections.items) {
    const auto it = known_.find(keyOf(is.id));
    if (it == known_.end() || !it->second.usable) continue;
    const Known& k = it->second;
    double stamp = now;
    if (is.moy && is.timeStamp)
      if (const auto t = its::fromItsStamp(static_cast<int>(is.moy->value), static_cast<int>(is.timeStamp->value),
                                           params_.clock))
        stamp = *t;
    std::map<int, const its::MovementState*> by_group;
    for (const its::MovementState& ms : is.states.items) by_group[static_cast<int>(ms.signalGroup)] = &ms;
    for (const LaneMatch& lm : k.match.lanes) {
      if (!lm.ingress) continue;
      const its::GenericLane* lane = nullptr;
      for (const its::GenericLane& gl : k.geometry.laneSet.items)
        if (static_cast<int>(gl.laneID) == lm.mapem_lane) lane = &gl;
      if (lane == nullptr || !lane->connectsTo) continue;
      for (const its::Connection& c : lane->connectsTo->items) {
        if (!c.signalGroup) continue;
        const auto g = by_group.find(static_cast<int>(c.signalGroup->value));
        if (g == by_group.end() || g->second->stateTimeSpeed.items.empty()) continue;
        const std::string egress = k.match.laneOf(static_cast<int>(c.connectingLane.lane));
        if (egress.empty()) continue;  // a connection to a lane not matched: whose route it is, is unknown
        const std::string tl = signalOf(lm.lane, egress);
        if (tl.empty()) continue;  // the AV's map has no signal there: not its advice
        // The state on now: the first event that has not ended (a SPATEM sent a step before a
        // switch says the next state too); the AGLOSA zones of the first event that has them.
        const auto& events = g->second->stateTimeSpeed.items;
        its::GroupTiming t = its::groupTiming(events.front(), now, params_.clock);
        for (std::size_t k = 1; k < events.size() && t.max_end < now - 1e-3; ++k) {  // ended before now
          std::vector<v2x::GlosaZone> zones = std::move(t.zones);
          t = its::groupTiming(events[k], now, params_.clock);
          if (t.zones.empty()) t.zones = std::move(zones);
        }
        v2x::GlosaAdvice a;
        a.timestamp = stamp;
        a.intersection_id = tl;
        a.ingress_lane = lm.lane;
        a.egress_lanes = {egress};
        a.phase = t.phase;
        a.min_end_time = t.min_end;
        a.likely_end_time = t.likely_end;
        a.max_end_time = t.max_end;
        a.confidence = t.confidence;
        const Eigen::Vector2d& end = net_->lane(lm.lane).shape.back();
        a.stop_line_x = end.x();
        a.stop_line_y = end.y();
        a.zones = t.zones;
        out->glosa.push_back(std::move(a));
      }
    }
  }
}

RxVerdict V2xReceiver::onLam(const its::Lam& m, double stamp, RxAdvice* out) {
  bool any = false;
  for (const its::LaneAdviceItem& item : m.advice.items) {
    const Key key = keyOf(item.intersection);
    const MapemMatch* mm = match(key.first, key.second);
    if (mm == nullptr) continue;
    const std::string from = mm->laneOf(static_cast<int>(item.ingressLane));
    const std::string to = mm->laneOf(static_cast<int>(item.targetLane));
    if (from.empty() || to.empty()) continue;
    const std::string tl = signalOf(from, "");
    if (tl.empty()) continue;
    v2x::LaneAdvice a;
    a.timestamp = stamp;
    a.intersection_id = tl;
    a.ingress_lane = from;
    a.target_lane = to;
    a.trigger_distance = static_cast<double>(item.triggerDistance) / 10.0;
    a.threshold_distance = static_cast<double>(item.thresholdDistance) / 10.0;
    out->lam.push_back(std::move(a));
    any = true;
  }
  return any ? RxVerdict::kAccepted : RxVerdict::kNoMapem;
}

}  // namespace world
}  // namespace coopdrive
