#pragma once
// ASN.1 unaligned PER (ITU-T X.691, "UPER": what ETSI ITS sends) for the subset the stack's
// messages use, driven by one description per type (issue 20). A message type is written
// once, as C++ types built from the constrained types below, and each SEQUENCE lists its
// components in order:
//
//   struct Heading {
//     static constexpr bool kExtensible = false;
//     Int<0, 3601> headingValue;
//     Int<1, 127> headingConfidence;
//     template <class V> void fields(V& v) { v("headingValue", headingValue); v("headingConfidence", headingConfidence); }
//   };
//
// Every codec is a visitor over that description: encode (which validates: a value outside
// its constraint is an EncodeError naming its path), decode (bounded by the frame: a length
// or count never exceeds the bits there are, so a hostile length allocates nothing), JER
// (X.697 JSON, the form independent decoders print), and random values for tests. There is
// no second copy of a type to keep in step.
//
// Supported: constrained INTEGER (with an extension marker too), BOOLEAN, ENUMERATED (with
// extension marker), BIT STRING / OCTET STRING / IA5String with size constraints, open types
// (kept as octets),
// SEQUENCE (OPTIONAL components, extension marker: unknown additions are skipped on decode),
// SEQUENCE OF with size constraint, CHOICE (extension marker: an unknown alternative is a
// DecodeError). Not supported (none of the stack's types need them): unconstrained or
// semi-constrained INTEGER roots, REAL, fragmented lengths (>= 16K), DEFAULT.

// STL
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace coopdrive {
namespace v2x {
namespace uper {

/// A frame that is not a valid encoding of the type (truncated, a length beyond the frame,
/// an index out of range, an extension this decoder does not know).
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A value outside its type's constraint, named by its path ("cam.camParameters...speedValue").
struct EncodeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// ------------------------------------------------------------------ bits

class BitWriter {
 public:
  /// The low `n` bits of `value`, most significant first (n <= 64).
  void put(std::uint64_t value, int n);
  void putBytes(const std::vector<std::uint8_t>& bytes);
  std::size_t bits() const { return bits_; }
  /// The octets written, the last padded with zero bits.
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t bits_ = 0;
};

class BitReader {
 public:
  BitReader(const std::uint8_t* data, std::size_t size) : data_(data), bits_(size * 8) {}
  explicit BitReader(const std::vector<std::uint8_t>& d) : BitReader(d.data(), d.size()) {}
  /// The next `n` bits (n <= 64). @throws DecodeError past the end.
  std::uint64_t get(int n);
  std::size_t remaining() const { return bits_ - pos_; }
  std::size_t position() const { return pos_; }
  void skip(std::size_t n);

 private:
  const std::uint8_t* data_;
  std::size_t bits_, pos_ = 0;
};

/// Bits of a constrained whole number of `range` values (X.691 10.5.7.1, unaligned: the minimum).
constexpr int bitsFor(std::uint64_t range) {
  int n = 0;
  while (n < 64 && (std::uint64_t{1} << n) < range) ++n;
  return n;
}

// ------------------------------------------------------ constrained types

/// INTEGER (Lb..Ub), with `, ...` when Ext.
template <std::int64_t Lb, std::int64_t Ub, bool Ext = false>
struct Int {
  static_assert(Lb <= Ub, "Int: empty range");
  static constexpr std::int64_t lb = Lb, ub = Ub;
  static constexpr bool extensible = Ext;
  std::int64_t value = Lb;
  Int() = default;
  Int(std::int64_t v) : value(v) {}  // NOLINT: a constrained integer is written like one
  operator std::int64_t() const { return value; }  // NOLINT
};

/// ENUMERATED: Names is a struct with `static constexpr std::array<std::string_view, N> kNames`
/// (the root items, in the order of their values 0..N-1) and `static constexpr bool kExtensible`.
template <class Names>
struct Enum {
  static constexpr std::size_t size = Names::kNames.size();
  static constexpr bool extensible = Names::kExtensible;
  int value = 0;
  Enum() = default;
  Enum(int v) : value(v) {}  // NOLINT
  operator int() const { return value; }  // NOLINT
  std::string_view name() const {
    return value >= 0 && static_cast<std::size_t>(value) < size ? Names::kNames[value] : std::string_view("?");
  }
};

/// BIT STRING (SIZE (Lb..Ub)), bit 0 first (the leftmost).
template <std::size_t Lb, std::size_t Ub, bool Ext = false>
struct Bits {
  static constexpr std::size_t lb = Lb, ub = Ub;
  static constexpr bool extensible = Ext;
  std::vector<bool> bits = std::vector<bool>(Lb, false);
};

/// OCTET STRING (SIZE (Lb..Ub)).
template <std::size_t Lb, std::size_t Ub, bool Ext = false>
struct Octets {
  static constexpr std::size_t lb = Lb, ub = Ub;
  static constexpr bool extensible = Ext;
  std::vector<std::uint8_t> bytes = std::vector<std::uint8_t>(Lb, 0);
};

/// IA5String (SIZE (Lb..Ub)): 7 bits a character.
template <std::size_t Lb, std::size_t Ub, bool Ext = false>
struct IA5 {
  static constexpr std::size_t lb = Lb, ub = Ub;
  static constexpr bool extensible = Ext;
  std::string text = std::string(Lb, ' ');
};

/// SEQUENCE (SIZE (Lb..Ub)) OF T.
template <class T, std::size_t Lb, std::size_t Ub, bool Ext = false>
struct SeqOf {
  static constexpr std::size_t lb = Lb, ub = Ub;
  static constexpr bool extensible = Ext;
  std::vector<T> items = std::vector<T>(Lb);
};

/// An open type whose content the stack does not interpret (a DSRC regional extension's
/// value): its octets, sent as a length and the octets (X.691 11.2).
struct Open {
  std::vector<std::uint8_t> bytes = std::vector<std::uint8_t>(1, 0);
};

/// NULL: no content (IEEE 1609.2's SignerIdentifier.self, EccP256CurvePoint.fill).
struct Null {
  bool operator==(const Null&) const { return true; }
};

/// A SEQUENCE component with a DEFAULT (X.680 25): absent means `D::value()`, and an encoder
/// leaves it out when it holds that value (COER and canonical PER must; IEEE 1609.2's
/// PsidGroupPermissions). `D` gives `static T value()` and `static bool is(const T&)`.
template <class T, class D>
struct Defaulted : std::optional<T> {
  using std::optional<T>::optional;
  using std::optional<T>::operator=;
  /// Whether it is sent: present and not its default.
  bool sent() const { return this->has_value() && !D::is(**this); }
  /// Its value: the default when absent.
  T get() const { return this->has_value() ? **this : D::value(); }
};

/// A component or alternative the stack does not describe (IEEE 1609.2's GeographicRegion):
/// it never encodes, and a frame that holds one does not decode.
struct Unsupported {};

/// INTEGER (Lb..MAX), semi-constrained (IEEE 1609.2's Psid): UPER and OER send it as a length
/// and the minimal octets of value - Lb. Values are held in 63 bits.
template <std::int64_t Lb>
struct SemiInt {
  static constexpr std::int64_t lb = Lb;
  std::int64_t value = Lb;
  SemiInt() = default;
  SemiInt(std::int64_t v) : value(v) {}  // NOLINT: written like an integer
  operator std::int64_t() const { return value; }  // NOLINT
};

/// Types RandomFiller leaves absent where they are OPTIONAL (an open type whose content an
/// independent decoder would interpret by its own object set): specialised by a message header.
template <class T> struct NotRandom : std::false_type {};

/// CHOICE: Names as for Enum (one name per alternative, in order), the alternatives the types.
template <class Names, class... Alts>
struct Choice {
  static_assert(sizeof...(Alts) == Names::kNames.size(), "Choice: one name per alternative");
  static constexpr std::size_t size = sizeof...(Alts);
  static constexpr bool extensible = Names::kExtensible;
  using names_type = Names;
  using alternatives = std::tuple<Alts...>;
  std::variant<Alts...> value;
};

// --------------------------------------------------------- type traits

template <class T> struct IsInt : std::false_type {};
template <std::int64_t L, std::int64_t U, bool E> struct IsInt<Int<L, U, E>> : std::true_type {};
template <class T> struct IsEnum : std::false_type {};
template <class N> struct IsEnum<Enum<N>> : std::true_type {};
template <class T> struct IsBits : std::false_type {};
template <std::size_t L, std::size_t U, bool E> struct IsBits<Bits<L, U, E>> : std::true_type {};
template <class T> struct IsOctets : std::false_type {};
template <std::size_t L, std::size_t U, bool E> struct IsOctets<Octets<L, U, E>> : std::true_type {};
template <class T> struct IsIA5 : std::false_type {};
template <std::size_t L, std::size_t U, bool E> struct IsIA5<IA5<L, U, E>> : std::true_type {};
template <class T> struct IsSeqOf : std::false_type {};
template <class T, std::size_t L, std::size_t U, bool E> struct IsSeqOf<SeqOf<T, L, U, E>> : std::true_type {};
template <class T> struct IsChoice : std::false_type {};
template <class N, class... A> struct IsChoice<Choice<N, A...>> : std::true_type {};
template <class T> struct IsSemiInt : std::false_type {};
template <std::int64_t L> struct IsSemiInt<SemiInt<L>> : std::true_type {};
template <class T> struct IsDefaulted : std::false_type {};
template <class T, class D> struct IsDefaulted<Defaulted<T, D>> : std::true_type {};
template <class T> struct IsOptional : std::false_type {};
template <class T> struct IsOptional<std::optional<T>> : std::true_type {};

/// A path for messages: "cam.camParameters.basicContainer.stationType".
class Path {
 public:
  void push(std::string_view name) { parts_.emplace_back(name); }
  void pushIndex(std::size_t i) { parts_.push_back("[" + std::to_string(i) + "]"); }
  void pop() { parts_.pop_back(); }
  std::string str() const {
    std::string s;
    for (const std::string& p : parts_) s += (s.empty() || p[0] == '[' ? "" : ".") + p;
    return s.empty() ? "<root>" : s;
  }

 private:
  std::vector<std::string> parts_;
};

/// Counts the OPTIONAL components of a SEQUENCE and collects their presence.
struct PresenceVisitor {
  std::vector<bool> present;
  template <class T>
  void operator()(std::string_view, const T& x) {
    if constexpr (IsDefaulted<T>::value)
      present.push_back(x.sent());
    else if constexpr (IsOptional<T>::value)
      present.push_back(x.has_value());
  }
};

// --------------------------------------------------------------- encode

class Encoder {
 public:
  explicit Encoder(BitWriter& w) : w_(w) {}

  template <class T>
  void operator()(std::string_view name, const T& x) {
    path_.push(name);
    encode(x);
    path_.pop();
  }

  template <class T>
  void encode(const T& x) {
    if constexpr (IsDefaulted<T>::value) {
      if (x.sent()) encode(*x);  // its presence bit is the SEQUENCE's
    } else if constexpr (IsOptional<T>::value) {
      if (x) encode(*x);  // its presence bit is the SEQUENCE's
    } else if constexpr (IsInt<T>::value) {
      const bool inRoot = x.value >= T::lb && x.value <= T::ub;
      if constexpr (T::extensible) {
        w_.put(inRoot ? 0 : 1, 1);
        if (!inRoot) return unconstrained(x.value);
      }
      if (!inRoot) fail("is " + std::to_string(x.value) + ", outside " + std::to_string(T::lb) + ".." + std::to_string(T::ub));
      constrained(static_cast<std::uint64_t>(x.value - T::lb), static_cast<std::uint64_t>(T::ub - T::lb) + 1);
    } else if constexpr (std::is_same_v<T, bool>) {
      w_.put(x ? 1 : 0, 1);
    } else if constexpr (std::is_same_v<T, Unsupported>) {
      fail("is not supported by this stack");
    } else if constexpr (std::is_same_v<T, Null>) {
      // X.691 24: nothing
    } else if constexpr (IsSemiInt<T>::value) {
      if (x.value < T::lb) fail("is " + std::to_string(x.value) + ", below " + std::to_string(T::lb));
      semiConstrained(static_cast<std::uint64_t>(x.value - T::lb));
    } else if constexpr (IsEnum<T>::value) {
      if (x.value < 0 || static_cast<std::size_t>(x.value) >= T::size)
        fail("is " + std::to_string(x.value) + ", not one of its " + std::to_string(T::size) + " values");
      if constexpr (T::extensible) w_.put(0, 1);
      constrained(static_cast<std::uint64_t>(x.value), T::size);
    } else if constexpr (IsBits<T>::value) {
      length<T>(x.bits.size());
      for (bool b : x.bits) w_.put(b ? 1 : 0, 1);
    } else if constexpr (IsOctets<T>::value) {
      length<T>(x.bytes.size());
      w_.putBytes(x.bytes);
    } else if constexpr (std::is_same_v<T, Open>) {
      if (x.bytes.empty()) fail("is an empty open type");
      lengthDeterminant(x.bytes.size());
      w_.putBytes(x.bytes);
    } else if constexpr (IsIA5<T>::value) {
      length<T>(x.text.size());
      for (char c : x.text) {
        if (static_cast<unsigned char>(c) > 127) fail("holds a character that is not IA5 (7-bit)");
        w_.put(static_cast<unsigned char>(c), 7);
      }
    } else if constexpr (IsSeqOf<T>::value) {
      length<T>(x.items.size());
      for (std::size_t i = 0; i < x.items.size(); ++i) {
        path_.pushIndex(i);
        encode(x.items[i]);
        path_.pop();
      }
    } else if constexpr (IsChoice<T>::value) {
      if constexpr (T::extensible) w_.put(0, 1);
      constrained(x.value.index(), T::size);
      path_.push(T::names_type::kNames[x.value.index()]);
      std::visit([&](const auto& alt) { encode(alt); }, x.value);
      path_.pop();
    } else {  // a SEQUENCE
      if constexpr (T::kExtensible) w_.put(0, 1);  // no extension additions of ours
      PresenceVisitor p;
      const_cast<T&>(x).fields(p);
      for (bool b : p.present) w_.put(b ? 1 : 0, 1);
      const_cast<T&>(x).fields(*this);
    }
  }

 private:
  void constrained(std::uint64_t offset, std::uint64_t range) { w_.put(offset, bitsFor(range)); }
  template <class T>
  void length(std::size_t n) {
    const bool inRoot = n >= T::lb && n <= T::ub;
    if constexpr (T::extensible) {
      w_.put(inRoot ? 0 : 1, 1);
      if (!inRoot) return lengthDeterminant(n);
    }
    if (!inRoot) fail("has size " + std::to_string(n) + ", outside " + std::to_string(T::lb) + ".." + std::to_string(T::ub));
    if (T::lb != T::ub) constrained(n - T::lb, T::ub - T::lb + 1);
  }
  void lengthDeterminant(std::size_t n);
  void unconstrained(std::int64_t v);
  void semiConstrained(std::uint64_t offset);
  [[noreturn]] void fail(const std::string& what) const { throw EncodeError(path_.str() + " " + what); }

  BitWriter& w_;
  Path path_;
};

// --------------------------------------------------------------- decode

class Decoder {
 public:
  explicit Decoder(BitReader& r) : r_(r) {}

  template <class T>
  void operator()(std::string_view name, T& x) {
    path_.push(name);
    if constexpr (IsOptional<T>::value || IsDefaulted<T>::value) {
      if (next_present_ >= present_.size()) fail("has no presence bit");  // a description error
      if (present_[next_present_++]) {
        x.emplace();
        decode(*x);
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
    if constexpr (IsInt<T>::value) {
      if constexpr (T::extensible) {
        if (r_.get(1)) {
          x.value = unconstrained();
          return;
        }
      }
      const std::uint64_t range = static_cast<std::uint64_t>(T::ub - T::lb) + 1;
      const std::uint64_t off = r_.get(bitsFor(range));
      if (off >= range) fail("is out of its range");
      x.value = T::lb + static_cast<std::int64_t>(off);
    } else if constexpr (std::is_same_v<T, bool>) {
      x = r_.get(1) != 0;
    } else if constexpr (std::is_same_v<T, Null>) {
    } else if constexpr (std::is_same_v<T, Unsupported>) {
      fail("is not supported by this stack");
    } else if constexpr (IsSemiInt<T>::value) {
      const std::uint64_t off = semiConstrained();
      if (off > static_cast<std::uint64_t>(INT64_MAX - T::lb)) fail("is beyond 63 bits");
      x.value = T::lb + static_cast<std::int64_t>(off);
    } else if constexpr (IsEnum<T>::value) {
      if constexpr (T::extensible) {
        if (r_.get(1)) fail("is an extension value this decoder does not know");
      }
      const std::uint64_t i = r_.get(bitsFor(T::size));
      if (i >= T::size) fail("is not one of its values");
      x.value = static_cast<int>(i);
    } else if constexpr (IsBits<T>::value) {
      const std::size_t n = length<T>(1);
      x.bits.assign(n, false);
      for (std::size_t i = 0; i < n; ++i) x.bits[i] = r_.get(1) != 0;
    } else if constexpr (IsOctets<T>::value) {
      const std::size_t n = length<T>(8);
      x.bytes.resize(n);
      for (std::size_t i = 0; i < n; ++i) x.bytes[i] = static_cast<std::uint8_t>(r_.get(8));
    } else if constexpr (std::is_same_v<T, Open>) {
      const std::size_t n = lengthDeterminant();
      if (n == 0 || n > r_.remaining() / 8) fail("has an open type of " + std::to_string(n) + " octets beyond the frame");
      x.bytes.resize(n);
      for (std::size_t i = 0; i < n; ++i) x.bytes[i] = static_cast<std::uint8_t>(r_.get(8));
    } else if constexpr (IsIA5<T>::value) {
      const std::size_t n = length<T>(7);
      x.text.resize(n);
      for (std::size_t i = 0; i < n; ++i) x.text[i] = static_cast<char>(r_.get(7));
    } else if constexpr (IsSeqOf<T>::value) {
      // Each item of the stack's types takes at least one bit: a count beyond the bits there are is
      // refused before anything is allocated.
      const std::size_t n = length<T>(1);
      x.items.clear();
      x.items.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        path_.pushIndex(i);
        decode(x.items[i]);
        path_.pop();
      }
    } else if constexpr (IsChoice<T>::value) {
      if constexpr (T::extensible) {
        if (r_.get(1)) fail("is an extension alternative this decoder does not know");
      }
      const std::uint64_t i = r_.get(bitsFor(T::size));
      if (i >= T::size) fail("has no alternative " + std::to_string(i));
      emplaceAlt<T, 0>(x, i);
    } else {  // a SEQUENCE
      bool ext = false;
      if constexpr (T::kExtensible) ext = r_.get(1) != 0;
      PresenceVisitor count;
      x.fields(count);
      std::vector<bool> present(count.present.size());
      for (std::size_t i = 0; i < present.size(); ++i) present[i] = r_.get(1) != 0;
      // This SEQUENCE's presence bits for its components; the enclosing one's kept meanwhile.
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
  template <class T, std::size_t I>
  void emplaceAlt(T& x, std::uint64_t i) {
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
  /// A size in its constraint; `bits_each` > 0 bounds it by the bits left in the frame.
  template <class T>
  std::size_t length(std::size_t bits_each) {
    std::size_t n = T::lb;
    bool ext = false;
    if constexpr (T::extensible) ext = r_.get(1) != 0;
    if (ext) {
      n = lengthDeterminant();
    } else if (T::lb != T::ub) {
      const std::uint64_t off = r_.get(bitsFor(T::ub - T::lb + 1));
      if (off > T::ub - T::lb) fail("has a size beyond its constraint");
      n = T::lb + off;
    }
    if (bits_each > 0 && n > r_.remaining() / bits_each) fail("has a size beyond the frame");
    return n;
  }
  std::size_t lengthDeterminant();
  std::int64_t unconstrained();
  std::uint64_t semiConstrained();
  void skipExtensions();
  [[noreturn]] void fail(const std::string& what) const { throw DecodeError(path_.str() + " " + what); }

  BitReader& r_;
  Path path_;
  std::vector<bool> present_;
  std::size_t next_present_ = 0;
};

// ------------------------------------------------------------ JER / random

/// X.697 JSON of a value (the form pycrate's to_jer() prints; used to compare with
/// independent decoders): SEQUENCE an object of its present components, CHOICE
/// {"alternative": value}, ENUMERATED its name, BIT STRING of fixed size a hex string
/// (left-aligned), of variable size {"value": hex, "length": n}, OCTET STRING hex.
class JerWriter {
 public:
  template <class T>
  void operator()(std::string_view name, const T& x) {
    if constexpr (IsDefaulted<T>::value) {  // written with its default when absent, as pycrate does
      key(name);
      write(x.get());
    } else if constexpr (IsOptional<T>::value) {
      if (!x) return;
      key(name);
      write(*x);
    } else {
      key(name);
      write(x);
    }
  }
  template <class T>
  void write(const T& x) {
    if constexpr (IsInt<T>::value || IsSemiInt<T>::value) {
      out_ += std::to_string(x.value);
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ += x ? "true" : "false";
    } else if constexpr (std::is_same_v<T, Null> || std::is_same_v<T, Unsupported>) {
      out_ += "null";
    } else if constexpr (IsEnum<T>::value) {
      str(x.name());
    } else if constexpr (IsBits<T>::value) {
      std::string hex;
      for (std::size_t i = 0; i < x.bits.size(); i += 8) {
        unsigned byte = 0;
        for (std::size_t j = 0; j < 8; ++j) byte = (byte << 1) | (i + j < x.bits.size() && x.bits[i + j] ? 1u : 0u);
        hex += hexByte(byte);
      }
      if (T::lb == T::ub && x.bits.size() == T::lb) {  // a fixed root size (pycrate writes it so with an extension marker too)
        str(hex);
      } else {
        out_ += "{\"value\":";
        str(hex);
        out_ += ",\"length\":" + std::to_string(x.bits.size()) + "}";
      }
    } else if constexpr (IsOctets<T>::value || std::is_same_v<T, Open>) {
      std::string hex;
      for (std::uint8_t b : x.bytes) hex += hexByte(b);
      str(hex);
    } else if constexpr (IsIA5<T>::value) {
      str(x.text);
    } else if constexpr (IsSeqOf<T>::value) {
      out_ += '[';
      for (std::size_t i = 0; i < x.items.size(); ++i) {
        if (i) out_ += ',';
        write(x.items[i]);
      }
      out_ += ']';
    } else if constexpr (IsChoice<T>::value) {
      out_ += '{';
      first_.push_back(true);
      writeAlt<T, 0>(x);
      first_.pop_back();
      out_ += '}';
    } else {
      out_ += '{';
      first_.push_back(true);
      const_cast<T&>(x).fields(*this);
      first_.pop_back();
      out_ += '}';
    }
  }
  const std::string& str() const { return out_; }

 private:
  template <class T, std::size_t I>
  void writeAlt(const T& x) {
    if constexpr (I < T::size) {
      if (x.value.index() == I) {
        key(T::names_type::kNames[I]);
        write(std::get<I>(x.value));
      } else {
        writeAlt<T, I + 1>(x);
      }
    }
  }
  void key(std::string_view k) {
    if (!first_.empty()) {
      if (!first_.back()) out_ += ',';
      first_.back() = false;
    }
    str(k);
    out_ += ':';
  }
  void str(std::string_view s);
  static std::string hexByte(unsigned b);
  std::string out_;
  std::vector<bool> first_;
};

/// Random values inside each constraint (root values only), for round-trip and interop tests.
class RandomFiller {
 public:
  explicit RandomFiller(std::uint64_t seed, double p_optional = 0.5, std::size_t max_items = 4)
      : rng_(seed), p_(p_optional), max_items_(max_items) {}
  template <class T>
  void operator()(std::string_view, T& x) {
    fill(x);
  }
  template <class T>
  void fill(T& x) {
    if constexpr (IsDefaulted<T>::value) {
      if (coin()) {
        x.emplace();
        fill(*x);
        if (!x.sent()) x.reset();  // its default: absent, as a canonical encoding reads it
      } else {
        x.reset();
      }
    } else if constexpr (IsOptional<T>::value) {
      if (!NotRandom<typename T::value_type>::value && coin()) {
        x.emplace();
        fill(*x);
      } else {
        x.reset();
      }
    } else if constexpr (IsInt<T>::value) {
      x.value = uniform(T::lb, T::ub);
    } else if constexpr (IsSemiInt<T>::value) {
      x.value = uniform(T::lb, T::lb + (std::int64_t{1} << 40));
    } else if constexpr (std::is_same_v<T, bool>) {
      x = coin();
    } else if constexpr (std::is_same_v<T, Null> || std::is_same_v<T, Unsupported>) {
    } else if constexpr (IsEnum<T>::value) {
      x.value = static_cast<int>(uniform(0, static_cast<std::int64_t>(T::size) - 1));
    } else if constexpr (IsBits<T>::value) {
      x.bits.assign(size<T>(), false);
      for (std::size_t i = 0; i < x.bits.size(); ++i) x.bits[i] = coin();
    } else if constexpr (IsOctets<T>::value) {
      x.bytes.assign(size<T>(), 0);
      for (auto& b : x.bytes) b = static_cast<std::uint8_t>(uniform(0, 255));
    } else if constexpr (std::is_same_v<T, Open>) {
      x.bytes.assign(static_cast<std::size_t>(uniform(1, 4)), 0);
      for (auto& b : x.bytes) b = static_cast<std::uint8_t>(uniform(0, 255));
    } else if constexpr (IsIA5<T>::value) {
      x.text.assign(size<T>(), ' ');
      for (auto& c : x.text) c = static_cast<char>(uniform(32, 126));
    } else if constexpr (IsSeqOf<T>::value) {
      x.items.clear();
      x.items.resize(size<T>());
      for (auto& item : x.items) fill(item);
    } else if constexpr (IsChoice<T>::value) {
      constexpr auto allowed = allowedAlternatives<T>(std::make_index_sequence<T::size>{});
      std::size_t i = 0;
      do {
        i = static_cast<std::size_t>(uniform(0, static_cast<std::int64_t>(T::size) - 1));
      } while (!allowed[i]);
      emplaceAlt<T, 0>(x, i);
    } else {
      x.fields(*this);
    }
  }

 private:
  template <class T, std::size_t I>
  void emplaceAlt(T& x, std::size_t i) {
    if constexpr (I < T::size) {
      if (i == I) {
        // Filled, then moved in (emplace<I>() then fill trips GCC 12's -Wfree-nonheap-object).
        std::tuple_element_t<I, typename T::alternatives> alt{};
        fill(alt);
        x.value.template emplace<I>(std::move(alt));
      } else {
        emplaceAlt<T, I + 1>(x, i);
      }
    }
  }
  template <class T, std::size_t... I>
  static constexpr std::array<bool, T::size> allowedAlternatives(std::index_sequence<I...>) {
    return {!NotRandom<std::tuple_element_t<I, typename T::alternatives>>::value...};
  }
  template <class T>
  std::size_t size() {
    const std::size_t hi = std::min<std::size_t>(T::ub, T::lb + max_items_);
    return static_cast<std::size_t>(uniform(static_cast<std::int64_t>(T::lb), static_cast<std::int64_t>(hi)));
  }
  bool coin() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p_; }
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) {
    // Half of the draws at a bound or next to it: the edges are where codecs go wrong.
    const int edge = static_cast<int>(std::uniform_int_distribution<int>(0, 5)(rng_));
    if (edge == 0) return lo;
    if (edge == 1) return hi;
    if (edge == 2 && lo < hi) return lo + 1;
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng_);
  }
  std::mt19937_64 rng_;
  double p_;
  std::size_t max_items_;
};

// ------------------------------------------------------------ entry points

/// The UPER encoding of a value. @throws EncodeError naming the first value outside its constraint.
template <class T>
std::vector<std::uint8_t> encode(const T& value) {
  BitWriter w;
  Encoder e(w);
  e.encode(value);
  if (w.bits() == 0) w.put(0, 8);  // X.691 11.1: an empty encoding is one zero octet
  return w.bytes();
}

/// Decodes a whole frame. @throws DecodeError (truncated, out of range, unknown extension).
template <class T>
T decode(const std::uint8_t* data, std::size_t size) {
  BitReader r(data, size);
  Decoder d(r);
  T value{};
  d.decode(value);
  if (r.remaining() >= 8) throw DecodeError("<root> is followed by " + std::to_string(r.remaining() / 8) + " octets");
  return value;
}
template <class T>
T decode(const std::vector<std::uint8_t>& frame) {
  return decode<T>(frame.data(), frame.size());
}

/// Empty if the value is inside every constraint, else the first violation (path and value).
template <class T>
std::string validate(const T& value) {
  try {
    encode(value);
  } catch (const EncodeError& e) {
    return e.what();
  }
  return {};
}

template <class T>
std::string toJer(const T& value) {
  JerWriter j;
  j.write(value);
  return j.str();
}

template <class T>
T random(std::uint64_t seed) {
  RandomFiller f(seed);
  T value{};
  f.fill(value);
  return value;
}

}  // namespace uper
}  // namespace v2x
}  // namespace coopdrive
