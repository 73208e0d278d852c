#include "coopdrive/v2x/channel.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace coopdrive {
namespace v2x {

namespace {
[[noreturn]] void bad(const std::string& what, double value) {
  throw std::invalid_argument("[ChannelParams::validate] " + what + ": " + std::to_string(value));
}
constexpr double kTimeTolerance = 1e-9;  // [s] ROS time's resolution
}  // namespace

void ChannelParams::validate() const {
  if (!std::isfinite(range) || !(range > 0.0)) bad("range must be > 0 [m]", range);
  if (!std::isfinite(rsu_range)) bad("rsu_range must be finite [m] (<= 0: the RSU reaches everyone)", rsu_range);
  if (!std::isfinite(latency) || latency < 0.0) bad("latency must be >= 0 [s]", latency);
  if (!std::isfinite(jitter) || jitter < 0.0) bad("jitter must be >= 0 [s]", jitter);
  if (!(loss >= 0.0 && loss <= 1.0)) bad("loss must be in [0, 1]", loss);
  if (!(duplicate >= 0.0 && duplicate <= 1.0)) bad("duplicate must be in [0, 1]", duplicate);
  if (!std::isfinite(duplicate_delay) || duplicate_delay < 0.0) bad("duplicate_delay must be >= 0 [s]", duplicate_delay);
  if (!(reorder >= 0.0 && reorder <= 1.0)) bad("reorder must be in [0, 1]", reorder);
  if (!std::isfinite(reorder_delay) || !(reorder_delay > 0.0)) bad("reorder_delay must be > 0 [s]", reorder_delay);
  if (!(corrupt >= 0.0 && corrupt <= 1.0)) bad("corrupt must be in [0, 1]", corrupt);
}

Channel::Channel(const ChannelParams& params, std::vector<bool> active, std::vector<ChannelPoint> rsu_sites)
    : params_(params), active_(std::move(active)), rsu_sites_(std::move(rsu_sites)), rng_(params.seed) {
  params_.validate();
  if (params_.rsu_range > 0.0 && rsu_sites_.empty())
    throw std::invalid_argument("[Channel::Channel] rsu_range " + std::to_string(params_.rsu_range) +
                                " > 0 but no RSU site (the scenario's infrastructure signals)");
  for (const ChannelPoint& p : rsu_sites_)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("[Channel::Channel] RSU site not finite");
}

double Channel::uniform01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

bool Channel::inRange(const std::optional<ChannelPoint>& from, const std::optional<ChannelPoint>& to,
                      double range) const {
  if (!from || !to) return false;
  return std::hypot(from->x - to->x, from->y - to->y) <= range;
}

void Channel::submit(int sender, const std::vector<std::uint8_t>& data, double now,
                     const std::vector<std::optional<ChannelPoint>>& positions) {
  if (!std::isfinite(now)) throw std::invalid_argument("[Channel::submit] time not finite: " + std::to_string(now));
  counters_.received++;
  const bool from_rsu = sender == kRsu;
  const bool from_av = sender >= 0 && static_cast<std::size_t>(sender) < active_.size() &&
                       active_[static_cast<std::size_t>(sender)];
  if (!from_rsu && !from_av) {
    counters_.unknown_sender++;
    return;
  }
  auto positionOf = [&](std::size_t i) -> std::optional<ChannelPoint> {
    return i < positions.size() ? positions[i] : std::nullopt;
  };
  for (std::size_t r = 0; r < active_.size(); ++r) {
    if (!active_[r] || (from_av && r == static_cast<std::size_t>(sender))) continue;  // never back to the sender
    bool reached = false;
    if (from_av) {
      reached = inRange(positionOf(static_cast<std::size_t>(sender)), positionOf(r), params_.range);
    } else if (params_.rsu_range <= 0.0) {
      reached = true;  // the RSU reaches everyone, known position or not
    } else {
      for (const ChannelPoint& site : rsu_sites_) reached = reached || inRange(site, positionOf(r), params_.rsu_range);
    }
    if (!reached) {
      counters_.dropped_range++;
      continue;
    }
    // One loss draw per (datagram, receiver in range), then one jitter draw if
    // there is jitter: the draws depend on the inputs and the seed only.
    if (uniform01() < params_.loss) {
      counters_.dropped_loss++;
      continue;
    }
    double delay = params_.latency;
    if (params_.jitter > 0.0) delay += (2.0 * uniform01() - 1.0) * params_.jitter;
    // The faults, each drawn only when it is on.
    if (params_.reorder > 0.0 && uniform01() < params_.reorder) {
      delay += params_.reorder_delay;
      counters_.reordered++;
    }
    const double time = now + std::max(0.0, delay);
    Delivery d{r, sender, time, data};
    if (params_.corrupt > 0.0 && uniform01() < params_.corrupt && !d.data.empty()) {
      const std::size_t bit = static_cast<std::size_t>(uniform01() * 8.0 * static_cast<double>(d.data.size()));
      d.data[std::min(bit / 8, d.data.size() - 1)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      counters_.corrupted++;
    }
    if (params_.duplicate > 0.0 && uniform01() < params_.duplicate) {
      const double t2 = time + params_.duplicate_delay;
      queue_.emplace(t2, Delivery{r, sender, t2, d.data});
      counters_.duplicated++;
    }
    queue_.emplace(time, std::move(d));
  }
}

std::vector<Delivery> Channel::due(double now) {
  std::vector<Delivery> out;
  auto end = queue_.upper_bound(now + kTimeTolerance);
  for (auto it = queue_.begin(); it != end; ++it) out.push_back(std::move(it->second));
  queue_.erase(queue_.begin(), end);
  counters_.delivered += out.size();
  return out;
}

}  // namespace v2x
}  // namespace coopdrive
