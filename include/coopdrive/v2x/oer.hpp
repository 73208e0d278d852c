#pragma once
// ASN.1 canonical octet encoding rules (ITU-T X.696 COER: what IEEE 1609.2 / ETSI TS 103 097
// sign and send) over the same one-description-per-type of uper.hpp (issue 22): a message type
// written once as uper::Int, Enum, Bits, Octets, IA5, SeqOf, Choice, Open, Null, SemiInt,
// bool and std::optional is encoded in UPER or COER by its visitor, never by a second copy.
//
// The rules, for the subset the types use:
//  - INTEGER (lb..ub), not extensible: a fixed number of octets when the range fits 1, 2, 4 or 8
//    octets (unsigned if lb >= 0, else two's complement); else, and for an extensible or
//    semi-constrained one, a length determinant and the minimal octets (unsigned if lb >= 0).
//  - BOOLEAN one octet, 0x00 / 0xFF (COER: nothing else decodes). NULL nothing.
//  - ENUMERATED: a value 0..127 in one octet (this stack's enumerations have no more).
//  - BIT / OCTET STRING, IA5String: of a fixed size (lb == ub, not extensible) the octets alone;
//    else a length determinant first (a BIT STRING's octets start with its unused-bit count).
//  - SEQUENCE: a preamble of the extension bit (if extensible) and one presence bit per
//    OPTIONAL, padded to octets; then the components. Extension additions are skipped on
//    decode (their presence bitmap, then each as an open type); none are encoded.
//  - SEQUENCE OF: the item count as a length-prefixed unsigned integer, then the items.
//  - CHOICE: one tag octet (context-specific class, the alternative's index < 63), then the
//    alternative. An extension alternative is a DecodeError.
//  - Length determinant: below 128 one octet; else 0x80 | n and the length in n octets.
// Decoding is bounded by the frame as in uper.hpp: a length or count beyond the octets left is
// refused before anything is allocated. Errors are uper::EncodeError / uper::DecodeError.

#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace v2x {
namespace oer {

using uper::DecodeError;
using uper::EncodeError;

/// Octets of a fixed-size INTEGER (lb..ub): 1, 2, 4, 8, or 0 (length-prefixed).
template <std::int64_t Lb, std::int64_t Ub>
constexpr int fixedOctets() {
  if constexpr (Lb >= 0) {
    if (static_cast<std::uint64_t>(Ub) <= 0xFFull) return 1;
    if (static_cast<std::uint64_t>(Ub) <= 0xFFFFull) return 2;
    if (static_cast<std::uint64_t>(Ub) <= 0xFFFFFFFFull) return 4;
    return 8;
  } else {
    if (Lb >= -128 && Ub <= 127) return 1;
    if (Lb >= -32768 && Ub <= 32767) return 2;
    if (Lb >= -2147483648LL && Ub <= 2147483647LL) return 4;
    return 8;
  }
}

class Writer {
 public:
  void octet(std::uint8_t b) { out_.push_back(b); }
  void octets(const std::vector<std::uint8_t>& b) {  // resize + copy: GCC 12 false-warns on insert here
    const std::size_t n = out_.size();
    out_.resize(n + b.size());
    std::copy(b.begin(), b.end(), out_.begin() + static_cast<std::ptrdiff_t>(n));
  }
  /// `n` octets of `v`, most significant first.
  void number(std::uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void length(std::size_t n);
  const std::vector<std::uint8_t>& bytes() const { return out_; }
  std::vector<std::uint8_t>& bytes() { return out_; }

 private:
  std::vector<std::uint8_t> out_;
};

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t octet();
  std::uint64_t number(int n);
  /// A length determinant. @throws DecodeError beyond the octets left
  std::size_t length();
  void skip(std::size_t n);
  std::size_t remaining() const { return size_ - pos_; }
  const std::uint8_t* here() const { return data_ + pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

/// Octets of the minimal unsigned / two's complement form of v (at least one).
int unsignedOctets(std::uint64_t v);
int signedOctets(std::int64_t v);

class Encoder {
 public:
  explicit Encoder(Writer& w) : w_(w) {}

  template <class T>
  void operator()(std::string_view name, const T& x) {
    path_.push(name);
    encode(x);
    path_.pop();
  }

  template <class T>
  void encode(const T& x) {
    using namespace uper;
    if constexpr (IsDefaulted<T>::value) {
      if (x.sent()) encode(*x);  // its presence bit is the SEQUENCE's
    } else if constexpr (IsOptional<T>::value) {
      if (x) encode(*x);  // its presence bit is the SEQUENCE's
    } else if constexpr (IsInt<T>::value) {
      if (x.value < T::lb || x.value > T::ub) {
        if (!T::extensible)
          fail("is " + std::to_string(x.value) + ", outside " + std::to_string(T::lb) + ".." + std::to_string(T::ub));
      }
      if constexpr (!T::extensible) {
        constexpr int n = fixedOctets<T::lb, T::ub>();
        w_.number(static_cast<std::uint64_t>(x.value), n);
      } else {
        variable(x.value, false);
      }
    } else if constexpr (IsSemiInt<T>::value) {
      if (x.value < T::lb) fail("is " + std::to_string(x.value) + ", below " + std::to_string(T::lb));
      variable(x.value, T::lb >= 0);
    } else if constexpr (std::is_same_v<T, bool>) {
      w_.octet(x ? 0xFF : 0x00);
    } else if constexpr (std::is_same_v<T, Null>) {
    } else if constexpr (std::is_same_v<T, Unsupported>) {
      fail("is not supported by this stack");
    } else if constexpr (IsEnum<T>::value) {
      if (x.value < 0 || static_cast<std::size_t>(x.value) >= T::size)
        fail("is " + std::to_string(x.value) + ", not one of its " + std::to_string(T::size) + " values");
      static_assert(T::size <= 128, "an ENUMERATED of more than 128 values needs the long form");
      w_.octet(static_cast<std::uint8_t>(x.value));
    } else if constexpr (IsBits<T>::value) {
      checkSize<T>(x.bits.size());
      const std::size_t n = x.bits.size();
      std::vector<std::uint8_t> packed((n + 7) / 8, 0);
      for (std::size_t i = 0; i < n; ++i)
        if (x.bits[i]) packed[i / 8] |= static_cast<std::uint8_t>(0x80u >> (i % 8));
      if (!fixed<T>()) {
        w_.length(packed.size() + 1);
        w_.octet(static_cast<std::uint8_t>(packed.size() * 8 - n));
      }
      w_.octets(packed);
    } else if constexpr (IsOctets<T>::value) {
      checkSize<T>(x.bytes.size());
      if (!fixed<T>()) w_.length(x.bytes.size());
      w_.octets(x.bytes);
    } else if constexpr (IsIA5<T>::value) {
      checkSize<T>(x.text.size());
      for (char c : x.text)
        if (static_cast<unsigned char>(c) > 127) fail("holds a character that is not IA5 (7-bit)");
      if (!fixed<T>()) w_.length(x.text.size());
      for (char c : x.text) w_.octet(static_cast<std::uint8_t>(c));
    } else if constexpr (std::is_same_v<T, Open>) {
      w_.length(x.bytes.size());
      w_.octets(x.bytes);
    } else if constexpr (IsSeqOf<T>::value) {
      checkSize<T>(x.items.size());
      const int n = unsignedOctets(x.items.size());
      w_.length(static_cast<std::size_t>(n));
      w_.number(x.items.size(), n);
      for (std::size_t i = 0; i < x.items.size(); ++i) {
        path_.pushIndex(i);
        encode(x.items[i]);
        path_.pop();
      }
    } else if constexpr (IsChoice<T>::value) {
      static_assert(T::size < 63, "a CHOICE of 63 or more alternatives needs the long tag form");
      w_.octet(static_cast<std::uint8_t>(0x80u | x.value.index()));
      path_.push(T::names_type::kNames[x.value.index()]);
      std::visit([&](const auto& alt) { encode(alt); }, x.value);
      path_.pop();
    } else {  // a SEQUENCE
      PresenceVisitor p;
      const_cast<T&>(x).fields(p);
      std::vector<bool> bits;
      if constexpr (T::kExtensible) bits.push_back(false);  // no additions of ours
      bits.insert(bits.end(), p.present.begin(), p.present.end());
      preamble(bits);
      const_cast<T&>(x).fields(*this);
    }
  }

 private:
  template <class T>
  static constexpr bool fixed() {
    return T::lb == T::ub && !T::extensible;
  }
  template <class T>
  void checkSize(std::size_t n) {
    if (!T::extensible && (n < T::lb || n > T::ub))
      fail("has size " + std::to_string(n) + ", outside " + std::to_string(T::lb) + ".." + std::to_string(T::ub));
  }
  void variable(std::int64_t v, bool as_unsigned);
  void preamble(const std::vector<bool>& bits);
  [[noreturn]] void fail(const std::string& what) const { throw EncodeError(path_.str() + " " + what); }
  Writer& w_;
  uper::Path path_;
};

class Decoder {
 public:
  explicit Decoder(Reader& r) : r_(r) {}

  template <class T>
  void operator()(std::string_view name, T& x) {
    path_.push(name);
    if constexpr (uper::IsOptional<T>::value || uper::IsDefaulted<T>::value) {
      if (next_present_ >= present_.size()) fail("has no presence bit");
      if (present_[next_present_++]) {
        x.emplace();
        decode(*x);
        if constexpr (uper::IsDefaulted<T>::value)
          if (!x.sent()) fail("is sent with its DEFAULT value (COER leaves it out)");
      } else {
        x.reset();
      }
    } else {
      decode(x);
    }
    path_.pop();
  }

  template <class T>
  void decode(T& x) {
    using namespace uper;
    if constexpr (IsInt<T>::value) {
      if constexpr (!T::extensible) {
        constexpr int n = fixedOctets<T::lb, T::ub>();
        const std::uint64_t u = r_.number(n);
        std::int64_t v = 0;
        if constexpr (T::lb >= 0) {
          if (n == 8 && u > static_cast<std::uint64_t>(INT64_MAX)) fail("is beyond 63 bits");
          v = static_cast<std::int64_t>(u);
        } else {
          v = n == 8 ? static_cast<std::int64_t>(u) : signExtend(u, n);
        }
        if (v < T::lb || v > T::ub) fail("is " + std::to_string(v) + ", outside its range");
        x.value = v;
      } else {
        x.value = variable(false);
      }
    } else if constexpr (IsSemiInt<T>::value) {
      const std::int64_t v = variable(T::lb >= 0);
      if (v < T::lb) fail("is below its lower bound");
      x.value = v;
    } else if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t b = r_.octet();
      if (b != 0x00 && b != 0xFF) fail("is a BOOLEAN octet other than 0x00 / 0xFF (COER)");
      x = b == 0xFF;
    } else if constexpr (std::is_same_v<T, Null>) {
    } else if constexpr (std::is_same_v<T, Unsupported>) {
      fail("is not supported by this stack");
    } else if constexpr (IsEnum<T>::value) {
      const std::uint8_t b = r_.octet();
      if (b >= T::size) fail("is not one of its values (" + std::to_string(b) + ")");
      x.value = b;
    } else if constexpr (IsBits<T>::value) {
      std::size_t n = T::lb, octets = (T::lb + 7) / 8;
      if (!fixed<T>()) {
        const std::size_t len = r_.length();
        if (len == 0) fail("has a BIT STRING without its unused-bit octet");
        const std::uint8_t unused = r_.octet();
        octets = len - 1;
        if (unused > 7 || (octets == 0 && unused != 0)) fail("has " + std::to_string(unused) + " unused bits");
        n = octets * 8 - unused;
      }
      checkSize<T>(n);
      if (octets > r_.remaining()) fail("has a size beyond the frame");
      x.bits.assign(n, false);
      for (std::size_t i = 0; i < octets; ++i) {
        const std::uint8_t b = r_.octet();
        for (std::size_t j = 0; j < 8 && i * 8 + j < n; ++j) x.bits[i * 8 + j] = (b & (0x80u >> j)) != 0;
      }
    } else if constexpr (IsOctets<T>::value) {
      const std::size_t n = fixed<T>() ? T::lb : r_.length();
      checkSize<T>(n);
      if (n > r_.remaining()) fail("has a size beyond the frame");
      x.bytes.assign(r_.here(), r_.here() + n);
      r_.skip(n);
    } else if constexpr (IsIA5<T>::value) {
      const std::size_t n = fixed<T>() ? T::lb : r_.length();
      checkSize<T>(n);
      if (n > r_.remaining()) fail("has a size beyond the frame");
      x.text.assign(reinterpret_cast<const char*>(r_.here()), n);
      r_.skip(n);
      for (char c : x.text)
        if (static_cast<unsigned char>(c) > 127) fail("holds a character that is not IA5 (7-bit)");
    } else if constexpr (std::is_same_v<T, Open>) {
      const std::size_t n = r_.length();
      if (n > r_.remaining()) fail("has an open type beyond the frame");
      x.bytes.assign(r_.here(), r_.here() + n);
      r_.skip(n);
    } else if constexpr (IsSeqOf<T>::value) {
      const std::size_t qlen = r_.length();
      if (qlen == 0 || qlen > 8) fail("has a quantity of " + std::to_string(qlen) + " octets");
      const std::uint64_t n = r_.number(static_cast<int>(qlen));
      if (qlen > 1 && (n >> (8 * (qlen - 1))) == 0) fail("has a quantity in more octets than it needs (COER)");
      checkSize<T>(static_cast<std::size_t>(std::min<std::uint64_t>(n, SIZE_MAX)));
      // Every item of the stack's types takes at least one octet, but NULL: a count beyond the
      // octets left is refused before anything is allocated.
      if (n > r_.remaining()) fail("has a count beyond the frame");
      x.items.clear();
      x.items.resize(static_cast<std::size_t>(n));
      for (std::size_t i = 0; i < x.items.size(); ++i) {
        path_.pushIndex(i);
        decode(x.items[i]);
        path_.pop();
      }
    } else if constexpr (IsChoice<T>::value) {
      const std::uint8_t tag = r_.octet();
      if ((tag & 0xC0u) != 0x80u) fail("has a tag that is not context-specific");
      const std::size_t i = tag & 0x3Fu;
      if (i >= T::size) fail("has no alternative " + std::to_string(i) + " (an extension this decoder does not know)");
      emplaceAlt<T, 0>(x, i);
    } else {  // a SEQUENCE
      PresenceVisitor count;
      x.fields(count);
      const std::size_t nbits = (T::kExtensible ? 1 : 0) + count.present.size();
      std::vector<bool> bits(nbits);
      if (nbits > 0) {
        const std::size_t octets = (nbits + 7) / 8;
        if (octets > r_.remaining()) fail("has a preamble beyond the frame");
        std::vector<std::uint8_t> pre(r_.here(), r_.here() + octets);
        r_.skip(octets);
        for (std::size_t i = 0; i < nbits; ++i) bits[i] = (pre[i / 8] & (0x80u >> (i % 8))) != 0;
        for (std::size_t i = nbits; i < octets * 8; ++i)
          if (pre[i / 8] & (0x80u >> (i % 8))) fail("has a preamble whose padding is not zero (COER)");
      }
      const bool ext = T::kExtensible && bits[0];
      std::vector<bool> present(bits.begin() + (T::kExtensible ? 1 : 0), bits.end());
      std::swap(present, present_);
      const std::size_t saved = next_present_;
      next_present_ = 0;
      x.fields(*this);
      std::swap(present, present_);
      next_present_ = saved;
      if (ext) skipExtensions();
    }
  }

 private:
  template <class T>
  static constexpr bool fixed() {
    return T::lb == T::ub && !T::extensible;
  }
  template <class T>
  void checkSize(std::size_t n) {
    if (!T::extensible && (n < T::lb || n > T::ub)) fail("has size " + std::to_string(n) + ", outside its constraint");
  }
  template <class T, std::size_t I>
  void emplaceAlt(T& x, std::size_t i) {
    if constexpr (I < T::size) {
      if (i == I) {
        path_.push(T::names_type::kNames[I]);
        decode(x.value.template emplace<I>());
        path_.pop();
      } else {
        emplaceAlt<T, I + 1>(x, i);
      }
    }
  }
  static std::int64_t signExtend(std::uint64_t u, int octets) {
    if (octets < 8 && (u & (std::uint64_t{1} << (8 * octets - 1)))) u |= ~std::uint64_t{0} << (8 * octets);
    return static_cast<std::int64_t>(u);
  }
  std::int64_t variable(bool as_unsigned);
  void skipExtensions();
  [[noreturn]] void fail(const std::string& what) const { throw DecodeError(path_.str() + " " + what); }

 public:
  /// Extension additions skipped (a newer sender's): their octets are not re-encoded.
  std::size_t skippedExtensions() const { return skipped_; }

 private:
  std::size_t skipped_ = 0;
  Reader& r_;
  uper::Path path_;
  std::vector<bool> present_;
  std::size_t next_present_ = 0;
};

/// The COER encoding of a value. @throws EncodeError naming the first value outside its constraint.
template <class T>
std::vector<std::uint8_t> encode(const T& value) {
  Writer w;
  Encoder e(w);
  e.encode(value);
  return w.bytes();
}

/// Decodes a value from the front of `data`; `used` (if given) gets the octets it took, else
/// trailing octets are a DecodeError.
template <class T>
T decode(const std::uint8_t* data, std::size_t size, std::size_t* used = nullptr) {
  Reader r(data, size);
  Decoder d(r);
  T value{};
  d.decode(value);
  if (used != nullptr)
    *used = size - r.remaining();
  else if (r.remaining() > 0)
    throw DecodeError("<root> is followed by " + std::to_string(r.remaining()) + " octets");
  return value;
}
template <class T>
T decode(const std::vector<std::uint8_t>& frame) {
  return decode<T>(frame.data(), frame.size());
}

}  // namespace oer
}  // namespace v2x
}  // namespace coopdrive
