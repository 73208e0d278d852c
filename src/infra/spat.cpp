#include "coopdrive/infra/spat.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace infra {

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

SignalPredictor::SignalPredictor(std::vector<PhaseBounds> phases, bool fixed_time, double tolerance)
    : phases_(std::move(phases)), fixed_(fixed_time), tolerance_(tolerance), history_(phases_.size()) {
  if (phases_.empty()) throw std::invalid_argument("[SignalPredictor] empty signal program");
  if (!(tolerance_ > 0.0)) throw std::invalid_argument("[SignalPredictor] tolerance must be > 0");
  for (const PhaseBounds& p : phases_)
    if (!(p.duration > 0.0) || !(p.min_dur >= 0.0) || !(p.max_dur >= p.min_dur))
      throw std::invalid_argument("[SignalPredictor] a phase needs duration > 0 and 0 <= minDur <= maxDur");
}

void SignalPredictor::observe(double t, int phase, double next_switch) {
  if (phase < 0 || phase >= static_cast<int>(phases_.size()))
    throw std::invalid_argument("[SignalPredictor::observe] phase " + std::to_string(phase) + " outside the program");
  if (phase != phase_) {
    if (phase_ >= 0 && start_known_) history_[static_cast<std::size_t>(phase_)].push_back(t - start_);
    start_known_ = phase_ >= 0;
    phase_ = phase;
    start_ = t;
  }
  now_ = t;
  next_switch_ = next_switch;
}

const std::vector<double>& SignalPredictor::history(int i) const { return history_.at(static_cast<std::size_t>(i)); }

SignalPredictor::Estimate SignalPredictor::estimate(int i, bool current) const {
  const PhaseBounds& p = phases_[static_cast<std::size_t>(i)];
  const double elapsed = current ? now_ - start_ : 0.0;
  if (fixed_) {
    const double rem = current ? std::max(0.0, next_switch_ - now_) : p.duration;
    return {rem, rem, rem, 1.0};
  }
  const double lo = p.min_dur, hi = std::max(p.max_dur, p.min_dur);
  // The first phase of the run may have started before we saw it: its elapsed
  // time is unknown, so only the bounds from now on are certain.
  const double e = current && !start_known_ ? 0.0 : elapsed;
  const std::vector<double>& h = history_[static_cast<std::size_t>(i)];
  double likely = h.empty() ? p.duration : median(h);
  double conf = 0.0;
  if (hi <= lo) {
    conf = 1.0;
  } else if (!h.empty()) {
    const auto near = std::count_if(h.begin(), h.end(), [&](double d) { return std::abs(d - likely) <= tolerance_; });
    const double n = static_cast<double>(h.size());
    conf = static_cast<double>(near) / n * n / (n + 2.0);
  }
  likely = std::clamp(likely, lo, hi);
  const double min_rem = std::max(0.0, lo - e), max_rem = std::max(0.0, hi - e);
  const double likely_rem = std::clamp(likely - e, min_rem, max_rem);
  return {min_rem, likely_rem, max_rem, conf};
}

std::pair<int, double> fixedTimePhaseAt(const map::SignalProgram& p, double t) {
  double cycle = 0.0;
  for (const auto& ph : p.phases) cycle += ph.duration;
  if (p.phases.empty() || !(cycle > 0.0)) throw std::invalid_argument("[fixedTimePhaseAt] program '" + p.id + "' has no cycle");
  const double c0 = std::floor((t - 1e-6) / cycle) * cycle;
  double end = c0;
  for (std::size_t i = 0; i < p.phases.size(); ++i) {
    end += p.phases[i].duration;
    if (t <= end + 1e-6) return {static_cast<int>(i), end};
  }
  return {0, c0 + cycle + p.phases[0].duration};
}

LinkTiming SignalPredictor::linkTiming(int link) const { return linkTimings(link, 1).front(); }

std::vector<LinkTiming> SignalPredictor::linkTimings(int link, int count) const {
  if (phase_ < 0) throw std::invalid_argument("[SignalPredictor::linkTiming] no phase observed yet");
  if (count < 1) throw std::invalid_argument("[SignalPredictor::linkTimings] count must be >= 1");
  const int n = static_cast<int>(phases_.size());
  for (const PhaseBounds& p : phases_)
    if (link < 0 || link >= static_cast<int>(p.state.size()))
      throw std::invalid_argument("[SignalPredictor::linkTiming] link index " + std::to_string(link) + " beyond the state");
  auto kindOf = [&](int i) {
    return signalPhase(phases_[static_cast<std::size_t>(i)].state[static_cast<std::size_t>(link)]);
  };
  std::vector<LinkTiming> out;
  double mn = 0.0, lk = 0.0, mx = 0.0, conf = 1.0;
  int i = phase_;
  bool current = true;
  for (int s = 0; s < count; ++s) {
    const v2x::SignalPhase kind = kindOf(i);
    LinkTiming t;
    t.phase = kind;
    for (int k = 0; k < n; ++k) {  // at most one cycle: a link that never changes ends after a cycle
      const Estimate est = estimate(i, current);
      current = false;
      mn += est.min_rem;
      lk += est.likely_rem;
      mx += est.max_rem;
      conf *= est.confidence;
      i = (i + 1) % n;
      if (kindOf(i) != kind) break;
    }
    t.min_end = now_ + mn;
    t.likely_end = now_ + lk;
    t.max_end = now_ + mx;
    t.confidence = conf;
    out.push_back(t);
  }
  return out;
}

SignalTiming SignalPredictor::robustTiming(int link) const {
  if (phase_ < 0) throw std::invalid_argument("[SignalPredictor::robustTiming] no phase observed yet");
  SignalTiming t;
  t.now = now_;
  t.current_phase = phase_;
  const int n = static_cast<int>(phases_.size());
  for (int i = 0; i < n; ++i) {
    const PhaseBounds& p = phases_[static_cast<std::size_t>(i)];
    if (link < 0 || link >= static_cast<int>(p.state.size()))
      throw std::invalid_argument("[SignalPredictor::robustTiming] link index " + std::to_string(link) + " beyond the state");
    const bool green = signalPhase(p.state[static_cast<std::size_t>(link)]) == v2x::SignalPhase::kGreen;
    auto robust = [&](const Estimate& e) {
      return green ? e.likely_rem + (1.0 - e.confidence) * (e.max_rem - e.likely_rem)
                   : e.likely_rem - (1.0 - e.confidence) * (e.likely_rem - e.min_rem);
    };
    // The current phase: its rest sets the next switch; a whole one is used
    // when the cycle comes round to it again.
    if (i == phase_) t.next_switch = now_ + robust(estimate(i, true));
    t.phases.push_back({std::max(robust(estimate(i, false)), 1e-3), p.state});
  }
  return t;
}

double plannedGreenStart(double min_end, double likely_end, double max_end, double confidence) {
  const double c = std::clamp(confidence, 0.0, 1.0);
  const double lk = std::clamp(likely_end, min_end, std::max(min_end, max_end));
  return lk - (1.0 - c) * (lk - min_end);
}

}  // namespace infra
}  // namespace coopdrive
