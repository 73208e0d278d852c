#include "coopdrive/v2x/pcap.hpp"

#include <pcap/pcap.h>

// STL
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace v2x {

namespace {
constexpr std::size_t kEthernetHeader = 14;
constexpr int kSnapLength = 65535;
}  // namespace

struct PcapWriter::Impl {
  pcap_t* pcap = nullptr;
  pcap_dumper_t* dumper = nullptr;
};

PcapWriter::PcapWriter(const std::string& path, its::SpatClock clock) : impl_(new Impl), clock_(clock) {
  impl_->pcap = pcap_open_dead(DLT_EN10MB, kSnapLength);
  if (impl_->pcap == nullptr) throw std::runtime_error("pcap: cannot open a capture handle for " + path);
  impl_->dumper = pcap_dump_open(impl_->pcap, path.c_str());
  if (impl_->dumper == nullptr) {
    const std::string why = pcap_geterr(impl_->pcap);
    pcap_close(impl_->pcap);
    throw std::runtime_error("pcap: cannot write '" + path + "': " + why);
  }
}

PcapWriter::~PcapWriter() {
  if (impl_->dumper != nullptr) pcap_dump_close(impl_->dumper);
  if (impl_->pcap != nullptr) pcap_close(impl_->pcap);
}

void PcapWriter::write(const CapturedFrame& f) {
  std::vector<std::uint8_t> b(kEthernetHeader + f.data.size());
  for (int i = 0; i < 6; ++i) b[static_cast<std::size_t>(i)] = 0xFF;  // broadcast
  for (int i = 0; i < 6; ++i) b[static_cast<std::size_t>(6 + i)] = static_cast<std::uint8_t>(f.source_mac >> (8 * (5 - i)));
  b[12] = static_cast<std::uint8_t>(kEtherTypeGeoNetworking >> 8);
  b[13] = static_cast<std::uint8_t>(kEtherTypeGeoNetworking & 0xFF);
  std::copy(f.data.begin(), f.data.end(), b.begin() + kEthernetHeader);
  const double utc = static_cast<double>(kPcapEpoch) + clock_.utc_second_of_hour_at_zero + std::max(0.0, f.t);
  pcap_pkthdr h{};
  const double sec = std::floor(utc);
  h.ts.tv_sec = static_cast<time_t>(sec);
  h.ts.tv_usec = static_cast<suseconds_t>(std::min(999999.0, std::round((utc - sec) * 1e6)));
  h.caplen = h.len = static_cast<bpf_u_int32>(b.size());
  pcap_dump(reinterpret_cast<u_char*>(impl_->dumper), &h, b.data());
  written_++;
}

void PcapWriter::flush() { pcap_dump_flush(impl_->dumper); }

PcapContents readPcap(const std::string& path, its::SpatClock clock) {
  char err[PCAP_ERRBUF_SIZE] = {0};
  pcap_t* p = pcap_open_offline(path.c_str(), err);
  if (p == nullptr) throw std::runtime_error("cannot read pcap '" + path + "': " + err);
  if (pcap_datalink(p) != DLT_EN10MB) {
    const int link = pcap_datalink(p);
    pcap_close(p);
    throw std::runtime_error("pcap '" + path + "': link type " + std::to_string(link) +
                             ", not Ethernet (1): not a capture of GeoNetworking frames");
  }
  PcapContents out;
  pcap_pkthdr* h = nullptr;
  const u_char* data = nullptr;
  int rc = 0;
  while ((rc = pcap_next_ex(p, &h, &data)) == 1) {
    if (h->caplen < kEthernetHeader || h->caplen != h->len ||
        ((data[12] << 8) | data[13]) != kEtherTypeGeoNetworking) {
      out.skipped++;
      continue;
    }
    CapturedFrame f;
    f.t = static_cast<double>(h->ts.tv_sec - kPcapEpoch) + static_cast<double>(h->ts.tv_usec) * 1e-6 -
          clock.utc_second_of_hour_at_zero;
    for (int i = 0; i < 6; ++i) f.source_mac = (f.source_mac << 8) | data[6 + i];
    f.data.assign(data + kEthernetHeader, data + h->caplen);
    out.frames.push_back(std::move(f));
  }
  const std::string why = rc == PCAP_ERROR ? pcap_geterr(p) : "";
  pcap_close(p);
  if (rc == PCAP_ERROR) throw std::runtime_error("pcap '" + path + "': " + why);
  return out;
}

}  // namespace v2x
}  // namespace coopdrive
