#include "coopdrive/v2x/oer.hpp"

namespace coopdrive {
namespace v2x {
namespace oer {

int unsignedOctets(std::uint64_t v) {
  int n = 1;
  while (n < 8 && (v >> (8 * n)) != 0) ++n;
  return n;
}

int signedOctets(std::int64_t v) {
  int n = 1;
  while (n < 8) {
    const std::int64_t lo = -(std::int64_t{1} << (8 * n - 1)), hi = (std::int64_t{1} << (8 * n - 1)) - 1;
    if (v >= lo && v <= hi) break;
    ++n;
  }
  return n;
}

// X.696 8.6: below 128 the length in one octet; else 0x80 | the count of its octets, then it.
void Writer::length(std::size_t n) {
  if (n < 128) {
    out_.push_back(static_cast<std::uint8_t>(n));
    return;
  }
  const int k = unsignedOctets(n);
  out_.push_back(static_cast<std::uint8_t>(0x80u | static_cast<unsigned>(k)));
  number(n, k);
}

std::uint8_t Reader::octet() {
  if (pos_ >= size_) throw DecodeError("the frame ends early");
  return data_[pos_++];
}

std::uint64_t Reader::number(int n) {
  if (n < 0 || static_cast<std::size_t>(n) > remaining()) throw DecodeError("the frame ends inside a number");
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | data_[pos_++];
  return v;
}

std::size_t Reader::length() {
  const std::uint8_t first = octet();
  std::size_t n = first;
  if (first & 0x80u) {
    const int k = first & 0x7F;
    if (k == 0 || k > 4) throw DecodeError("a length of " + std::to_string(k) + " octets");
    n = static_cast<std::size_t>(number(k));
    if (n < 128) throw DecodeError("a length in the long form below 128 (COER: the short form)");
  }
  if (n > remaining()) throw DecodeError("a length of " + std::to_string(n) + " beyond the frame");
  return n;
}

void Reader::skip(std::size_t n) {
  if (n > remaining()) throw DecodeError("the frame ends early");
  pos_ += n;
}

// X.696 10.3-10.4: a length and the minimal octets (unsigned for a lower bound >= 0).
void Encoder::variable(std::int64_t v, bool as_unsigned) {
  const int n = as_unsigned ? unsignedOctets(static_cast<std::uint64_t>(v)) : signedOctets(v);
  w_.length(static_cast<std::size_t>(n));
  w_.number(static_cast<std::uint64_t>(v), n);
}

void Encoder::preamble(const std::vector<bool>& bits) {
  if (bits.empty()) return;
  std::vector<std::uint8_t> pre((bits.size() + 7) / 8, 0);
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (bits[i]) pre[i / 8] |= static_cast<std::uint8_t>(0x80u >> (i % 8));
  w_.octets(pre);
}

std::int64_t Decoder::variable(bool as_unsigned) {
  const std::size_t n = r_.length();
  if (n == 0 || n > 8) fail("has an integer of " + std::to_string(n) + " octets");
  const std::uint64_t u = r_.number(static_cast<int>(n));
  // COER: the fewest octets (X.696 10.3, 10.4)
  if (n > 1) {
    const unsigned first = static_cast<unsigned>(u >> (8 * (n - 1))) & 0xFFu;
    const bool next_high = ((u >> (8 * (n - 1) - 1)) & 1u) != 0;
    if (as_unsigned ? first == 0 : (first == 0x00 && !next_high) || (first == 0xFF && next_high))
      fail("has an integer in more octets than it needs (COER)");
  }
  if (as_unsigned) {
    if (u > static_cast<std::uint64_t>(INT64_MAX)) fail("is beyond 63 bits");
    return static_cast<std::int64_t>(u);
  }
  return signExtend(u, static_cast<int>(n));
}

// X.696 16.4-16.5: the additions' presence bitmap as a BIT STRING with its length, then each
// present addition as an open type: skipped, bounded by the frame.
void Decoder::skipExtensions() {
  const std::size_t len = r_.length();
  if (len < 2) fail("has an empty extension bitmap");
  const std::uint8_t unused = r_.octet();
  if (unused > 7) fail("has an extension bitmap with " + std::to_string(unused) + " unused bits");
  const std::size_t octets = len - 1, n = octets * 8 - unused;
  std::vector<std::uint8_t> bitmap(r_.here(), r_.here() + octets);
  r_.skip(octets);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(bitmap[i / 8] & (0x80u >> (i % 8)))) continue;
    const std::size_t m = r_.length();
    r_.skip(m);
    skipped_++;
  }
}

}  // namespace oer
}  // namespace v2x
}  // namespace coopdrive
