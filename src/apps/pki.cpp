// coopdrive_pki: the stack's small PKI on the command line (issue 22, docs/security.md).
//
//   coopdrive_pki init <dir> --stations rsu,av1,av2 [--hours H] [--utc0 S]
//       a root CA, an authorization authority and one authorization ticket per station into
//       <dir> (created; it must not hold a PKI yet): <name>.cert (COER) and <name>.key.pem (the
//       private key, 0600) for root, aa and every station, and trust.txt (the trust store: the
//       root and the AA). A station named rsu* gets SPATEM, MAPEM and MAVEN's LAM (10174); any other
//       (an AV) CA and MAVEN's. Valid from an hour before simulation time 0 for H hours (48).
//   coopdrive_pki show <file.cert>
//       its JER and HashedId8
// Keys never go into the repository: a run makes its PKI in its own folder.
// Exit 0; 1 for a file it cannot read or write; 2 for a bad command line.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/pki.hpp"
#include "coopdrive/v2x/sec/secured.hpp"

namespace {
namespace sec = coopdrive::v2x::sec;
namespace oer = coopdrive::v2x::oer;
namespace uper = coopdrive::v2x::uper;

const char* kUsage =
    "usage: coopdrive_pki init <dir> --stations NAME[,NAME...] [--hours H] [--utc0 S]\n"
    "       coopdrive_pki show <file.cert>";

sec::Certificate readCert(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  try {
    return oer::decode<sec::Certificate>(b);
  } catch (const uper::DecodeError& e) {
    throw std::runtime_error(path + " is not a COER certificate: " + e.what());
  }
}

int init(const std::string& dir, const std::vector<std::string>& stations, int hours, double utc0) {
  sec::PkiSpec spec{{}, hours, utc0};
  for (const std::string& s : stations) spec.stations.push_back({s, s.rfind("rsu", 0) == 0});  // rsu*: an RSU
  sec::makePki(dir, spec);
  std::cout << "coopdrive_pki: " << dir << ": root, aa and " << stations.size() << " tickets, valid " << hours
            << " h from an hour before simulation time 0\n";
  return 0;
}

int show(const std::string& path) {
  const sec::Certificate c = readCert(path);
  std::cout << uper::toJer(c) << "\nHashedId8 " << sec::toHex(sec::hashedId8(c).bytes) << '\n';
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kUsage << '\n';
    return 0;
  }
  try {
    const std::string cmd = argc >= 2 ? argv[1] : "";
    if (cmd == "show" && argc == 3) return show(argv[2]);
    if (cmd == "init" && argc >= 3) {
      std::vector<std::string> stations;
      int hours = 48;
      double utc0 = 0.0;
      for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--stations" && i + 1 < argc) {
          std::stringstream ss(argv[++i]);
          for (std::string s; std::getline(ss, s, ',');) stations.push_back(s);
        } else if (a == "--hours" && i + 1 < argc) {
          hours = std::atoi(argv[++i]);
        } else if (a == "--utc0" && i + 1 < argc) {
          utc0 = std::atof(argv[++i]);
        } else {
          std::cerr << "coopdrive_pki: unknown argument '" << a << "'\n" << kUsage << '\n';
          return 2;
        }
      }
      if (stations.empty() || hours < 1 || hours > 65535) {
        std::cerr << "coopdrive_pki: --stations is required and --hours must be 1..65535\n" << kUsage << '\n';
        return 2;
      }
      return init(argv[2], stations, hours, utc0);
    }
    std::cerr << kUsage << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "coopdrive_pki: " << e.what() << '\n';
    return 1;
  }
}
