// its_codec: the stack's ETSI ITS UPER codec (include/coopdrive/v2x/uper.hpp) on the command
// line, for the interoperability tests against decoders the project did not write (pycrate).
//
//   its_codec random <type> [--seed S] [--count N]   N random values (root values inside every
//                                                    constraint): "<UPER hex>\t<JER>" per line
//   its_codec decode <type>                          UPER hex per line on stdin: its JER, or
//                                                    "error: <what>" (a line that does not decode)
//   its_codec encode-check <type>                    "<hex>\t..." lines on stdin: re-encodes each
//                                                    decoded value, prints "same" or "differs"
// Types: cam, spatem, mapem (UPER); ieee1609dot2data, certificate (COER, include/coopdrive/v2x/oer.hpp).
// Exit 0; 2 for a bad command line.
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/ieee1609dot2.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace {
namespace uper = coopdrive::v2x::uper;
namespace its = coopdrive::v2x::its;

std::string hex(const std::vector<std::uint8_t>& b) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (std::uint8_t x : b) {
    s += d[x >> 4];
    s += d[x & 15];
  }
  return s;
}

bool unhex(const std::string& s, std::vector<std::uint8_t>& out) {
  out.clear();
  if (s.size() % 2) return false;
  auto nib = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < s.size(); i += 2) {
    const int a = nib(s[i]), b = nib(s[i + 1]);
    if (a < 0 || b < 0) return false;
    out.push_back(static_cast<std::uint8_t>(a * 16 + b));
  }
  return true;
}

/// The codec of a type: UPER (ETSI ITS), or COER (IEEE 1609.2).
struct Uper {
  template <class T> static std::vector<std::uint8_t> encode(const T& v) { return uper::encode(v); }
  template <class T> static T decode(const std::vector<std::uint8_t>& b) { return uper::decode<T>(b); }
};
struct Coer {
  template <class T> static std::vector<std::uint8_t> encode(const T& v) { return coopdrive::v2x::oer::encode(v); }
  template <class T> static T decode(const std::vector<std::uint8_t>& b) { return coopdrive::v2x::oer::decode<T>(b); }
};

template <class T, class Codec = Uper>
int run(const std::string& cmd, std::uint64_t seed, int count) {
  if (cmd == "random") {
    for (int i = 0; i < count; ++i) {
      const T v = uper::random<T>(seed + static_cast<std::uint64_t>(i));
      std::cout << hex(Codec::encode(v)) << '\t' << uper::toJer(v) << '\n';
    }
    return 0;
  }
  std::string line;
  std::vector<std::uint8_t> bytes;
  while (std::getline(std::cin, line)) {
    const std::string h = line.substr(0, line.find('\t'));
    if (!unhex(h, bytes)) {
      std::cout << "error: not hex\n";
      continue;
    }
    try {
      const T v = Codec::template decode<T>(bytes);
      if (cmd == "decode")
        std::cout << uper::toJer(v) << '\n';
      else
        std::cout << (Codec::encode(v) == bytes ? "same" : "differs") << '\n';
    } catch (const uper::DecodeError& e) {
      std::cout << "error: " << e.what() << '\n';
    }
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: its_codec random|decode|encode-check cam|spatem|mapem|ieee1609dot2data|certificate [--seed S] [--count N]";
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << usage << '\n';
    return 0;
  }
  if (argc < 3) {
    std::cerr << usage << '\n';
    return 2;
  }
  const std::string cmd = argv[1], type = argv[2];
  std::uint64_t seed = 1;
  int count = 200;
  for (int i = 3; i + 1 < argc + 1; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--seed") {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (i + 1 < argc && a == "--count") {
      count = std::atoi(argv[++i]);
    } else {
      std::cerr << "its_codec: unknown argument '" << a << "'\n" << usage << '\n';
      return 2;
    }
  }
  if (cmd != "random" && cmd != "decode" && cmd != "encode-check") {
    std::cerr << "its_codec: unknown command '" << cmd << "'\n" << usage << '\n';
    return 2;
  }
  if (type == "cam") return run<its::Cam>(cmd, seed, count);
  if (type == "spatem") return run<its::Spatem>(cmd, seed, count);
  if (type == "mapem") return run<its::Mapem>(cmd, seed, count);
  namespace sec = coopdrive::v2x::sec;
  if (type == "ieee1609dot2data") return run<sec::Ieee1609Dot2Data, Coer>(cmd, seed, count);
  if (type == "certificate") return run<sec::Certificate, Coer>(cmd, seed, count);
  std::cerr << "its_codec: unknown type '" << type << "' (cam, spatem, mapem, ieee1609dot2data, certificate)\n";
  return 2;
}
