#include "coopdrive/v2x/stepped_channel.hpp"

#include <cmath>

namespace coopdrive {
namespace v2x {

SteppedChannel::SteppedChannel(Channel channel, std::size_t av_slots, bool rsu_sends, Forger forge)
    : channel_(std::move(channel)), av_slots_(av_slots), rsu_sends_(rsu_sends), forge_(std::move(forge)) {}

StepAssembler& SteppedChannel::peer(int sender) { return peers_[sender]; }

void SteppedChannel::frame(int sender, const StepFrame& f) {
  if (peer(sender).add(f) == StepAssembler::Added::kLate) counters_.late++;
}

bool SteppedChannel::step(const WorldStep& s) {
  if (cur_ && std::llround(s.t * 1e6) <= std::llround(cur_->t * 1e6)) return false;
  prev_ = std::move(cur_);
  cur_ = s;
  released_ = false;
  return true;
}

std::optional<double> SteppedChannel::current() const {
  if (!cur_) return std::nullopt;
  return cur_->t;
}

std::vector<int> SteppedChannel::senders(const WorldStep& s) const {
  std::vector<int> out;
  if (rsu_sends_) out.push_back(Channel::kRsu);
  for (const auto& [i, p] : s.avs) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<int> SteppedChannel::waitingFor() const {
  std::vector<int> out;
  if (!cur_ || released_ || !prev_) return out;
  for (int s : senders(*prev_)) {
    const auto it = peers_.find(s);
    if (it == peers_.end() || !it->second.complete(prev_->t)) out.push_back(s);
  }
  return out;
}

std::vector<int> SteppedChannel::incomplete() const {
  std::vector<int> out;
  if (!prev_) return out;
  for (int s : waitingFor()) {
    const auto it = peers_.find(s);
    if (it != peers_.end() && it->second.ended(prev_->t)) out.push_back(s);
  }
  return out;
}

std::optional<StepRelease> SteppedChannel::release(bool force) {
  if (!cur_ || released_) return std::nullopt;
  if (prev_) {
    const std::vector<int> waiting = waitingFor();
    if (!waiting.empty() && !(force && incomplete().size() == waiting.size())) return std::nullopt;
    // The positions of step t: an AV not in the world then is out of range.
    std::vector<bool> known(av_slots_, false);
    for (const auto& [i, p] : prev_->avs)
      if (i < av_slots_) {
        channel_.setPosition(i, p);
        known[i] = true;
      }
    for (std::size_t i = 0; i < av_slots_; ++i)
      if (!known[i]) channel_.setPosition(i, std::nullopt);
    for (int s : senders(*prev_)) {
      StepAssembler& a = peer(s);
      const std::uint64_t lost_before = a.lost();
      for (const std::vector<std::uint8_t>& d : a.take(prev_->t)) {
        channel_.submit(s, d, prev_->t);
        if (s == Channel::kRsu && forge_)
          for (const std::vector<std::uint8_t>& forged : forge_(d, prev_->t)) channel_.submit(Channel::kRsu, forged, prev_->t);
      }
      counters_.lost += a.lost() - lost_before;
    }
  }
  StepRelease r;
  r.step = cur_->t;
  std::map<std::size_t, std::vector<std::vector<std::uint8_t>>> by;
  for (const auto& [i, p] : cur_->avs) by[i];
  for (Delivery& d : channel_.due(cur_->t)) {
    const auto it = by.find(d.receiver);
    if (it == by.end()) {
      counters_.receiver_gone++;
      continue;
    }
    it->second.push_back(std::move(d.data));
  }
  for (auto& [i, list] : by) r.receivers.emplace_back(i, std::move(list));
  released_ = true;
  counters_.steps++;
  last_ = r;
  return r;
}

}  // namespace v2x
}  // namespace coopdrive
