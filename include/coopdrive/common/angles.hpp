#pragma once
// Angles: the one wrap used everywhere (docs/architecture.md §5.11: no copies).

// STL
#include <cmath>

namespace coopdrive {
namespace common {

/// `a` wrapped to [-pi, pi] [rad].
inline double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

/// `a` shifted by whole turns to lie within pi of `near` [rad] (unwrapping).
inline double unwrapNear(double a, double near) { return near + wrapAngle(a - near); }

}  // namespace common
}  // namespace coopdrive
