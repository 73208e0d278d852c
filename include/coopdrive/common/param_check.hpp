#pragma once
// The one parameter check of the cores' Params::validate() (docs/architecture.md
// §5.4): a value that breaks its rule, or is not finite, is an error naming the
// parameter set, the field, the rule and the value.
//
//   const common::ParamCheck check("SpeedParams");
//   check(max_lateral_accel > 0.0, "max_lateral_accel", "must be > 0", max_lateral_accel);
//   -> "[SpeedParams::validate] max_lateral_accel must be > 0, got -1.000000"

// STL
#include <cmath>
#include <stdexcept>
#include <string>

namespace coopdrive {
namespace common {

class ParamCheck {
 public:
  explicit ParamCheck(std::string params) : params_(std::move(params)) {}
  /// @throws std::invalid_argument unless `ok` and `value` is finite.
  void operator()(bool ok, const std::string& field, const std::string& rule, double value) const {
    if (ok && std::isfinite(value)) return;
    throw std::invalid_argument("[" + params_ + "::validate] " + field + " " + rule + ", got " +
                                std::to_string(value));
  }

 private:
  std::string params_;
};

}  // namespace common
}  // namespace coopdrive
