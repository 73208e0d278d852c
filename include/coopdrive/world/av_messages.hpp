#pragma once
// What cooperating AVs send each other over GeoNetworking (issue 20, docs/v2x_wire_format.md):
// the stack's v2x::Cam as an ETSI CAM (EN 302 637-2, BTP-B port 2001) with MAVEN's awareness
// message (its/maven.hpp, port 2191), and its v2x::PlatoonMessage as MAVEN's platoon message
// (port 2192). The receiving side is world::V2xReceiver.
//
// Stations: an AV is ITS station its.av_station_id_base + its index in scenario.yaml's avs
// (StationNames); the AV names of the stack's messages (sender, platoon, predecessor, follower)
// are those stations on the wire. A station not of the scenario is named "station_<id>".
// Time: the CAM's generationDeltaTime is TimestampIts (ms since 2004-01-01) mod 65536 of the
// emulation's UTC (its::SpatClock, the year 2026; leap seconds not counted); a receiver reads it
// as the latest time not after its clock + max_future_skew with that remainder, so a message is
// at most max_future_skew ahead and at most 65.5 s old. Positions are WGS84 through the run's
// projection; headings are from north, clockwise, the map's north taken at the vehicle.
// ROS-free.

// STL
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopdrive/map/geo.hpp"
#include "coopdrive/v2x/its/spat_timing.hpp"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace world {

/// The AVs' ITS station ids (ItsPduHeader.stationID, GN_ADDR MID): base + index in `avs`.
class StationNames {
 public:
  StationNames() = default;
  /// @throws std::invalid_argument if the block overlaps `rsu_station` or goes beyond 2^31,
  ///         or an AV is named twice or "station_..." (the name of a station not of the run)
  StationNames(std::vector<std::string> avs, long long base, long long rsu_station);
  /// The station of AV `name`. @throws std::invalid_argument for a name not of the run
  std::uint32_t stationOf(const std::string& name) const;
  /// The AV of `station`, or "station_<id>".
  std::string nameOf(std::uint64_t station) const;
  /// Whether `station` is one of the run's AVs.
  bool isRunStation(std::uint64_t station) const { return station >= base_ && station - base_ < avs_.size(); }
  /// A station named by nameOf() back: the run's AV's, or the id in "station_<id>"; else none.
  std::optional<std::uint32_t> find(const std::string& name) const;

 private:
  std::vector<std::string> avs_;
  std::uint32_t base_ = 0;
};

/// TimestampIts [ms since 2004-01-01] of simulation time `t` on the emulation's UTC.
std::int64_t timestampIts(double t, const v2x::its::SpatClock& clock);
/// The simulation time of generationDeltaTime `gdt` (0..65535): the latest not after `latest`.
double fromGenerationDeltaTime(int gdt, double latest, const v2x::its::SpatClock& clock);

/// Headings: the map frame's yaw [rad, from x counter-clockwise] and the CAM's bearing
/// [0.1 degree from north clockwise, 0..3599] at map point `xy`.
int headingValue(const map::Projection& p, const Eigen::Vector2d& xy, double yaw);
double yawOf(const map::Projection& p, const Eigen::Vector2d& xy, int heading_value);

/// One AV's sending side: the GN frames of its CAM and platoon messages.
class AvSender {
 public:
  /// @param station this AV's ITS station id
  AvSender(std::shared_ptr<const map::Projection> projection, v2x::its::SpatClock clock, StationNames names,
           std::uint32_t station);
  /// MAVEN's awareness message, then the CAM: two GN frames.
  /// @throws std::invalid_argument for a value the messages cannot carry (a non-finite field, a
  ///         time outside [0, 1e7] s, a position beyond 1e7 m, a length outside (0, 102.2] m, a
  ///         width outside [0, 10] m, a road name that is not 1..64 IA5 characters). Speeds and
  ///         accelerations beyond the standard's range are sent as its top values.
  std::vector<std::vector<std::uint8_t>> cam(const v2x::Cam& c) const;
  /// MAVEN's platoon message. @throws std::invalid_argument as cam(), or for a peer not of the run
  std::vector<std::uint8_t> platoon(const v2x::PlatoonMessage& p) const;
  std::uint32_t station() const { return station_; }

 private:
  std::shared_ptr<const map::Projection> projection_;
  v2x::its::SpatClock clock_;
  StationNames names_;
  std::uint32_t station_;
};

}  // namespace world
}  // namespace coopdrive
