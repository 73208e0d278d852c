#pragma once
// Lockstep helper: keeps the latest message of N streams and fires once per
// stamp when all carry the same stamp (duplicates from republishing ignored),
// and, with a gate, when the feedback of the step before is in too (a stream
// joined at stamp t - dt: the gate says whether it has reached the stamp that
// fired last; call retry() when it arrives). docs/architecture.md §2.3.
// The lockstep chain is sumo_bridge -> (vehicle_state, objects) -> dmm ->
// manoeuvre -> tactical_decision -> ocp_request -> trajectory_planner: each
// node fires on the stamp all its inputs share, so one more node in the
// chain changes nothing in what runs when.
#include <cmath>
#include <functional>
#include <tuple>
#include <utility>

#include <boost/shared_ptr.hpp>

namespace coopdrive {
namespace nodes {

template <class... Ms>
class StampSync {
 public:
  using Callback = std::function<void(const Ms&...)>;
  explicit StampSync(Callback cb) : cb_(std::move(cb)) {}
  /// Called when all streams carry again the stamp that fired last (the
  /// bridge republishing a step for a late subscriber): a node offers its
  /// last output again, so the chain behind it gets the step too.
  void onRepeat(std::function<void()> f) { repeat_ = std::move(f); }
  /// What the cycle at a new stamp also waits for (given the stamp that fired last, -1 before the first).
  void gate(std::function<bool(double last)> g) { gate_ = std::move(g); }
  /// A gated input arrived: fire if everything else was waiting for it.
  void retry() { fire(std::index_sequence_for<Ms...>{}); }
  /// The stamp that fired last (-1 before the first).
  double last() const { return last_; }
  /// The latest message of stream I.
  template <std::size_t I>
  void on(const boost::shared_ptr<const std::tuple_element_t<I, std::tuple<Ms...>>>& m) {
    std::get<I>(latest_) = m;
    fire(std::index_sequence_for<Ms...>{});
  }
  // The two-stream names (the planner's and older code's).
  template <class M>
  void onA(const boost::shared_ptr<const M>& m) { on<0>(m); }
  template <class M>
  void onB(const boost::shared_ptr<const M>& m) { on<1>(m); }

 private:
  template <std::size_t... I>
  void fire(std::index_sequence<I...>) {
    if (!(std::get<I>(latest_) && ...)) return;
    const double t = std::get<0>(latest_)->header.stamp.toSec();
    if (!((std::abs(t - std::get<I>(latest_)->header.stamp.toSec()) <= 1e-6) && ...)) return;
    if (t <= last_) {
      if (std::abs(t - last_) <= 1e-6 && repeat_) repeat_();
      return;
    }
    if (gate_ && !gate_(last_)) return;
    last_ = t;
    cb_(*std::get<I>(latest_)...);
  }
  Callback cb_;
  std::function<void()> repeat_;
  std::function<bool(double)> gate_;
  std::tuple<boost::shared_ptr<const Ms>...> latest_;
  double last_ = -1.0;
};

}  // namespace nodes
}  // namespace coopdrive
