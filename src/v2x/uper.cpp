#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace v2x {
namespace uper {

void BitWriter::put(std::uint64_t value, int n) {
  for (int i = n - 1; i >= 0; --i) {
    if (bits_ % 8 == 0) bytes_.push_back(0);
    if ((value >> i) & 1u) bytes_.back() |= static_cast<std::uint8_t>(0x80u >> (bits_ % 8));
    ++bits_;
  }
}

void BitWriter::putBytes(const std::vector<std::uint8_t>& bytes) {
  for (std::uint8_t b : bytes) put(b, 8);
}

std::uint64_t BitReader::get(int n) {
  if (static_cast<std::size_t>(n) > remaining())
    throw DecodeError("the frame ends after " + std::to_string(bits_ / 8) + " octets, inside a value");
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i, ++pos_) v = (v << 1) | ((data_[pos_ / 8] >> (7 - pos_ % 8)) & 1u);
  return v;
}

void BitReader::skip(std::size_t n) {
  if (n > remaining()) throw DecodeError("the frame ends inside an open type");
  pos_ += n;
}

// X.691 11.9.3.6-8 (unaligned): a length below 128 in 8 bits, below 16K in 16 bits ("10" + 14).
void Encoder::lengthDeterminant(std::size_t n) {
  if (n < 128) {
    w_.put(n, 8);
  } else if (n < 16384) {
    w_.put(0x8000u | n, 16);
  } else {
    fail("needs a fragmented length (>= 16K): not supported");
  }
}

// X.691 11.8: an unconstrained whole number, as its length in octets and the minimal two's complement.
void Encoder::unconstrained(std::int64_t v) {
  int octets = 1;
  while (octets < 8) {
    const std::int64_t lo = -(std::int64_t{1} << (8 * octets - 1)), hi = (std::int64_t{1} << (8 * octets - 1)) - 1;
    if (v >= lo && v <= hi) break;
    ++octets;
  }
  lengthDeterminant(static_cast<std::size_t>(octets));
  for (int i = octets - 1; i >= 0; --i) w_.put(static_cast<std::uint64_t>(v >> (8 * i)) & 0xFFu, 8);
}

// X.691 11.7: a semi-constrained whole number, as its length in octets and the minimal
// unsigned octets of value - lb (at least one).
void Encoder::semiConstrained(std::uint64_t offset) {
  int octets = 1;
  while (octets < 8 && (offset >> (8 * octets)) != 0) ++octets;
  lengthDeterminant(static_cast<std::size_t>(octets));
  for (int i = octets - 1; i >= 0; --i) w_.put((offset >> (8 * i)) & 0xFFu, 8);
}

std::uint64_t Decoder::semiConstrained() {
  const std::size_t octets = lengthDeterminant();
  if (octets == 0 || octets > 8) fail("has an integer of " + std::to_string(octets) + " octets");
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < octets; ++i) u = (u << 8) | r_.get(8);
  return u;
}

std::size_t Decoder::lengthDeterminant() {
  if (r_.get(1) == 0) return static_cast<std::size_t>(r_.get(7));
  if (r_.get(1) == 0) return static_cast<std::size_t>(r_.get(14));
  fail("has a fragmented length (>= 16K): not supported");
}

std::int64_t Decoder::unconstrained() {
  const std::size_t octets = lengthDeterminant();
  if (octets == 0 || octets > 8) fail("has an integer of " + std::to_string(octets) + " octets");
  std::uint64_t u = r_.get(8);
  const bool negative = (u & 0x80u) != 0;
  for (std::size_t i = 1; i < octets; ++i) u = (u << 8) | r_.get(8);
  if (negative && octets < 8) u |= ~std::uint64_t{0} << (8 * octets);
  return static_cast<std::int64_t>(u);
}

// X.691 19.7-19.9: the additions' presence bitmap (its length as a normally small length - 1),
// then each present addition as an open type: skipped, its length bounded by the frame.
void Decoder::skipExtensions() {
  std::size_t n = 0;
  if (r_.get(1) == 0) {
    n = static_cast<std::size_t>(r_.get(6)) + 1;
  } else {
    n = lengthDeterminant();
    if (n == 0) fail("has an empty extension bitmap");
  }
  if (n > r_.remaining()) fail("has an extension bitmap beyond the frame");
  std::vector<bool> present(n);
  for (std::size_t i = 0; i < n; ++i) present[i] = r_.get(1) != 0;
  for (bool p : present) {
    if (!p) continue;
    const std::size_t octets = lengthDeterminant();
    if (octets > r_.remaining() / 8) fail("has an extension addition beyond the frame");
    r_.skip(8 * octets);
  }
}

void JerWriter::str(std::string_view s) {
  out_ += '"';
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += c;
    } else if (u < 0x20) {
      static const char* hex = "0123456789abcdef";
      out_ += "\\u00";
      out_ += hex[u >> 4];
      out_ += hex[u & 15];
    } else {
      out_ += c;
    }
  }
  out_ += '"';
}

std::string JerWriter::hexByte(unsigned b) {
  static const char* hex = "0123456789abcdef";
  return {hex[(b >> 4) & 15], hex[b & 15]};
}

}  // namespace uper
}  // namespace v2x
}  // namespace coopdrive
