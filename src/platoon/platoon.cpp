// Placeholder until the platoon logic lands (this commit only sets up the build).
#include "coopdrive/platoon/platoon.hpp"
