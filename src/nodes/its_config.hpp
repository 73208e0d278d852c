#pragma once
// config/v2x.yaml's its: section as the ETSI parts of the stack take it: the run's projection
// (the SUMO net's own through PROJ, or a local tangent plane at its origin), the
// simulation's UTC clock, the RSU's parameters and the AV's MAPEM matching. Shared by
// rsu_emulator, v2x_interface and v2x_channel (its spoofer), so they agree on all of it.
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "coopdrive/common/run_config.hpp"
#include "coopdrive/infra/rsu_broadcast.hpp"
#include "coopdrive/map/geo.hpp"
#include "coopdrive/map/net_projection.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/sec/pki.hpp"
#include "coopdrive/v2x/sec/secured_frames.hpp"
#include "coopdrive/world/v2x_receiver.hpp"

namespace coopdrive {
namespace nodes {

/// The net's own projection (PROJ) if it has one, else the tangent plane at its.origin_*.
inline std::shared_ptr<const map::Projection> runProjection(const common::V2xConfig& c, const std::string& net_file) {
  if (!(std::abs(c.its.origin_latitude) < 85.0) || !(std::abs(c.its.origin_longitude) <= 180.0))
    throw std::invalid_argument("v2x.yaml its.origin_latitude / origin_longitude must be a WGS84 position [degree], got " +
                                std::to_string(c.its.origin_latitude) + ", " + std::to_string(c.its.origin_longitude));
  return map::netProjection(net_file, {c.its.origin_latitude, c.its.origin_longitude});
}

inline v2x::its::SpatClock runClock(const common::V2xConfig& c) {
  // A whole number of tenths: TimeMarks (0.1 s) then fall on the simulation's steps, and a state's
  // end rounded up is the step it ends at, not one just after it.
  const double tenths = c.its.utc_second_of_hour_at_zero * 10.0;
  if (!(c.its.utc_second_of_hour_at_zero >= 0.0 && c.its.utc_second_of_hour_at_zero < 3600.0) ||
      std::abs(tenths - std::round(tenths)) > 1e-6)
    throw std::invalid_argument("v2x.yaml its.utc_second_of_hour_at_zero must be in [0, 3600) [s] and a multiple of "
                                "0.1 s, got " + std::to_string(c.its.utc_second_of_hour_at_zero));
  return {c.its.utc_second_of_hour_at_zero};
}

inline infra::RsuBroadcastParams rsuParams(const common::V2xConfig& c) {
  if (c.its.rsu_station_id < 0) throw std::invalid_argument("v2x.yaml its.rsu_station_id must be >= 0");
  infra::RsuBroadcastParams p;
  p.station_id = static_cast<std::uint32_t>(c.its.rsu_station_id);
  p.mapem_interval = c.its.mapem_interval;
  p.prediction_tolerance = c.prediction_tolerance;
  p.clock = runClock(c);
  return p;
}

/// The run's AVs as ITS stations: its.av_station_id_base + the index in scenario.yaml's avs.
/// @throws std::invalid_argument naming v2x.yaml's keys when they overlap the RSU's id
inline world::StationNames stationNames(const common::V2xConfig& c, const map::Scenario& scenario) {
  std::vector<std::string> avs;
  for (const map::AvSpec& a : scenario.avs) avs.push_back(a.id);
  return world::StationNames(std::move(avs), c.its.av_station_id_base, c.its.rsu_station_id);
}

inline world::V2xReceiverParams receiverParams(const common::V2xConfig& c, const map::Scenario& scenario) {
  world::V2xReceiverParams p;
  p.clock = runClock(c);
  p.stations = stationNames(c, scenario);
  const auto& m = c.its.match;
  p.match.max_mean_distance = m.max_mean_distance;
  p.match.max_end_distance = m.max_end_distance;
  p.match.max_heading = m.max_heading;
  p.match.ambiguity_margin = m.ambiguity_margin;
  p.match.search_radius = m.search_radius;
  p.match.max_rotation = m.max_rotation;
  p.match.max_shift = m.max_shift;
  p.match.fit_iterations = m.fit_iterations;
  for (const auto& [name, v] : {std::pair<const char*, double>{"max_mean_distance", m.max_mean_distance},
                                {"max_end_distance", m.max_end_distance}, {"max_heading", m.max_heading},
                                {"search_radius", m.search_radius}, {"max_shift", m.max_shift}})
    if (!(v > 0.0)) throw std::invalid_argument(std::string("v2x.yaml its.match.") + name + " must be > 0");
  if (m.fit_iterations < 1) throw std::invalid_argument("v2x.yaml its.match.fit_iterations must be >= 1");
  if (!(m.max_rotation > 0.0 && m.max_rotation <= 45.0))
    throw std::invalid_argument("v2x.yaml its.match.max_rotation must be in (0, 45] [deg], got " + std::to_string(m.max_rotation));
  if (!(m.ambiguity_margin >= 0.0 && std::isfinite(m.ambiguity_margin)))
    throw std::invalid_argument("v2x.yaml its.match.ambiguity_margin must be >= 0 [m]");
  return p;
}

/// The RSU's ticket in the run's PKI.
constexpr const char* kRsuTicket = "rsu";

/// The run's PKI in `dir` (v2x::sec::ensurePki): the RSU's ticket and one per AV of the scenario,
/// made by the first node of the run that needs it. @throws std::invalid_argument for an empty
/// `dir` with security on, an AV named like the PKI's own files, a PKI without a station's ticket
inline void ensureRunPki(const common::V2xConfig& c, const map::Scenario& scenario, const std::string& dir) {
  if (dir.empty())
    throw std::invalid_argument("v2x.yaml security/enabled is true but ~pki_dir is empty (launch arg pki_dir: the run's "
                                "PKI folder, made if missing)");
  v2x::sec::PkiSpec spec;
  spec.hours = c.security.validity_hours;
  spec.utc_second_of_hour_at_zero = c.its.utc_second_of_hour_at_zero;
  spec.stations.push_back({kRsuTicket, true});
  for (const map::AvSpec& a : scenario.avs) {
    if (a.id == kRsuTicket || a.id == "root" || a.id == "aa" || a.id.find('/') != std::string::npos)
      throw std::invalid_argument("security: an AV may not be named '" + a.id + "' (a file of the run's PKI)");
    spec.stations.push_back({a.id, false});
  }
  v2x::sec::ensurePki(dir, spec);
}

/// Station `name`'s signer of the run's PKI (made if missing).
inline v2x::sec::Signer runSigner(const common::V2xConfig& c, const map::Scenario& scenario, const std::string& dir,
                                  const std::string& name) {
  ensureRunPki(c, scenario, dir);
  return v2x::sec::signerOf(dir, name, {c.security.certificate_interval, c.its.utc_second_of_hour_at_zero});
}

/// A receiver's verifier: the run's trust store with security on; with it off one that lets
/// everything through (secured frames read unverified, counted).
inline v2x::sec::FrameVerifier runVerifier(const common::V2xConfig& c, const map::Scenario& scenario, const std::string& dir) {
  const v2x::sec::Verifier::Params p{c.security.max_age, c.security.replay_window, c.its.utc_second_of_hour_at_zero};
  if (!c.security.enabled) return v2x::sec::FrameVerifier(v2x::sec::Verifier({}, {}, p), false);
  ensureRunPki(c, scenario, dir);
  const v2x::sec::TrustStore t = v2x::sec::readTrustStore(dir);
  v2x::sec::FrameVerifier v(v2x::sec::Verifier(t.roots, t.authorities, p), true);
  // Each ticket speaks for its own station only: the RSU's, an AV's (its.av_station_id_base + index).
  std::map<std::string, std::uint32_t> stations{{kRsuTicket, static_cast<std::uint32_t>(c.its.rsu_station_id)}};
  const world::StationNames names = stationNames(c, scenario);
  for (const map::AvSpec& a : scenario.avs) stations[a.id] = names.stationOf(a.id);
  v.bindStations(std::move(stations));
  return v;
}

}  // namespace nodes
}  // namespace coopdrive
