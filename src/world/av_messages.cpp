#include "coopdrive/world/av_messages.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace world {

namespace its = v2x::its;
namespace gn = v2x::gn;

namespace {
constexpr std::int64_t kYearStartIts = 694310400000LL;  // [ms] 2026-01-01T00:00:00Z since 2004-01-01 (pcap.hpp's epoch)
constexpr std::uint8_t kPassengerCar = 5;               // StationType
constexpr const char* kForeign = "station_";
constexpr double kPi = 3.14159265358979323846;

void finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string("[AvSender] ") + what + " is not finite");
}
/// The map direction of north at `xy` [rad, from x counter-clockwise].
double northAt(const map::Projection& p, const Eigen::Vector2d& xy) {
  map::GeoPoint g = p.toGeo(xy);
  g.latitude += 1e-4;  // ~11 m north
  const Eigen::Vector2d n = p.toXY(g) - xy;
  return std::atan2(n.y(), n.x());
}
}  // namespace

StationNames::StationNames(std::vector<std::string> avs, long long base, long long rsu_station)
    : avs_(std::move(avs)) {
  const long long last = base + static_cast<long long>(avs_.size()) - 1;
  if (base < 0 || last > 2147483647LL)
    throw std::invalid_argument("[StationNames] the AVs' station ids " + std::to_string(base) + ".." +
                                std::to_string(last) + " are not within 0..2147483647 (v2x.yaml its.av_station_id_base)");
  if (!avs_.empty() && rsu_station >= base && rsu_station <= last)
    throw std::invalid_argument("[StationNames] the RSU's station id " + std::to_string(rsu_station) +
                                " is one of the AVs' (" + std::to_string(base) + ".." + std::to_string(last) +
                                "): v2x.yaml its.rsu_station_id and its.av_station_id_base");
  for (std::size_t i = 0; i < avs_.size(); ++i) {
    if (avs_[i].rfind(kForeign, 0) == 0)
      throw std::invalid_argument("[StationNames] an AV may not be named '" + avs_[i] + "' (a foreign station's name)");
    if (std::find(avs_.begin(), avs_.begin() + static_cast<long>(i), avs_[i]) != avs_.begin() + static_cast<long>(i))
      throw std::invalid_argument("[StationNames] AV '" + avs_[i] + "' is named twice");
  }
  base_ = static_cast<std::uint32_t>(base);
}

std::uint32_t StationNames::stationOf(const std::string& name) const {
  const auto s = find(name);
  if (!s) throw std::invalid_argument("[StationNames] '" + name + "' is no station of this run");
  return *s;
}

std::optional<std::uint32_t> StationNames::find(const std::string& name) const {
  const auto it = std::find(avs_.begin(), avs_.end(), name);
  if (it != avs_.end()) return base_ + static_cast<std::uint32_t>(it - avs_.begin());
  if (name.rfind(kForeign, 0) == 0 && name.size() > 8 && name.size() <= 18 &&
      std::all_of(name.begin() + 8, name.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const unsigned long long v = std::stoull(name.substr(8));
    if (v <= 4294967295ULL) return static_cast<std::uint32_t>(v);
  }
  return std::nullopt;
}

std::string StationNames::nameOf(std::uint64_t station) const {
  if (isRunStation(station)) return avs_[static_cast<std::size_t>(station - base_)];
  return kForeign + std::to_string(station);
}

std::int64_t timestampIts(double t, const its::SpatClock& clock) {
  return kYearStartIts + std::llround((clock.utc_second_of_hour_at_zero + t) * 1000.0);
}

double fromGenerationDeltaTime(int gdt, double latest, const its::SpatClock& clock) {
  const std::int64_t n = timestampIts(latest, clock);
  const std::int64_t back = ((n - gdt) % 65536 + 65536) % 65536;  // ms before `latest`
  return static_cast<double>(n - back - kYearStartIts) / 1000.0 - clock.utc_second_of_hour_at_zero;
}

int headingValue(const map::Projection& p, const Eigen::Vector2d& xy, double yaw) {
  const double deg = (northAt(p, xy) - yaw) * 180.0 / kPi;  // clockwise from north
  long v = std::lround(deg * 10.0) % 3600;
  if (v < 0) v += 3600;
  return static_cast<int>(v);
}

double yawOf(const map::Projection& p, const Eigen::Vector2d& xy, int heading_value) {
  const double yaw = northAt(p, xy) - static_cast<double>(heading_value) / 10.0 * kPi / 180.0;
  return std::atan2(std::sin(yaw), std::cos(yaw));
}

AvSender::AvSender(std::shared_ptr<const map::Projection> projection, its::SpatClock clock, StationNames names,
                   std::uint32_t station)
    : projection_(std::move(projection)), clock_(clock), names_(std::move(names)), station_(station) {
  if (!projection_) throw std::invalid_argument("[AvSender] needs a projection");
}

namespace {
gn::Frame frameOf(std::uint32_t station, std::int64_t its_ms, const map::GeoPoint& g, double speed, int heading,
                  std::uint16_t port, std::vector<std::uint8_t> payload) {
  gn::Frame f;
  f.lifetime = gn::lifetimeCode(1.0);
  f.kind = gn::Kind::kSingleHopBroadcast;
  f.mobile = true;
  f.source.address.station_type = kPassengerCar;
  f.source.address.mid = station;
  // TST as the RSU's: ms of the emulation's UTC year, mod 2^32 (docs: not yet TAI).
  const std::int64_t of_year = std::max<std::int64_t>(0, its_ms - kYearStartIts);
  f.source.timestamp = static_cast<std::uint32_t>(static_cast<std::uint64_t>(of_year) & 0xFFFFFFFFu);
  f.source.latitude = static_cast<std::int32_t>(map::toTenthMicroDegree(g.latitude));
  f.source.longitude = static_cast<std::int32_t>(map::toTenthMicroDegree(g.longitude));
  f.source.position_accurate = true;
  f.source.speed = static_cast<std::int16_t>(std::lround(std::clamp(speed * 100.0, -16384.0, 16383.0)));
  f.source.heading = static_cast<std::uint16_t>(heading);
  f.destination_port = port;
  f.payload = std::move(payload);
  return f;
}
// Clamped before rounding (a huge finite value would overflow lround): the standard's top values
// mean "this or more" (SpeedValue 16382: 163.82 m/s or more; acceleration -16 / 16 m/s^2).
long speedValue(double v) { return std::lround(std::clamp(std::abs(v) * 100.0, 0.0, 16382.0)); }
long accelValue(double a) { return std::lround(std::clamp(a * 10.0, -160.0, 160.0)); }
/// A map position the messages can carry (|x|, |y| <= 1e7 m: far beyond any net).
/// When and where a message is generated, as its frame and payload carry it.
struct Origin {
  std::int64_t its_ms = 0;  ///< TimestampIts [ms]
  int gdt = 0;              ///< generationDeltaTime: its_ms mod 65536
  Eigen::Vector2d xy;
  map::GeoPoint geo;
};
/// @throws std::invalid_argument for a time outside [0, 1e7] s or a position beyond 1e7 m of the map's origin
Origin originOf(double t, double x, double y, const map::Projection& p, const its::SpatClock& clock) {
  if (!(t >= 0.0 && t <= 1e7))
    throw std::invalid_argument("[AvSender] timestamp " + std::to_string(t) + " s is not within [0, 1e7]");
  if (!(std::abs(x) <= 1e7 && std::abs(y) <= 1e7))
    throw std::invalid_argument("[AvSender] position (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") m is beyond 1e7 m of the map's origin");
  Origin o;
  o.its_ms = timestampIts(t, clock);
  o.gdt = static_cast<int>(((o.its_ms % 65536) + 65536) % 65536);
  o.xy = Eigen::Vector2d(x, y);
  o.geo = p.toGeo(o.xy);
  return o;
}
}  // namespace

std::vector<std::vector<std::uint8_t>> AvSender::cam(const v2x::Cam& c) const {
  finite(c.timestamp, "timestamp");
  finite(c.x, "x");
  finite(c.y, "y");
  finite(c.heading, "heading");
  finite(c.speed, "speed");
  finite(c.accel, "accel");
  finite(c.length, "length");
  finite(c.width, "width");
  if (!(c.length > 0.0) || c.length > 102.2)
    throw std::invalid_argument("[AvSender] length " + std::to_string(c.length) + " m is not within (0, 102.2]");
  if (!(c.width >= 0.0 && c.width <= 10.0))
    throw std::invalid_argument("[AvSender] width " + std::to_string(c.width) + " m is not within [0, 10]");
  const Origin o = originOf(c.timestamp, c.x, c.y, *projection_, clock_);
  const map::GeoPoint& g = o.geo;
  const std::int64_t ms = o.its_ms;
  const int gdt = o.gdt;
  const int heading = headingValue(*projection_, o.xy, c.heading);

  its::MavenAwareness a;
  a.header = its::pduHeader(its::MavenAwareness::kMessageId, station_);
  a.generationDeltaTime = gdt;
  a.platoonCapable = c.platoon_capable;
  a.platoonDesire = c.platoon_desire;
  for (const std::string& e : c.route_ahead) {
    if (a.routeAhead.items.size() == 16) break;  // the nearest first: a longer route is cut
    its::RoadName n;
    n.text = e;
    a.routeAhead.items.push_back(std::move(n));
  }

  its::Cam m;
  m.header = its::pduHeader(its::ItsPduHeader::kCam, station_);
  m.cam.generationDeltaTime = gdt;
  its::CamParameters& p = m.cam.camParameters;
  p.basicContainer.stationType = kPassengerCar;
  p.basicContainer.referencePosition.latitude = map::toTenthMicroDegree(g.latitude);
  p.basicContainer.referencePosition.longitude = map::toTenthMicroDegree(g.longitude);
  its::BasicVehicleContainerHighFrequency hf;
  hf.heading.headingValue = heading;
  hf.heading.headingConfidence = 1;  // equal to or within 0.1 degree: the emulation's own state
  hf.speed.speedValue = speedValue(c.speed);
  hf.speed.speedConfidence = 1;
  hf.driveDirection = c.speed >= 0.0 ? 0 : 1;
  hf.vehicleLength.vehicleLengthValue = std::clamp(std::lround(c.length * 10.0), 1L, 1022L);
  hf.vehicleLength.vehicleLengthConfidenceIndication = 0;  // noTrailerPresent
  hf.vehicleWidth = c.width > 0.0 ? std::clamp(std::lround(c.width * 10.0), 1L, 61L) : 62L;
  hf.longitudinalAcceleration.value = accelValue(c.accel);
  hf.longitudinalAcceleration.confidence = 1;
  // curvature and yaw rate: the stack's CAM does not carry them (unavailable, as the defaults)
  p.highFrequencyContainer.value = std::move(hf);
  // The low-frequency container in every CAM (EN 302 637-2 asks for it at least every 500 ms):
  // the turn signal of a lane change is never late.
  its::BasicVehicleContainerLowFrequency lf;
  lf.vehicleRole = 0;
  lf.exteriorLights.bits = std::vector<bool>(8, false);
  if (c.lane_change == v2x::LaneChange::kLeft) lf.exteriorLights.bits[2] = true;   // leftTurnSignalOn
  if (c.lane_change == v2x::LaneChange::kRight) lf.exteriorLights.bits[3] = true;  // rightTurnSignalOn
  if (c.lane_change != v2x::LaneChange::kNone && c.lane_change != v2x::LaneChange::kLeft &&
      c.lane_change != v2x::LaneChange::kRight)
    throw std::invalid_argument("[AvSender] lane_change " + std::to_string(static_cast<int>(c.lane_change)) +
                                " is none of none / left / right");
  lf.pathHistory.items.clear();
  its::LowFrequencyContainer lfc;
  lfc.value = std::move(lf);
  p.lowFrequencyContainer = std::move(lfc);

  std::vector<std::vector<std::uint8_t>> out;
  try {
    out.push_back(gn::encode(frameOf(station_, ms, g, c.speed, heading, gn::port::kMavenAwareness,
                                     v2x::uper::encode(a))));
    out.push_back(gn::encode(frameOf(station_, ms, g, c.speed, heading, gn::port::kCam, v2x::uper::encode(m))));
  } catch (const v2x::uper::EncodeError& e) {
    throw std::invalid_argument(std::string("[AvSender] the CAM of ") + c.sender_id + ": " + e.what());
  }
  return out;
}

std::vector<std::uint8_t> AvSender::platoon(const v2x::PlatoonMessage& q) const {
  finite(q.timestamp, "timestamp");
  finite(q.x, "x");
  finite(q.y, "y");
  finite(q.speed, "speed");
  finite(q.accel, "accel");
  finite(q.time_gap, "time_gap");
  if (q.role > 4) throw std::invalid_argument("[AvSender] platoon role " + std::to_string(q.role) + " is not 0..4");
  if (q.distance_state > 2)
    throw std::invalid_argument("[AvSender] distance state " + std::to_string(q.distance_state) + " is not 0..2");
  if (!(q.time_gap >= 0.0 && q.time_gap <= 10.0))
    throw std::invalid_argument("[AvSender] time_gap " + std::to_string(q.time_gap) + " s is not within [0, 10]");
  const Origin o = originOf(q.timestamp, q.x, q.y, *projection_, clock_);
  const map::GeoPoint& g = o.geo;
  const std::int64_t ms = o.its_ms;
  its::MavenPlatoon m;
  m.header = its::pduHeader(its::MavenPlatoon::kMessageId, station_);
  m.generationDeltaTime = o.gdt;
  if (!q.platoon_id.empty()) m.platoonId = its::StationID(names_.stationOf(q.platoon_id));
  m.role = q.role;
  m.position = q.position;
  if (!q.predecessor.empty()) m.predecessor = its::StationID(names_.stationOf(q.predecessor));
  if (!q.follower.empty()) m.follower = its::StationID(names_.stationOf(q.follower));
  m.distanceState = q.distance_state;
  m.latitude = map::toTenthMicroDegree(g.latitude);
  m.longitude = map::toTenthMicroDegree(g.longitude);
  m.speed = speedValue(q.speed);
  m.longitudinalAcceleration = accelValue(q.accel);
  m.timeGap = std::lround(q.time_gap * 100.0);
  for (const v2x::TrajectorySample& s : q.trajectory) {
    if (m.trajectory.items.size() == 50) break;  // the nearest first: a longer plan is cut
    finite(s.t, "a trajectory sample's time");
    finite(s.speed, "a trajectory sample's speed");
    const double dt_s = s.t - q.timestamp;
    if (!(dt_s > -0.005 && dt_s < 655.355))
      throw std::invalid_argument("[AvSender] a trajectory sample at " + std::to_string(s.t) +
                                  " s is not within 655 s after the message (" + std::to_string(q.timestamp) + " s)");
    const long dt = std::lround(dt_s * 100.0);
    if (dt < 0 || dt > 65535)
      throw std::invalid_argument("[AvSender] a trajectory sample at " + std::to_string(s.t) +
                                  " s is not within 655 s after the message (" + std::to_string(q.timestamp) + " s)");
    its::PlannedSpeed ps;
    ps.deltaTime = dt;
    ps.speed = speedValue(s.speed);
    m.trajectory.items.push_back(ps);
  }
  try {
    // The platoon message has no heading: the GN position vector says north (0).
    return gn::encode(frameOf(station_, ms, g, q.speed, 0, gn::port::kMavenPlatoon, v2x::uper::encode(m)));
  } catch (const v2x::uper::EncodeError& e) {
    throw std::invalid_argument(std::string("[AvSender] the platoon message of ") + q.sender_id + ": " + e.what());
  }
}

}  // namespace world
}  // namespace coopdrive
