#pragma once
// Lockstep helper: keeps the latest message of two streams and fires once per
// stamp when both carry the same stamp (duplicates from republishing ignored).
#include <cmath>
#include <functional>

#include <boost/shared_ptr.hpp>

namespace coopdrive {
namespace nodes {

template <class A, class B>
class StampSync {
 public:
  using Callback = std::function<void(const A&, const B&)>;
  explicit StampSync(Callback cb) : cb_(std::move(cb)) {}
  void onA(const boost::shared_ptr<const A>& a) {
    a_ = a;
    fire();
  }
  void onB(const boost::shared_ptr<const B>& b) {
    b_ = b;
    fire();
  }

 private:
  void fire() {
    if (!a_ || !b_) return;
    const double t = a_->header.stamp.toSec();
    if (std::abs(t - b_->header.stamp.toSec()) > 1e-6 || t <= last_) return;
    last_ = t;
    cb_(*a_, *b_);
  }
  Callback cb_;
  boost::shared_ptr<const A> a_;
  boost::shared_ptr<const B> b_;
  double last_ = -1.0;
};

}  // namespace nodes
}  // namespace coopdrive
