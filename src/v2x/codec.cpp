#include "coopdrive/v2x/codec.hpp"

// STL
#include <cmath>
#include <cstring>
#include <stdexcept>

// zlib
#include <zlib.h>

namespace coopdrive {
namespace v2x {

namespace {

constexpr double kMaxSpeed = 70.0;       // [m/s]
constexpr double kMaxDistance = 5000.0;  // [m]
constexpr double kMaxTime = 1e7;         // [s]
constexpr double kMaxCoord = 1e7;        // [m]
constexpr double kMaxAccel = 20.0;       // [m/s^2]
constexpr double kMaxTimeGap = 10.0;     // [s]
constexpr double kMaxLength = 30.0;      // [m] a vehicle (a long truck is ~25 m)
constexpr double kPi = 3.14159265358979323846;

// -------------------------------------------------------------- writer
struct Writer {
  std::vector<std::uint8_t> b;
  void u8(std::uint8_t v) { b.push_back(v); }
  void u16(std::uint16_t v) {
    b.push_back(static_cast<std::uint8_t>(v));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
  }
  void str(const std::string& s) {
    u16(static_cast<std::uint16_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
};

// -------------------------------------------------------------- reader
struct Reader {
  const std::uint8_t* p;
  std::size_t n, i = 0;
  bool ok = true;
  bool need(std::size_t k) {
    if (!ok || n - i < k) ok = false;
    return ok;
  }
  std::uint8_t u8() { return need(1) ? p[i++] : 0; }
  std::uint16_t u16() {
    if (!need(2)) return 0;
    const std::uint16_t v = static_cast<std::uint16_t>(p[i] | (p[i + 1] << 8));
    i += 2;
    return v;
  }
  std::uint32_t u32() {
    if (!need(4)) return 0;
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(p[i + k]) << (8 * k);
    i += 4;
    return v;
  }
  double f64() {
    if (!need(8)) return 0.0;
    std::uint64_t u = 0;
    for (int k = 0; k < 8; ++k) u |= static_cast<std::uint64_t>(p[i + k]) << (8 * k);
    i += 8;
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  std::string str() {
    const std::uint16_t len = u16();
    if (!ok || len > kMaxString || !need(len)) {
      ok = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p + i), len);
    i += len;
    for (char c : s)
      if (c < 0x20 || c > 0x7e) ok = false;
    return s;
  }
};

bool finite(std::initializer_list<double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
bool inRange(double v, double lo, double hi) { return v >= lo && v <= hi; }
bool goodString(const std::string& s) {
  if (s.size() > kMaxString) return false;
  for (char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

std::string checkFinite(const Message& m) {
  struct V {
    std::string operator()(const GlosaAdvice& g) const {
      bool ok = finite({g.timestamp, g.min_end_time, g.likely_end_time, g.max_end_time, g.confidence, g.stop_line_x, g.stop_line_y});
      for (const auto& z : g.zones) ok = ok && finite({z.from, z.to, z.speed});
      return ok ? "" : "non-finite field";
    }
    std::string operator()(const LaneAdvice& l) const {
      return finite({l.timestamp, l.trigger_distance, l.threshold_distance}) ? "" : "non-finite field";
    }
    std::string operator()(const PlatoonMessage& p) const {
      bool ok = finite({p.timestamp, p.x, p.y, p.speed, p.accel, p.time_gap});
      for (const auto& q : p.trajectory) ok = ok && finite({q.t, q.speed});
      return ok ? "" : "non-finite field";
    }
    std::string operator()(const Cam& c) const {
      return finite({c.timestamp, c.x, c.y, c.heading, c.speed, c.accel, c.length}) ? "" : "non-finite field";
    }
  };
  return std::visit(V{}, m);
}

}  // namespace

bool GlosaAdvice::operator==(const GlosaAdvice& o) const {
  return timestamp == o.timestamp && intersection_id == o.intersection_id && ingress_lane == o.ingress_lane &&
         egress_lanes == o.egress_lanes && phase == o.phase && min_end_time == o.min_end_time &&
         likely_end_time == o.likely_end_time && max_end_time == o.max_end_time && confidence == o.confidence &&
         stop_line_x == o.stop_line_x && stop_line_y == o.stop_line_y &&
         zones == o.zones;
}
bool LaneAdvice::operator==(const LaneAdvice& o) const {
  return timestamp == o.timestamp && intersection_id == o.intersection_id && ingress_lane == o.ingress_lane &&
         target_lane == o.target_lane && trigger_distance == o.trigger_distance &&
         threshold_distance == o.threshold_distance;
}
bool PlatoonMessage::operator==(const PlatoonMessage& o) const {
  return timestamp == o.timestamp && sender_id == o.sender_id && platoon_id == o.platoon_id && role == o.role &&
         position == o.position && predecessor == o.predecessor && follower == o.follower &&
         distance_state == o.distance_state && x == o.x && y == o.y && speed == o.speed && accel == o.accel &&
         time_gap == o.time_gap && trajectory == o.trajectory;
}
bool Cam::operator==(const Cam& o) const {
  return timestamp == o.timestamp && sender_id == o.sender_id && x == o.x && y == o.y && heading == o.heading &&
         speed == o.speed && accel == o.accel && length == o.length && lane == o.lane &&
         route_ahead == o.route_ahead && platoon_capable == o.platoon_capable &&
         platoon_desire == o.platoon_desire && lane_change == o.lane_change;
}

const char* toString(DecodeError e) {
  switch (e) {
    case DecodeError::kShort: return "short";
    case DecodeError::kLong: return "long";
    case DecodeError::kBadMagic: return "bad_magic";
    case DecodeError::kBadVersion: return "bad_version";
    case DecodeError::kUnknownType: return "unknown_type";
    case DecodeError::kBadCrc: return "bad_crc";
    case DecodeError::kMalformed: return "malformed";
    case DecodeError::kNonFinite: return "non_finite";
    case DecodeError::kOutOfRange: return "out_of_range";
    case DecodeError::kFutureStamp: return "future_stamp";
    case DecodeError::kCount: break;
  }
  return "unknown";
}

std::string validate(const Message& m) {
  const std::string nf = checkFinite(m);
  if (!nf.empty()) return nf;
  struct V {
    std::string operator()(const GlosaAdvice& g) const {
      if (!goodString(g.intersection_id) || !goodString(g.ingress_lane)) return "bad id string";
      if (g.egress_lanes.size() > kMaxEgressLanes) return "too many egress lanes";
      for (const auto& e : g.egress_lanes)
        if (!goodString(e)) return "bad egress lane string";
      if (static_cast<std::uint8_t>(g.phase) > 3) return "phase out of range";
      if (!inRange(g.timestamp, 0, kMaxTime) || !inRange(g.min_end_time, 0, kMaxTime) ||
          !inRange(g.likely_end_time, g.min_end_time, kMaxTime) || !inRange(g.max_end_time, g.likely_end_time, kMaxTime))
        return "time out of range";
      if (!inRange(g.confidence, 0.0, 1.0)) return "confidence out of range";
      if (!inRange(g.stop_line_x, -kMaxCoord, kMaxCoord) || !inRange(g.stop_line_y, -kMaxCoord, kMaxCoord))
        return "stop line out of range";
      if (g.zones.size() > kMaxZones) return "too many zones";
      for (const auto& z : g.zones)
        if (!inRange(z.from, 0, kMaxDistance) || !(z.to > z.from) || z.to > kMaxDistance ||
            !inRange(z.speed, 0, kMaxSpeed))
          return "zone out of range";
      return "";
    }
    std::string operator()(const LaneAdvice& l) const {
      if (!goodString(l.intersection_id) || !goodString(l.ingress_lane) || !goodString(l.target_lane))
        return "bad id string";
      if (!inRange(l.timestamp, 0, kMaxTime)) return "time out of range";
      if (!inRange(l.threshold_distance, 0, kMaxDistance) || !(l.trigger_distance > l.threshold_distance) ||
          l.trigger_distance > kMaxDistance)
        return "distance out of range";
      return "";
    }
    std::string operator()(const PlatoonMessage& p) const {
      if (!goodString(p.sender_id) || p.sender_id.empty() || !goodString(p.platoon_id) ||
          !goodString(p.predecessor) || !goodString(p.follower))
        return "bad id string";
      if (p.role > 4) return "role out of range";
      if (p.distance_state > 2) return "distance state out of range";
      if (!inRange(p.timestamp, 0, kMaxTime) || !inRange(p.x, -kMaxCoord, kMaxCoord) ||
          !inRange(p.y, -kMaxCoord, kMaxCoord) || !inRange(p.speed, 0, kMaxSpeed) ||
          !inRange(p.accel, -kMaxAccel, kMaxAccel) || !inRange(p.time_gap, 0, kMaxTimeGap))
        return "value out of range";
      if (p.trajectory.size() > kMaxTrajectory) return "too many trajectory samples";
      for (std::size_t k = 0; k < p.trajectory.size(); ++k) {
        const TrajectorySample& q = p.trajectory[k];
        if (!inRange(q.t, 0, kMaxTime) || !inRange(q.speed, 0, kMaxSpeed)) return "trajectory sample out of range";
        if (k > 0 && !(q.t > p.trajectory[k - 1].t)) return "trajectory times not strictly increasing";
      }
      return "";
    }
    std::string operator()(const Cam& c) const {
      if (!goodString(c.sender_id) || c.sender_id.empty() || !goodString(c.lane)) return "bad id string";
      if (c.route_ahead.size() > kMaxRouteAhead) return "too many route edges";
      for (const auto& e : c.route_ahead)
        if (!goodString(e)) return "bad route edge string";
      if (static_cast<std::uint8_t>(c.lane_change) > 2) return "lane change out of range";
      if (!inRange(c.timestamp, 0, kMaxTime) || !inRange(c.x, -kMaxCoord, kMaxCoord) ||
          !inRange(c.y, -kMaxCoord, kMaxCoord) || !inRange(c.heading, -kPi, kPi) || !inRange(c.speed, 0, kMaxSpeed) ||
          !inRange(c.accel, -kMaxAccel, kMaxAccel) || !(c.length > 0.0) || c.length > kMaxLength)
        return "value out of range";
      return "";
    }
  };
  return std::visit(V{}, m);
}

std::vector<std::uint8_t> encode(const Message& m) {
  const std::string why = validate(m);
  if (!why.empty()) throw std::invalid_argument("[v2x::encode] " + why);
  Writer w;
  MessageType type;
  if (const auto* g = std::get_if<GlosaAdvice>(&m)) {
    type = MessageType::kGlosaAdvice;
    w.f64(g->timestamp);
    w.str(g->intersection_id);
    w.str(g->ingress_lane);
    w.u8(static_cast<std::uint8_t>(g->egress_lanes.size()));
    for (const auto& e : g->egress_lanes) w.str(e);
    w.u8(static_cast<std::uint8_t>(g->phase));
    w.f64(g->min_end_time);
    w.f64(g->likely_end_time);
    w.f64(g->max_end_time);
    w.f64(g->confidence);
    w.f64(g->stop_line_x);
    w.f64(g->stop_line_y);
    w.u8(static_cast<std::uint8_t>(g->zones.size()));
    for (const auto& z : g->zones) {
      w.f64(z.from);
      w.f64(z.to);
      w.f64(z.speed);
    }
  } else if (const auto* l = std::get_if<LaneAdvice>(&m)) {
    type = MessageType::kLaneAdvice;
    w.f64(l->timestamp);
    w.str(l->intersection_id);
    w.str(l->ingress_lane);
    w.str(l->target_lane);
    w.f64(l->trigger_distance);
    w.f64(l->threshold_distance);
  } else if (const auto* p = std::get_if<PlatoonMessage>(&m)) {
    type = MessageType::kPlatoonMessage;
    w.f64(p->timestamp);
    w.str(p->sender_id);
    w.str(p->platoon_id);
    w.u8(p->role);
    w.u8(p->position);
    w.str(p->predecessor);
    w.str(p->follower);
    w.u8(p->distance_state);
    w.f64(p->x);
    w.f64(p->y);
    w.f64(p->speed);
    w.f64(p->accel);
    w.f64(p->time_gap);
    w.u8(static_cast<std::uint8_t>(p->trajectory.size()));
    for (const auto& q : p->trajectory) {
      w.f64(q.t);
      w.f64(q.speed);
    }
  } else {
    const auto& c = std::get<Cam>(m);
    type = MessageType::kCam;
    w.f64(c.timestamp);
    w.str(c.sender_id);
    w.f64(c.x);
    w.f64(c.y);
    w.f64(c.heading);
    w.f64(c.speed);
    w.f64(c.accel);
    w.f64(c.length);
    w.str(c.lane);
    w.u8(static_cast<std::uint8_t>(c.route_ahead.size()));
    for (const auto& e : c.route_ahead) w.str(e);
    w.u8(c.platoon_capable ? 1 : 0);
    w.u8(c.platoon_desire ? 1 : 0);
    w.u8(static_cast<std::uint8_t>(c.lane_change));
  }
  Writer h;
  h.u32(kMagic);
  h.u8(kVersion);
  h.u8(static_cast<std::uint8_t>(type));
  h.u16(0);
  h.u32(static_cast<std::uint32_t>(w.b.size()));
  h.u32(static_cast<std::uint32_t>(crc32(0L, w.b.data(), static_cast<uInt>(w.b.size()))));
  h.b.insert(h.b.end(), w.b.begin(), w.b.end());
  return h.b;
}

std::uint64_t Decoder::droppedTotal() const {
  std::uint64_t s = 0;
  for (auto v : dropped_) s += v;
  return s;
}

std::optional<Message> Decoder::decode(const std::uint8_t* data, std::size_t size, DecodeError* error) {
  auto drop = [&](DecodeError e) -> std::optional<Message> {
    dropped_[static_cast<std::size_t>(e)]++;
    if (error != nullptr) *error = e;
    return std::nullopt;
  };
  if (data == nullptr || size < kHeaderSize) return drop(DecodeError::kShort);
  if (size > kMaxDatagram) return drop(DecodeError::kLong);
  Reader h{data, kHeaderSize};
  if (h.u32() != kMagic) return drop(DecodeError::kBadMagic);
  if (h.u8() != kVersion) return drop(DecodeError::kBadVersion);
  const std::uint8_t type = h.u8();
  if (h.u16() != 0) return drop(DecodeError::kMalformed);
  const std::uint32_t len = h.u32();
  const std::uint32_t crc = h.u32();
  if (size - kHeaderSize < len) return drop(DecodeError::kShort);
  if (size - kHeaderSize > len) return drop(DecodeError::kLong);
  if (type < 1 || type > 4) return drop(DecodeError::kUnknownType);
  const std::uint8_t* payload = data + kHeaderSize;
  if (static_cast<std::uint32_t>(crc32(0L, payload, static_cast<uInt>(len))) != crc) return drop(DecodeError::kBadCrc);
  Reader r{payload, len};
  Message m;
  if (type == 1) {
    GlosaAdvice g;
    g.timestamp = r.f64();
    g.intersection_id = r.str();
    g.ingress_lane = r.str();
    const std::uint8_t ne = r.u8();
    if (ne > kMaxEgressLanes) return drop(DecodeError::kOutOfRange);
    for (std::uint8_t k = 0; k < ne && r.ok; ++k) g.egress_lanes.push_back(r.str());
    const std::uint8_t phase = r.u8();
    if (phase > 3) return drop(DecodeError::kOutOfRange);
    g.phase = static_cast<SignalPhase>(phase);
    g.min_end_time = r.f64();
    g.likely_end_time = r.f64();
    g.max_end_time = r.f64();
    g.confidence = r.f64();
    g.stop_line_x = r.f64();
    g.stop_line_y = r.f64();
    const std::uint8_t nz = r.u8();
    if (nz > kMaxZones) return drop(DecodeError::kOutOfRange);
    for (std::uint8_t k = 0; k < nz && r.ok; ++k) {
      GlosaZone z;
      z.from = r.f64();
      z.to = r.f64();
      z.speed = r.f64();
      g.zones.push_back(z);
    }
    m = std::move(g);
  } else if (type == 2) {
    LaneAdvice l;
    l.timestamp = r.f64();
    l.intersection_id = r.str();
    l.ingress_lane = r.str();
    l.target_lane = r.str();
    l.trigger_distance = r.f64();
    l.threshold_distance = r.f64();
    m = std::move(l);
  } else if (type == 3) {
    PlatoonMessage p;
    p.timestamp = r.f64();
    p.sender_id = r.str();
    p.platoon_id = r.str();
    p.role = r.u8();
    p.position = r.u8();
    p.predecessor = r.str();
    p.follower = r.str();
    p.distance_state = r.u8();
    p.x = r.f64();
    p.y = r.f64();
    p.speed = r.f64();
    p.accel = r.f64();
    p.time_gap = r.f64();
    const std::uint8_t nt = r.u8();
    if (nt > kMaxTrajectory) return drop(DecodeError::kOutOfRange);
    for (std::uint8_t k = 0; k < nt && r.ok; ++k) {
      TrajectorySample q;
      q.t = r.f64();
      q.speed = r.f64();
      p.trajectory.push_back(q);
    }
    m = std::move(p);
  } else {
    Cam c;
    c.timestamp = r.f64();
    c.sender_id = r.str();
    c.x = r.f64();
    c.y = r.f64();
    c.heading = r.f64();
    c.speed = r.f64();
    c.accel = r.f64();
    c.length = r.f64();
    c.lane = r.str();
    const std::uint8_t nr = r.u8();
    if (nr > kMaxRouteAhead) return drop(DecodeError::kOutOfRange);
    for (std::uint8_t k = 0; k < nr && r.ok; ++k) c.route_ahead.push_back(r.str());
    const std::uint8_t capable = r.u8();
    const std::uint8_t desire = r.u8();
    const std::uint8_t lane_change = r.u8();
    // A truncated payload reads zeros: malformed wins over out of range.
    if (r.ok && (capable > 1 || desire > 1 || lane_change > 2)) return drop(DecodeError::kOutOfRange);
    c.platoon_capable = capable == 1;
    c.platoon_desire = desire == 1;
    c.lane_change = static_cast<LaneChange>(lane_change);
    m = std::move(c);
  }
  if (!r.ok || r.i != r.n) return drop(DecodeError::kMalformed);
  if (!checkFinite(m).empty()) return drop(DecodeError::kNonFinite);
  if (!validate(m).empty()) return drop(DecodeError::kOutOfRange);
  accepted_++;
  return m;
}

std::optional<Message> Decoder::decode(const std::uint8_t* data, std::size_t size, double now, double max_future_skew,
                                       DecodeError* error) {
  std::optional<Message> m = decode(data, size, error);
  if (!m || !std::isfinite(now)) return m;
  const double stamp = std::visit([](const auto& x) { return x.timestamp; }, *m);
  if (!(stamp <= now + max_future_skew)) {  // a NaN skew drops too: never a message that cannot expire
    accepted_--;
    dropped_[static_cast<std::size_t>(DecodeError::kFutureStamp)]++;
    if (error != nullptr) *error = DecodeError::kFutureStamp;
    return std::nullopt;
  }
  return m;
}

}  // namespace v2x
}  // namespace coopdrive
