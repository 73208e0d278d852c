#include "coopdrive/sumo/sumo_session.hpp"

#include "coopdrive/common/angles.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

// SUMO
#include <unistd.h>

#include <libsumo/libtraci.h>

namespace coopdrive {
namespace sumo {

namespace {

// SUMO's signal bits (TraCI/Vehicle Signalling): 1 right blinker, 2 left blinker.
constexpr int kBlinkerRight = 1, kBlinkerLeft = 2;
int turnSignal(int bits) {
  const bool left = (bits & kBlinkerLeft) != 0, right = (bits & kBlinkerRight) != 0;
  return left == right ? 0 : (left ? 1 : 2);  // both: hazard lights, no direction
}

// SUMO angle: degrees, 0 = north, clockwise. ENU yaw: radians, 0 = east, counter-clockwise.
double sumoAngle(double yaw) { return 90.0 - yaw * 180.0 / M_PI; }
double enuYaw(double angle_deg) { return common::wrapAngle((90.0 - angle_deg) * M_PI / 180.0); }

// The session's SUMO error log (one SUMO per process: libtraci has one connection).
std::string g_error_log;

/// The "Error: ..." lines of a SUMO error log, joined by "; " (at most 5).
std::string errorLines(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream f(path);
  std::string line, out;
  int n = 0;
  while (std::getline(f, line) && n < 5)
    if (line.rfind("Error:", 0) == 0) {
      out += (out.empty() ? "" : "; ") + line;
      ++n;
    }
  return out;
}

/// A lost connection names SUMO's own error (from its error log) when there is one.
std::string lost(const char* what, const char* e) {
  const std::string sumo = errorLines(g_error_log);
  if (!sumo.empty()) return std::string("[SumoSession] ") + what + ": SUMO quit: " + sumo;
  return std::string("[SumoSession] ") + what + ": SUMO connection lost: " + e;
}

template <class F>
auto traci(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw std::runtime_error(std::string("[SumoSession] ") + what + ": " + e.what());
  } catch (const libsumo::FatalTraCIError& e) {
    throw std::runtime_error(lost(what, e.what()));
  } catch (const std::exception& e) {  // tcpip::SocketException when SUMO died
    throw std::runtime_error(lost(what, e.what()));
  }
}

/// SUMO warnings that drop or move demand: the scenario is broken (issue 11).
const char* const kDemandWarnings[] = {
    "should be sorted by departure time", "Invalid departPos", "Invalid departLane", "Invalid departSpeed",
    "will not be able to depart",         "No connection between", "has no valid route", "is not known",
    "Invalid arrivalPos",                 "could not be inserted",
};

}  // namespace

void SessionParams::validate() const {
  if (binary.empty()) throw std::invalid_argument("[SessionParams::validate] binary must not be empty");
  if (config_file.empty()) throw std::invalid_argument("[SessionParams::validate] config_file must not be empty");
  if (!(step_length > 0.0)) throw std::invalid_argument("[SessionParams::validate] step_length must be > 0");
  if (port != -1 && (port < 1 || port > 65535))
    throw std::invalid_argument("[SessionParams::validate] port must be -1 (any free) or 1..65535");
}

std::string sumoBinary(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* home = std::getenv("SUMO_HOME");
  if (home == nullptr || *home == '\0') return name;
  const std::string path = std::string(home) + "/bin/" + name;
  return ::access(path.c_str(), X_OK) == 0 ? path : name;
}

SumoSession::SumoSession(const SessionParams& params) : p_(params) {
  p_.validate();
  std::vector<std::string> cmd = {sumoBinary(p_.binary), "-c", p_.config_file, "--step-length", std::to_string(p_.step_length),
                                  "--seed", std::to_string(p_.seed), "--no-step-log", "true",
                                  "--collision.action", "warn", "--collision.check-junctions", "true"};
  cmd.insert(cmd.end(), p_.extra_args.begin(), p_.extra_args.end());
  if (!p_.error_log.empty()) {
    std::ofstream(p_.error_log, std::ios::trunc);  // this run's only
    cmd.insert(cmd.end(), {"--error-log", p_.error_log});
  }
  g_error_log = p_.error_log;
  // A SUMO that quits on a bad file leaves libtraci retrying its connection:
  // check what can be checked first, and keep the retries short.
  if (!std::ifstream(p_.config_file))
    throw std::runtime_error("[SumoSession] cannot read SUMO config '" + p_.config_file + "'");
  constexpr int kRetries = 20;  // [s] one connection attempt per second while SUMO starts
  traci("start", [&] { return libtraci::Simulation::start(cmd, p_.port, kRetries); });
  open_ = true;
}

SumoSession::~SumoSession() {
  if (!open_) return;
  try {
    libtraci::Simulation::close();
  } catch (...) {  // closing a dead connection: nothing left to do
  }
}

void SumoSession::addEgo(const EgoSpec& ego) {
  traci("addEgo", [&] {
    const std::string route = "coopdrive_route_" + ego.id, type = "coopdrive_type_" + ego.id;
    libtraci::Route::add(route, ego.route);
    libtraci::VehicleType::copy("DEFAULT_VEHTYPE", type);
    libtraci::VehicleType::setLength(type, ego.length);
    libtraci::VehicleType::setWidth(type, ego.width);
    const libsumo::TraCIColor color(ego.color.r, ego.color.g, ego.color.b, ego.color.a);
    libtraci::VehicleType::setColor(type, color);
    // SUMO inserts it by its own rule (a free gap at the depart position), at
    // depart_time or at the first step after it where there is room.
    std::ostringstream depart, pos;
    depart.precision(17);
    pos.precision(17);
    if (ego.depart_time >= 0.0) depart << ego.depart_time; else depart << "now";
    if (ego.depart_pos_word.empty()) pos << ego.depart_pos; else pos << ego.depart_pos_word;
    libtraci::Vehicle::add(ego.id, route, type, depart.str(), std::to_string(ego.depart_lane), pos.str(),
                           std::to_string(ego.depart_speed));
    // The vehicle's own colour too: sumo-gui's default scheme ("given vehicle/type/route
    // color") shows it whatever vTypes the scenario's additional files define.
    libtraci::Vehicle::setColor(ego.id, color);
    libtraci::Vehicle::setSpeedMode(ego.id, 0);
    libtraci::Vehicle::setLaneChangeMode(ego.id, 0);
    return 0;
  });
  egos_.push_back(ego);
}

void SumoSession::moveEgo(const std::string& id, double x, double y, double yaw, double speed) {
  const auto it = std::find_if(egos_.begin(), egos_.end(), [&](const EgoSpec& e) { return e.id == id; });
  if (it == egos_.end()) throw std::invalid_argument("[SumoSession::moveEgo] unknown ego '" + id + "'");
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw) || !std::isfinite(speed))
    throw std::invalid_argument("[SumoSession::moveEgo] non-finite state for '" + id + "'");
  // SUMO places a vehicle by its front bumper.
  const double fx = x + it->front_offset * std::cos(yaw), fy = y + it->front_offset * std::sin(yaw);
  traci("moveEgo", [&] {
    // keepRoute 1: SUMO maps the pose onto the nearest lane of the AV's own route (internal
    // junction lanes included), so its collision and SSM checks always see it on a lane;
    // free placement (2) lost the lane inside junctions for seconds.
    libtraci::Vehicle::moveToXY(id, "", -1, fx, fy, sumoAngle(yaw), 1);
    libtraci::Vehicle::setSpeed(id, std::max(0.0, speed));
    return 0;
  });
}

void SumoSession::removeEgo(const std::string& id) {
  const auto it = std::find_if(egos_.begin(), egos_.end(), [&](const EgoSpec& e) { return e.id == id; });
  if (it == egos_.end()) throw std::invalid_argument("[SumoSession::removeEgo] unknown ego '" + id + "'");
  egos_.erase(it);
  const auto sub = context_range_.find(id);
  const bool present = hasVehicle(id);
  traci("removeEgo", [&] {
    // Its context subscription first: SUMO quits on one of a vehicle it no longer knows.
    if (sub != context_range_.end() && present)
      libtraci::Vehicle::unsubscribeContext(id, libsumo::CMD_GET_VEHICLE_VARIABLE, sub->second);
    if (present) libtraci::Vehicle::remove(id, libsumo::REMOVE_ARRIVED);
    return 0;
  });
  if (sub != context_range_.end()) context_range_.erase(sub);
}

std::vector<std::string> demandWarnings(const std::string& error_log, std::streamoff from, std::streamoff* read_to) {
  std::vector<std::string> out;
  if (read_to != nullptr) *read_to = from;
  if (error_log.empty()) return out;
  std::ifstream f(error_log);
  if (!f) return out;
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if (size <= from) return out;
  f.seekg(from);
  std::string line;
  std::streamoff consumed = from;
  while (std::getline(f, line)) {
    if (f.eof()) break;  // a line SUMO is still writing: read it next time
    consumed += static_cast<std::streamoff>(line.size()) + 1;
    for (const char* w : kDemandWarnings)
      if (line.find(w) != std::string::npos) {
        out.push_back(line);
        break;
      }
  }
  if (read_to != nullptr) *read_to = consumed;
  return out;
}

std::vector<std::string> SumoSession::demandWarnings() {
  return sumo::demandWarnings(p_.error_log, error_log_read_, &error_log_read_);
}

std::string SumoSession::sumoErrors() const { return errorLines(p_.error_log); }

void SumoSession::step() {
  traci("step", [&] {
    if (!holds_.empty()) {
      const double now = libtraci::Simulation::getTime();
      const auto ids = libtraci::Vehicle::getIDList();
      for (auto it = holds_.begin(); it != holds_.end();) {
        if (now + 1e-9 < it->due) {
          ++it;
          continue;
        }
        const bool present = std::find(ids.begin(), ids.end(), it->id) != ids.end();
        if (present && !it->restore) {
          // The last slowDown step is done: hold the target from this step on, the
          // speed mode still without the decel limit (this step's last bit of the ramp).
          libtraci::Vehicle::setSpeed(it->id, it->speed);
          it->restore = true;
          it->due = now + p_.step_length;
          ++it;
          continue;
        }
        if (present) libtraci::Vehicle::setSpeedMode(it->id, it->speed_mode);
        saved_speed_mode_.erase(it->id);
        it = holds_.erase(it);
      }
    }
    if (!blinkers_.empty()) {
      const double now = libtraci::Simulation::getTime();
      const auto ids = libtraci::Vehicle::getIDList();
      for (auto it = blinkers_.begin(); it != blinkers_.end();) {
        if (now + 1e-9 >= it->until || std::find(ids.begin(), ids.end(), it->id) == ids.end()) {
          it = blinkers_.erase(it);  // over (or the vehicle left): SUMO's own signals again
          continue;
        }
        libtraci::Vehicle::setSignals(it->id, it->signals);
        ++it;
      }
    }
    libtraci::Simulation::step();
    return 0;
  });
}

void SumoSession::runUntil(double time) {
  if (!std::isfinite(time)) throw std::invalid_argument("[SumoSession::runUntil] non-finite time");
  traci("runUntil", [&] {
    if (libtraci::Simulation::getTime() + 1e-9 < time) libtraci::Simulation::step(time);
    return 0;
  });
}

double SumoSession::time() const {
  return traci("time", [&] { return libtraci::Simulation::getTime(); });
}

bool SumoSession::hasVehicle(const std::string& id) const {
  return traci("hasVehicle", [&] {
    const auto ids = libtraci::Vehicle::getIDList();
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  });
}

std::vector<VehicleInfo> SumoSession::vehiclesNear(double x, double y, double range,
                                                   const std::vector<std::string>& exclude) const {
  return traci("vehiclesNear", [&] {
    std::vector<VehicleInfo> out;
    for (const std::string& id : libtraci::Vehicle::getIDList()) {
      if (std::find(exclude.begin(), exclude.end(), id) != exclude.end()) continue;
      const libsumo::TraCIPosition p = libtraci::Vehicle::getPosition(id);
      VehicleInfo v;
      v.id = id;
      v.yaw = enuYaw(libtraci::Vehicle::getAngle(id));
      v.length = libtraci::Vehicle::getLength(id);
      v.width = libtraci::Vehicle::getWidth(id);
      v.x = p.x - 0.5 * v.length * std::cos(v.yaw);
      v.y = p.y - 0.5 * v.length * std::sin(v.yaw);
      if (std::hypot(v.x - x, v.y - y) > range) continue;
      v.speed = libtraci::Vehicle::getSpeed(id);
      v.accel = libtraci::Vehicle::getAcceleration(id);
      v.lane_id = libtraci::Vehicle::getLaneID(id);
      v.turn_signal = turnSignal(libtraci::Vehicle::getSignals(id));
      out.push_back(std::move(v));
    }
    std::sort(out.begin(), out.end(), [](const VehicleInfo& a, const VehicleInfo& b) { return a.id < b.id; });
    return out;
  });
}

void SumoSession::subscribeSurroundings(const std::string& ego, double range) {
  context_range_[ego] = range;
  traci("subscribeSurroundings", [&] {
    libtraci::Vehicle::subscribeContext(ego, libsumo::CMD_GET_VEHICLE_VARIABLE, range,
                                        {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_LENGTH,
                                         libsumo::VAR_WIDTH, libsumo::VAR_SPEED, libsumo::VAR_ACCELERATION,
                                         libsumo::VAR_LANE_ID, libsumo::VAR_SIGNALS});
    return 0;
  });
}

std::vector<VehicleInfo> SumoSession::surroundings(const std::string& ego, bool include_ego) const {
  return traci("surroundings", [&] {
    std::vector<VehicleInfo> out;
    const libsumo::SubscriptionResults res = libtraci::Vehicle::getContextSubscriptionResults(ego);
    auto num = [](const libsumo::TraCIResults& r, int var) {
      const auto it = r.find(var);
      const auto* d = it == r.end() ? nullptr : dynamic_cast<const libsumo::TraCIDouble*>(it->second.get());
      if (d == nullptr) throw libsumo::TraCIException("context subscription lacks variable " + std::to_string(var));
      return d->value;
    };
    for (const auto& [id, r] : res) {
      if (id == ego && !include_ego) continue;
      const auto pit = r.find(libsumo::VAR_POSITION);
      const auto* pos = pit == r.end() ? nullptr : dynamic_cast<const libsumo::TraCIPosition*>(pit->second.get());
      const auto lit = r.find(libsumo::VAR_LANE_ID);
      const auto* lane = lit == r.end() ? nullptr : dynamic_cast<const libsumo::TraCIString*>(lit->second.get());
      if (pos == nullptr || lane == nullptr) throw libsumo::TraCIException("context subscription lacks position/lane");
      VehicleInfo v;
      v.id = id;
      v.yaw = enuYaw(num(r, libsumo::VAR_ANGLE));
      v.length = num(r, libsumo::VAR_LENGTH);
      v.width = num(r, libsumo::VAR_WIDTH);
      v.x = pos->x - 0.5 * v.length * std::cos(v.yaw);
      v.y = pos->y - 0.5 * v.length * std::sin(v.yaw);
      v.speed = num(r, libsumo::VAR_SPEED);
      v.accel = num(r, libsumo::VAR_ACCELERATION);
      v.lane_id = lane->value;
      const auto sit = r.find(libsumo::VAR_SIGNALS);
      const auto* sig = sit == r.end() ? nullptr : dynamic_cast<const libsumo::TraCIInt*>(sit->second.get());
      if (sig == nullptr) throw libsumo::TraCIException("context subscription lacks the signals");
      v.turn_signal = turnSignal(sig->value);
      out.push_back(std::move(v));
    }
    std::sort(out.begin(), out.end(), [](const VehicleInfo& a, const VehicleInfo& b) { return a.id < b.id; });
    return out;
  });
}

std::vector<SignalInfo> SumoSession::signals() const {
  return traci("signals", [&] {
    std::vector<SignalInfo> out;
    for (const std::string& id : libtraci::TrafficLight::getIDList())
      out.push_back({id, libtraci::TrafficLight::getRedYellowGreenState(id), libtraci::TrafficLight::getPhase(id),
                     libtraci::TrafficLight::getNextSwitch(id)});
    return out;
  });
}

std::vector<std::string> SumoSession::collisions() const {
  return traci("collisions", [&] { return libtraci::Simulation::getCollidingVehiclesIDList(); });
}

std::vector<std::pair<std::string, std::string>> SumoSession::collisionPairs() const {
  return traci("collisionPairs", [&] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const libsumo::TraCICollision& c : libtraci::Simulation::getCollisions()) out.emplace_back(c.collider, c.victim);
    if (!out.empty()) return out;
    // libtraci 1.15's getCollisions() came back empty for a junction collision that SUMO logged
    // and getCollidingVehiclesIDList() listed (maps/junction_contact): pair each listed vehicle
    // with the nearest other listed one.
    const std::vector<std::string> ids = libtraci::Simulation::getCollidingVehiclesIDList();
    const auto vehicles = libtraci::Vehicle::getIDList();
    std::vector<std::pair<std::string, libsumo::TraCIPosition>> at;
    for (const std::string& id : ids)
      if (std::find(vehicles.begin(), vehicles.end(), id) != vehicles.end())
        at.emplace_back(id, libtraci::Vehicle::getPosition(id));
    for (std::size_t i = 0; i < at.size(); ++i) {
      std::size_t best = at.size();
      double best_d = 0.0;
      for (std::size_t j = 0; j < at.size(); ++j) {
        if (j == i || at[j].first == at[i].first) continue;
        const double d = std::hypot(at[j].second.x - at[i].second.x, at[j].second.y - at[i].second.y);
        if (best == at.size() || d < best_d) {
          best = j;
          best_d = d;
        }
      }
      if (best < at.size() && at[i].first < at[best].first) out.emplace_back(at[i].first, at[best].first);
      if (best < at.size() && at[best].first < at[i].first) out.emplace_back(at[best].first, at[i].first);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  });
}

void SumoSession::requireVehicle(const char* what, const std::string& id) const {
  if (!hasVehicle(id))
    throw std::runtime_error(std::string("[SumoSession::") + what + "] vehicle '" + id +
                             "' is not in the network (not departed yet, or already arrived)");
}

double SumoSession::vehicleSpeed(const std::string& id) const {
  requireVehicle("vehicleSpeed", id);
  return traci("vehicleSpeed", [&] { return libtraci::Vehicle::getSpeed(id); });
}

std::pair<std::string, double> SumoSession::lanePosition(const std::string& id) const {
  requireVehicle("lanePosition", id);
  return traci("lanePosition", [&] {
    return std::make_pair(libtraci::Vehicle::getLaneID(id), libtraci::Vehicle::getLanePosition(id));
  });
}

std::vector<LaneOccupant> SumoSession::laneOccupants(const std::string& lane_id) const {
  return traci("laneOccupants", [&] {
    std::vector<LaneOccupant> out;
    for (const std::string& v : libtraci::Lane::getLastStepVehicleIDs(lane_id))
      out.push_back({libtraci::Vehicle::getLanePosition(v), libtraci::Vehicle::getLength(v),
                     libtraci::Vehicle::getMinGap(v)});
    return out;
  });
}

double SumoSession::egoMinGap() const {
  return traci("egoMinGap", [&] { return libtraci::VehicleType::getMinGap("DEFAULT_VEHTYPE"); });
}

std::optional<double> freeDepartPos(std::vector<LaneOccupant> occupants, double lane_length, double length,
                                    double min_gap) {
  if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("[freeDepartPos] length must be > 0");
  if (!(min_gap >= 0.0) || !std::isfinite(min_gap)) throw std::invalid_argument("[freeDepartPos] min_gap must be >= 0");
  for (const LaneOccupant& o : occupants)
    if (!std::isfinite(o.front) || !std::isfinite(o.length) || !std::isfinite(o.min_gap))
      throw std::invalid_argument("[freeDepartPos] non-finite occupant");
  std::sort(occupants.begin(), occupants.end(), [](const LaneOccupant& a, const LaneOccupant& b) { return a.front < b.front; });
  std::optional<double> best;
  double best_room = -1.0;
  double lo = length;  // the lowest front: the body on the lane, behind it only what is below
  auto consider = [&](double hi) {
    if (hi >= lo && hi - lo > best_room) {
      best_room = hi - lo;
      best = 0.5 * (lo + hi);
    }
  };
  for (const LaneOccupant& o : occupants) {
    consider(o.front - o.length - min_gap);           // behind it, min_gap to its rear
    lo = std::max(lo, o.front + o.min_gap + length);  // ahead of it, its min_gap to the AV's rear
  }
  consider(lane_length);
  return best;
}

void SumoSession::changeSpeed(const std::string& id, double speed, double rate) {
  if (!(speed >= 0.0) || !std::isfinite(speed))
    throw std::invalid_argument("[SumoSession::changeSpeed] speed must be >= 0");
  if (!(rate > 0.0) || !std::isfinite(rate)) throw std::invalid_argument("[SumoSession::changeSpeed] rate must be > 0");
  requireVehicle("changeSpeed", id);
  traci("changeSpeed", [&] {
    const double dt = p_.step_length;
    const double now = libtraci::Simulation::getTime();
    const double v0 = libtraci::Vehicle::getSpeed(id);
    // The mode to restore: the one before the first change still pending.
    auto saved = saved_speed_mode_.find(id);
    if (saved == saved_speed_mode_.end()) saved = saved_speed_mode_.emplace(id, libtraci::Vehicle::getSpeedMode(id)).first;
    // Speed mode bits: 0 safe speed, 1 max accel, 2 max decel, 3 right of way, 4 red light.
    libtraci::Vehicle::setSpeedMode(id, 0b11001);
    // slowDown reaches its speed one step after `duration` (measured in SUMO 1.15:
    // rate = |dv| / (duration + dt)) and then hands the car back to Krauss, which
    // accelerated it again for a step: setSpeed takes over at now + duration.
    const double duration = std::max(dt, std::abs(v0 - speed) / rate - dt);
    libtraci::Vehicle::slowDown(id, speed, duration);
    holds_.erase(std::remove_if(holds_.begin(), holds_.end(), [&](const SpeedHold& h) { return h.id == id; }),
                 holds_.end());
    holds_.push_back({id, now + duration, speed, saved->second, false});
    return 0;
  });
}

void SumoSession::changeLane(const std::string& id, int index, double duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("[SumoSession::changeLane] duration must be > 0");
  requireVehicle("changeLane", id);
  traci("changeLane", [&] {
    const std::string edge = libtraci::Vehicle::getRoadID(id);
    if (!edge.empty() && edge[0] != ':') {  // inside a junction: SUMO applies it on the next edge
      const int lanes = libtraci::Edge::getLaneNumber(edge);
      if (index < 0 || index >= lanes)
        throw libsumo::TraCIException("vehicle '" + id + "' is on edge '" + edge + "' with " + std::to_string(lanes) +
                                      " lanes: no lane index " + std::to_string(index));
    }
    libtraci::Vehicle::changeLane(id, index, duration);
    return 0;
  });
}

void SumoSession::resumeVehicle(const std::string& id) {
  requireVehicle("resumeVehicle", id);
  traci("resumeVehicle", [&] {
    libtraci::Vehicle::setSpeed(id, -1.0);
    const auto saved = saved_speed_mode_.find(id);
    if (saved != saved_speed_mode_.end()) {
      libtraci::Vehicle::setSpeedMode(id, saved->second);
      saved_speed_mode_.erase(saved);
    }
    holds_.erase(std::remove_if(holds_.begin(), holds_.end(), [&](const SpeedHold& h) { return h.id == id; }),
                 holds_.end());
    return 0;
  });
}

void SumoSession::driveReckless(const std::string& id, double speed) {
  if (!(speed > 0.0) || !std::isfinite(speed))
    throw std::invalid_argument("[SumoSession::driveReckless] speed must be > 0");
  requireVehicle("driveReckless", id);
  traci("driveReckless", [&] {
    if (!saved_speed_mode_.count(id)) saved_speed_mode_.emplace(id, libtraci::Vehicle::getSpeedMode(id));
    holds_.erase(std::remove_if(holds_.begin(), holds_.end(), [&](const SpeedHold& h) { return h.id == id; }),
                 holds_.end());
    libtraci::Vehicle::setSpeedMode(id, 0);
    libtraci::Vehicle::setSpeed(id, speed);
    return 0;
  });
}

void SumoSession::setTurnSignal(const std::string& id, bool left, double duration) {
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw std::invalid_argument("[SumoSession::setTurnSignal] duration must be > 0");
  requireVehicle("setTurnSignal", id);
  traci("setTurnSignal", [&] {
    const int bits = left ? kBlinkerLeft : kBlinkerRight;
    blinkers_.erase(std::remove_if(blinkers_.begin(), blinkers_.end(), [&](const Blinker& b) { return b.id == id; }),
                    blinkers_.end());
    blinkers_.push_back({id, bits, libtraci::Simulation::getTime() + duration});
    return 0;
  });
}

Rgba SumoSession::vehicleColor(const std::string& id) const {
  requireVehicle("vehicleColor", id);
  return traci("vehicleColor", [&] {
    const libsumo::TraCIColor c = libtraci::Vehicle::getColor(id);
    return Rgba{c.r, c.g, c.b, c.a};
  });
}

void SumoSession::trackInGui(const std::string& id, double zoom) {
  if (!(zoom > 0.0) || !std::isfinite(zoom)) throw std::invalid_argument("[SumoSession::trackInGui] zoom must be > 0");
  requireVehicle("trackInGui", id);
  traci("trackInGui", [&] {
    libtraci::GUI::trackVehicle("View #0", id);
    libtraci::GUI::setZoom("View #0", zoom);
    return 0;
  });
}

int SumoSession::expectedVehicles() const {
  return traci("expectedVehicles", [&] { return libtraci::Simulation::getMinExpectedNumber(); });
}

}  // namespace sumo
}  // namespace coopdrive
