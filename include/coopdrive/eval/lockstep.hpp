#pragma once

// The lockstep's bookkeeping (docs/architecture.md §2): which AV has answered
// for step t. The bridge steps SUMO from t only when every AV still driving
// has integrated its plant to t + dt.

// STL
#include <map>
#include <string>
#include <vector>

namespace coopdrive {
namespace eval {

class Lockstep {
 public:
  /// The AVs the run waits for. @throws std::invalid_argument for none or an id twice.
  explicit Lockstep(const std::vector<std::string>& avs);
  /// `av`'s plant has integrated to `stamp` [s] (an older stamp than one seen is ignored).
  /// @throws std::invalid_argument for an AV not in the run, or a non-finite stamp.
  void answer(const std::string& av, double stamp);
  /// `av` is out of the world (arrived): no longer waited for.
  void retire(const std::string& av);
  /// `av` has not entered the world yet (a later depart, or SUMO found no room):
  /// not waited for until join().
  void hold(const std::string& av);
  /// `av` entered the world: waited for from now on (its first answer is due
  /// for the next target). @throws std::invalid_argument for a retired AV.
  void join(const std::string& av);
  bool held(const std::string& av) const;
  bool retired(const std::string& av) const;
  /// Every AV in the world (joined, not retired) has answered for `target` [s] (within 1e-6 s).
  bool ready(double target) const;
  /// The AVs still driving that have not answered for `target`, in id order.
  std::vector<std::string> missing(double target) const;
  /// The newest stamp of `av`, < 0 before its first answer.
  double stamp(const std::string& av) const;
  /// No AV is driving any more, and none is still to come (held).
  bool allRetired() const;

 private:
  struct Av {
    double stamp = -1.0;
    bool answered = false, retired = false, held = false;
  };
  const Av& at(const std::string& av) const;
  std::map<std::string, Av> avs_;
};

}  // namespace eval
}  // namespace coopdrive
