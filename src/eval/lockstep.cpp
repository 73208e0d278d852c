#include "coopdrive/eval/lockstep.hpp"

// STL
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace eval {

namespace {
constexpr double kStampTolerance = 1e-6;  // [s]
}

Lockstep::Lockstep(const std::vector<std::string>& avs) {
  if (avs.empty()) throw std::invalid_argument("[eval::Lockstep] no AV to wait for");
  for (const std::string& id : avs)
    if (!avs_.emplace(id, Av{}).second) throw std::invalid_argument("[eval::Lockstep] AV '" + id + "' given twice");
}

const Lockstep::Av& Lockstep::at(const std::string& av) const {
  const auto it = avs_.find(av);
  if (it == avs_.end()) throw std::invalid_argument("[eval::Lockstep] AV '" + av + "' is not in this run");
  return it->second;
}

void Lockstep::answer(const std::string& av, double stamp) {
  if (!std::isfinite(stamp)) throw std::invalid_argument("[eval::Lockstep::answer] non-finite stamp from '" + av + "'");
  Av& a = const_cast<Av&>(at(av));
  if (a.answered && stamp < a.stamp) return;
  a.stamp = stamp;
  a.answered = true;
}

void Lockstep::retire(const std::string& av) { const_cast<Av&>(at(av)).retired = true; }
void Lockstep::hold(const std::string& av) { const_cast<Av&>(at(av)).held = true; }
void Lockstep::join(const std::string& av) {
  Av& a = const_cast<Av&>(at(av));
  if (a.retired) throw std::invalid_argument("[eval::Lockstep::join] '" + av + "' has retired");
  a.held = false;
}
bool Lockstep::held(const std::string& av) const { return at(av).held; }
bool Lockstep::retired(const std::string& av) const { return at(av).retired; }
double Lockstep::stamp(const std::string& av) const { return at(av).answered ? at(av).stamp : -1.0; }

bool Lockstep::ready(double target) const { return missing(target).empty(); }

std::vector<std::string> Lockstep::missing(double target) const {
  std::vector<std::string> out;
  for (const auto& [id, a] : avs_)
    if (!a.retired && !a.held && (!a.answered || a.stamp < target - kStampTolerance)) out.push_back(id);
  return out;
}

bool Lockstep::allRetired() const {
  for (const auto& [id, a] : avs_)
    if (!a.retired) return false;  // a held AV is still to come
  return true;
}

}  // namespace eval
}  // namespace coopdrive
