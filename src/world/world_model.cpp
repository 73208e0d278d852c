// placeholder: the world model core is written next (issue 9)
#include "coopdrive/world/world_model.hpp"
