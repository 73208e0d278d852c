#include "coopdrive/v2x/stepped_channel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace v2x {

SteppedChannel::SteppedChannel(Channel channel, std::size_t av_slots, bool rsu_sends, double dt, Forger forge)
    : channel_(std::move(channel)), av_slots_(av_slots), rsu_sends_(rsu_sends), dt_(dt), forge_(std::move(forge)) {
  if (!(dt_ > 0.0) || !std::isfinite(dt_)) throw std::invalid_argument("[SteppedChannel] dt must be > 0 [s]");
}

StepAssembler& SteppedChannel::peer(int sender) { return peers_[sender]; }

void SteppedChannel::frame(int sender, const StepFrame& f) {
  if (peer(sender).add(f) == StepAssembler::Added::kLate) counters_.late++;
}

bool SteppedChannel::step(const WorldStep& s) {
  if (last_step_ && std::llround(s.t * 1e6) <= std::llround(*last_step_ * 1e6)) return false;
  std::set<std::size_t> world;
  std::vector<std::size_t> joined;
  for (const auto& [i, p] : s.avs) {
    world.insert(i);
    if (last_step_ && !world_.count(i)) joined.push_back(i);
  }
  world_ = world;
  if (!joined.empty()) {
    const long long key = std::llround(s.t * 1e6);
    if (last_ && std::llround(last_->step * 1e6) >= key) {  // t's release is out: again, with them
      for (std::size_t i : joined) last_->receivers.emplace_back(i, std::vector<std::vector<std::uint8_t>>{});
      std::sort(last_->receivers.begin(), last_->receivers.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      again_ = true;
    } else {
      joining_[key] = joined;
    }
  }
  if (!last_step_) first_ = s;
  last_step_ = s.t;
  sending_.push_back(s);
  return true;
}

std::optional<double> SteppedChannel::current() const { return last_step_; }

std::vector<int> SteppedChannel::senders(const WorldStep& s) const {
  std::vector<int> out;
  if (rsu_sends_) out.push_back(Channel::kRsu);
  for (const auto& [i, p] : s.avs) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<int> SteppedChannel::waitingFor() const {
  std::vector<int> out;
  if (first_ || sending_.empty()) return out;
  const WorldStep& w = sending_.front();
  for (int s : senders(w)) {
    const auto it = peers_.find(s);
    if (it == peers_.end() || !it->second.complete(w.t)) out.push_back(s);
  }
  return out;
}

std::vector<int> SteppedChannel::incomplete() const {
  std::vector<int> out;
  if (sending_.empty()) return out;
  for (int s : waitingFor()) {
    const auto it = peers_.find(s);
    if (it != peers_.end() && it->second.ended(sending_.front().t)) out.push_back(s);
  }
  return out;
}

StepRelease SteppedChannel::deliver(double t, const WorldStep& receivers) {
  StepRelease r;
  r.step = t;
  std::map<std::size_t, std::vector<std::vector<std::uint8_t>>> by;
  for (const auto& [i, p] : receivers.avs) by[i];
  if (const auto j = joining_.find(std::llround(t * 1e6)); j != joining_.end()) {
    for (std::size_t i : j->second) by[i];  // new in the world at t: nothing was sent to it
    joining_.erase(j);
  }
  for (Delivery& d : channel_.due(t)) {
    const auto it = by.find(d.receiver);
    if (it == by.end()) {
      counters_.receiver_gone++;
      continue;
    }
    // The receiving radio's FCS check: a corrupted frame reaches the AV as an empty datagram (its
    // place in the step kept, so the step stays complete), which it counts as bad_fcs.
    if (d.fcsOk()) {
      it->second.push_back(std::move(d.data));
    } else {
      it->second.emplace_back();
      counters_.bad_fcs++;
    }
  }
  for (auto& [i, list] : by) r.receivers.emplace_back(i, std::move(list));
  counters_.steps++;
  last_ = r;
  return r;
}

std::optional<StepRelease> SteppedChannel::release(bool force) {
  if (first_) {  // nothing was sent before the first step
    const WorldStep w = *first_;
    first_.reset();
    return deliver(w.t, w);
  }
  if (again_) {
    again_ = false;
    return last_;
  }
  if (sending_.empty()) return std::nullopt;
  const std::vector<int> waiting = waitingFor();
  if (!waiting.empty() && !(force && incomplete().size() == waiting.size())) return std::nullopt;
  const WorldStep w = sending_.front();
  sending_.pop_front();
  // The positions of step t: an AV not in the world then is out of range.
  std::vector<bool> known(av_slots_, false);
  for (const auto& [i, p] : w.avs)
    if (i < av_slots_) {
      channel_.setPosition(i, p);
      known[i] = true;
    }
  for (std::size_t i = 0; i < av_slots_; ++i)
    if (!known[i]) channel_.setPosition(i, std::nullopt);
  for (int s : senders(w)) {
    StepAssembler& a = peer(s);
    const std::uint64_t lost_before = a.lost();
    for (const std::vector<std::uint8_t>& d : a.take(w.t)) {
      channel_.submit(s, d, w.t);
      if (s == Channel::kRsu && forge_)
        for (const std::vector<std::uint8_t>& forged : forge_(d, w.t)) channel_.submit(Channel::kRsu, forged, w.t);
    }
    counters_.lost += a.lost() - lost_before;
  }
  // Step t + dt, to the AVs in the world at t (one that arrives meanwhile reads nothing more).
  return deliver(std::round((w.t + dt_) * 1e9) * 1e-9, w);
}

}  // namespace v2x
}  // namespace coopdrive
