// Data extraction: world model -> dmm::Snapshot (written with the dmm node).
#include "coopdrive/dmm/snapshot.hpp"
