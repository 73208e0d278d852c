#include "coopdrive/v2x/channel.hpp"

#include <zlib.h>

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

// ------------------------------------------------------------ SpatialGrid
SpatialGrid::SpatialGrid(double cell) : cell_(cell) {
  if (!std::isfinite(cell) || !(cell > 0.0))
    throw std::invalid_argument("[SpatialGrid] cell must be > 0 [m]: " + std::to_string(cell));
}

long SpatialGrid::coord(double v) const {
  // Clamped to 32 bits: a farther AV shares an edge cell, which costs checks, never a receiver.
  constexpr double kLimit = 2147483647.0;
  return static_cast<long>(std::clamp(std::floor(v / cell_), -kLimit, kLimit));
}

SpatialGrid::Key SpatialGrid::key(long cx, long cy) const {
  return static_cast<Key>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
                          static_cast<std::uint32_t>(cy));
}

void SpatialGrid::set(std::size_t i, const std::optional<ChannelPoint>& p) {
  if (i >= pos_.size()) {
    pos_.resize(i + 1);
    key_.resize(i + 1, 0);
  }
  const std::optional<ChannelPoint> q =
      p && std::isfinite(p->x) && std::isfinite(p->y) ? p : std::optional<ChannelPoint>{};
  const std::optional<Key> k = q ? std::optional<Key>(key(coord(q->x), coord(q->y))) : std::nullopt;
  if (pos_[i] && (!k || *k != key_[i])) {  // leaves its cell
    std::vector<std::size_t>& c = cells_[key_[i]];
    c.erase(std::find(c.begin(), c.end(), i));
    if (c.empty()) cells_.erase(key_[i]);
    --known_;
  }
  if (k && (!pos_[i] || *k != key_[i])) {  // enters one
    cells_[*k].push_back(i);
    ++known_;
  }
  pos_[i] = q;
  if (k) key_[i] = *k;
}

std::optional<ChannelPoint> SpatialGrid::position(std::size_t i) const {
  return i < pos_.size() ? pos_[i] : std::nullopt;
}

template <class F>
bool SpatialGrid::visit(const ChannelPoint& c, double radius, F f) const {
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !(radius >= 0.0)) return false;
  const long x0 = coord(c.x - radius), x1 = coord(c.x + radius);
  const long y0 = coord(c.y - radius), y1 = coord(c.y + radius);
  const double span = (static_cast<double>(x1 - x0) + 1.0) * (static_cast<double>(y1 - y0) + 1.0);
  // A radius of up to one cell covers at most 3 x 3 cells: look them up. A far
  // larger one over a few occupied cells walks the occupied ones.
  if (span > 9.0 && span > static_cast<double>(cells_.size())) {
    for (const auto& [k, members] : cells_)
      for (std::size_t i : members)
        if (f(i)) return true;
    return false;
  }
  for (long cx = x0; cx <= x1; ++cx)
    for (long cy = y0; cy <= y1; ++cy) {
      const auto it = cells_.find(key(cx, cy));
      if (it == cells_.end()) continue;
      for (std::size_t i : it->second)
        if (f(i)) return true;
    }
  return false;
}

std::vector<std::size_t> SpatialGrid::within(const ChannelPoint& c, double radius, std::uint64_t* checked) const {
  std::vector<std::size_t> out;
  visit(c, radius, [&](std::size_t i) {
    if (checked) ++*checked;
    if (std::hypot(pos_[i]->x - c.x, pos_[i]->y - c.y) <= radius) out.push_back(i);
    return false;
  });
  std::sort(out.begin(), out.end());
  return out;
}

bool SpatialGrid::any(const ChannelPoint& c, double radius, std::uint64_t* checked) const {
  return visit(c, radius, [&](std::size_t i) {
    if (checked) ++*checked;
    return std::hypot(pos_[i]->x - c.x, pos_[i]->y - c.y) <= radius;
  });
}

// ---------------------------------------------------------------- Channel
Channel::Channel(const ChannelParams& params, std::vector<bool> active, std::vector<ChannelPoint> rsu_sites)
    : params_(params), active_(std::move(active)), rsu_sites_(std::move(rsu_sites)),
      grid_((params.validate(), params.range)), site_grid_(params.rsu_range > 0.0 ? params.rsu_range : params.range),
      rng_(params.seed) {
  if (params_.rsu_range > 0.0 && rsu_sites_.empty())
    throw std::invalid_argument("[Channel::Channel] rsu_range " + std::to_string(params_.rsu_range) +
                                " > 0 but no RSU site (the scenario's infrastructure signals)");
  for (std::size_t k = 0; k < rsu_sites_.size(); ++k) {
    const ChannelPoint& p = rsu_sites_[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("[Channel::Channel] RSU site not finite");
    site_grid_.set(k, p);
  }
  active_count_ = static_cast<std::size_t>(std::count(active_.begin(), active_.end(), true));
}

double Channel::uniform01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

void Channel::setPosition(std::size_t i, const std::optional<ChannelPoint>& p) {
  if (i < active_.size() && active_[i]) grid_.set(i, p);  // only active AVs receive: only they are indexed
}

void Channel::submit(int sender, const std::vector<std::uint8_t>& data, double now,
                     const std::vector<std::optional<ChannelPoint>>& positions) {
  for (std::size_t i = 0; i < active_.size(); ++i)
    setPosition(i, i < positions.size() ? positions[i] : std::nullopt);
  submit(sender, data, now);
}

void Channel::submit(int sender, const std::vector<std::uint8_t>& data, double now) {
  if (!std::isfinite(now)) throw std::invalid_argument("[Channel::submit] time not finite: " + std::to_string(now));
  counters_.received++;
  const bool from_rsu = sender == kRsu;
  const bool from_av = sender >= 0 && static_cast<std::size_t>(sender) < active_.size() &&
                       active_[static_cast<std::size_t>(sender)];
  if (!from_rsu && !from_av) {
    counters_.unknown_sender++;
    return;
  }
  // The receivers in range, ascending (the draws below go in index order, as
  // a scan over every AV would make them).
  std::vector<std::size_t> reached;
  if (from_av) {
    const std::size_t s = static_cast<std::size_t>(sender);
    if (const auto p = grid_.position(s)) {
      reached = grid_.within(*p, params_.range, &counters_.range_checks);
      reached.erase(std::remove(reached.begin(), reached.end(), s), reached.end());  // never back to the sender
    }
  } else if (params_.rsu_range <= 0.0) {
    for (std::size_t r = 0; r < active_.size(); ++r)
      if (active_[r]) reached.push_back(r);  // the RSU reaches everyone, known position or not
  } else {
    // Each AV with a position: is a site within rsu_range (the sites' grid: the
    // ones in its 3 x 3 cells)? N small lookups, whatever the number of sites.
    for (std::size_t r = 0; r < active_.size(); ++r) {
      if (!active_[r]) continue;
      const auto p = grid_.position(r);
      if (p && site_grid_.any(*p, params_.rsu_range, &counters_.range_checks)) reached.push_back(r);
    }
  }
  const std::size_t candidates = from_av ? active_count_ - 1 : active_count_;
  counters_.dropped_range += candidates - reached.size();
  for (std::size_t r : reached) schedule(r, sender, data, now);
}

std::uint32_t frameCheck(const std::vector<std::uint8_t>& data) {
  return static_cast<std::uint32_t>(crc32(0L, data.data(), static_cast<uInt>(data.size())));
}
bool Delivery::fcsOk() const { return frameCheck(data) == fcs; }

void Channel::schedule(std::size_t r, int sender, const std::vector<std::uint8_t>& data, double now) {
  // One loss draw per (datagram, receiver in range), then one jitter draw if
  // there is jitter: the draws depend on the inputs and the seed only.
  if (uniform01() < params_.loss) {
    counters_.dropped_loss++;
    return;
  }
  double delay = params_.latency;
  if (params_.jitter > 0.0) delay += (2.0 * uniform01() - 1.0) * params_.jitter;
  // The faults, each drawn only when it is on.
  if (params_.reorder > 0.0 && uniform01() < params_.reorder) {
    delay += params_.reorder_delay;
    counters_.reordered++;
  }
  const double time = now + std::max(0.0, delay);
  Delivery d{r, sender, time, data, frameCheck(data)};
  if (params_.corrupt > 0.0 && uniform01() < params_.corrupt && !d.data.empty()) {
    const std::size_t bit = static_cast<std::size_t>(uniform01() * 8.0 * static_cast<double>(d.data.size()));
    d.data[std::min(bit / 8, d.data.size() - 1)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    counters_.corrupted++;
  }
  if (params_.duplicate > 0.0 && uniform01() < params_.duplicate) {
    const double t2 = time + params_.duplicate_delay;
    queue_.emplace(t2, Delivery{r, sender, t2, d.data, d.fcs});
    counters_.duplicated++;
  }
  queue_.emplace(time, std::move(d));
  counters_.scheduled++;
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
