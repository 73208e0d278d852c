#pragma once
// The nodes' names for the run's UDP port block (coopdrive/v2x/ports.hpp) and
// an AV's place in the scenario (coopdrive/map/scenario.hpp).
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/ports.hpp"

namespace coopdrive {
namespace nodes {
using map::avIndex;
using v2x::V2xPorts;
}  // namespace nodes
}  // namespace coopdrive
