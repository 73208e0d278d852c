#pragma once
// A run's PKI folder (issue 22, docs/security.md): a root CA, an authorization authority and
// one authorization ticket per station, as coopdrive_pki init writes it:
//   root.cert / root.key.pem, aa.cert / aa.key.pem, <station>.cert / <station>.key.pem (keys
//   0600), trust.txt (the trust store: the root and the AA).
// An RSU's ticket may sign SPATEM, MAPEM and MAVEN's LAM; an AV's CA and MAVEN's awareness and
// platoon messages. Keys never go into the repository: a run makes its PKI in its own folder.
// ROS-free.

// STL
#include <string>
#include <vector>

namespace coopdrive {
namespace v2x {
namespace sec {

struct PkiStation {
  std::string name;  ///< the ticket's name and files (not "root" or "aa", no '/')
  bool rsu = false;  ///< an RSU's permissions, else an AV's
};

struct PkiSpec {
  std::vector<PkiStation> stations;
  int hours = 48;                     ///< validity [h] from an hour before simulation time 0 (1..65535)
  double utc_second_of_hour_at_zero = 0.0;
};

/// Writes a new PKI into `dir` (created, mode 0700). @throws std::invalid_argument for a bad spec
/// or a folder that already holds a PKI, std::runtime_error for a file it cannot write
void makePki(const std::string& dir, const PkiSpec& spec);

/// The run's PKI in `dir`: used as it is if it holds one (trust.txt) with a ticket for every
/// station, else made. Safe when several processes of a run start at once: the PKI is made in a
/// folder of its own and renamed into place, and whoever loses the race uses the winner's.
/// @return true if this call made it
/// @throws std::invalid_argument naming a station without a ticket in an existing PKI
bool ensurePki(const std::string& dir, const PkiSpec& spec);

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
