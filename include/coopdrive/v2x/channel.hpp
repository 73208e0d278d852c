#pragma once
// The radio between the cooperative vehicles and the road-side unit (docs/architecture.md
// §4.1): every datagram an AV or the RSU sends is offered to every other
// AV of the run; an AV out of range does not hear it, one in range hears it
// after latency +- jitter unless the datagram is lost (probability `loss`,
// independently per receiver); faults on top (duplication, reordering, bit
// corruption, each a probability per delivery). Seeded: the same seed and the same inputs give
// the same drops and delays. ROS-free; the v2x_channel node feeds it.
//
// Receivers are found with a uniform grid (SpatialGrid, cell = range): a
// datagram looks at the AVs of the sender's cell and its 8 neighbours only,
// not at every AV of the run, and is scheduled once per receiver in range.

// STL
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

namespace coopdrive {
namespace v2x {

/// Channel parameters (config/v2x.yaml `channel:`, units there).
struct ChannelParams {
  double range = 300.0;     ///< [m] V2V: an AV hears another within this distance (> 0)
  double rsu_range = 0.0;   ///< [m] the RSU reaches AVs within this of one of its sites; <= 0: everyone
  double latency = 0.0;     ///< [s] nominal delay from sending to delivery (>= 0)
  double jitter = 0.0;      ///< [s] the delay varies uniformly by +- this (>= 0; never delivered before sent)
  double loss = 0.0;        ///< [0, 1] probability that a receiver in range does not get a datagram
  // Faults (issue 11; 0 = off, and then no random draw is made for them, so a
  // run without faults draws exactly as before):
  double duplicate = 0.0;   ///< [0, 1] probability that a delivery comes twice (the copy duplicate_delay later)
  double duplicate_delay = 0.05;  ///< [s] (>= 0)
  double reorder = 0.0;     ///< [0, 1] probability that a delivery is held back reorder_delay (later ones overtake it)
  double reorder_delay = 0.2;     ///< [s] (> 0)
  double corrupt = 0.0;     ///< [0, 1] probability that one random bit of a delivery is flipped
  std::uint64_t seed = 0;   ///< of the loss, jitter and fault draws
  /// @throws std::invalid_argument "[ChannelParams::validate] <field> ...: <value>"
  void validate() const;
};

/// A position in the map frame [m].
struct ChannelPoint {
  double x = 0.0, y = 0.0;
};

/// A uniform grid of square cells of side `cell` [m] over the map plane: which
/// AV index is in which cell, updated one AV at a time (O(1)). within() lists
/// the indices within a radius of a point, ascending, looking only at the
/// cells the radius' square overlaps. ROS-free.
class SpatialGrid {
 public:
  /// @throws std::invalid_argument unless cell is finite and > 0
  explicit SpatialGrid(double cell);
  /// AV i is at p now (nullopt or a non-finite p: unknown, not in the grid).
  void set(std::size_t i, const std::optional<ChannelPoint>& p);
  /// Where AV i is (nullopt: unknown).
  std::optional<ChannelPoint> position(std::size_t i) const;
  /// The indices at most `radius` [m] from c, ascending (i itself included if it is).
  /// `checked`, if given, is increased by the number of distances computed.
  std::vector<std::size_t> within(const ChannelPoint& c, double radius, std::uint64_t* checked = nullptr) const;
  /// Whether any index is at most `radius` [m] from c (stops at the first).
  bool any(const ChannelPoint& c, double radius, std::uint64_t* checked = nullptr) const;
  /// The number of AVs with a known position.
  std::size_t size() const { return known_; }
  double cell() const { return cell_; }

 private:
  using Key = std::int64_t;
  Key key(long cx, long cy) const;
  long coord(double v) const;
  /// Calls f(i) for the indices in the cells the square of `radius` around c overlaps, until f returns true.
  template <class F>
  bool visit(const ChannelPoint& c, double radius, F f) const;

  double cell_;
  std::vector<std::optional<ChannelPoint>> pos_;  ///< by index
  std::vector<Key> key_;                          ///< by index: its cell (valid if pos_ is set)
  std::unordered_map<Key, std::vector<std::size_t>> cells_;
  std::size_t known_ = 0;
};

/// One datagram due at one AV.
struct Delivery {
  std::size_t receiver = 0;        ///< the receiving AV's index
  int sender = 0;                  ///< the sender's index, or Channel::kRsu
  double time = 0.0;               ///< [s] simulation time it is due
  std::vector<std::uint8_t> data;  ///< the datagram (a bit flipped if the corrupt fault hit it)
  /// The frame check sequence the sender's radio computed (CRC-32 of the datagram as sent): the
  /// receiving radio drops a delivery whose data no longer matches it (fcsOk), as 802.11's FCS does.
  std::uint32_t fcs = 0;
  bool fcsOk() const;
};
/// CRC-32 (IEEE 802.3) of a datagram: the link's FCS.
std::uint32_t frameCheck(const std::vector<std::uint8_t>& data);

/// Counters. `received` and `unknown_sender` count datagrams; `delivered`,
/// `dropped_loss`, `dropped_range` count (datagram, receiving AV) pairs, so
/// for the known senders: delivered + pending + dropped_loss + dropped_range
/// = sum over datagrams of (the active AVs but the sender).
struct ChannelCounters {
  std::uint64_t received = 0;        ///< datagrams submitted (unknown senders included)
  std::uint64_t unknown_sender = 0;  ///< datagrams from no active AV and not from the RSU: dropped
  std::uint64_t delivered = 0;       ///< released by due()
  std::uint64_t dropped_loss = 0;    ///< in range, lost
  std::uint64_t dropped_range = 0;   ///< out of range (or a position unknown)
  std::uint64_t duplicated = 0;      ///< extra copies scheduled (each also counts in delivered when due)
  std::uint64_t reordered = 0;       ///< deliveries held back by reorder_delay
  std::uint64_t corrupted = 0;       ///< deliveries with one bit flipped
  std::uint64_t scheduled = 0;       ///< deliveries scheduled (one per receiver in range not lost; copies not counted)
  std::uint64_t range_checks = 0;    ///< receiver distances computed (the grid's work; brute force: N - 1 per datagram)
};

class Channel {
 public:
  static constexpr int kRsu = -1;      ///< the sender index of the road-side unit
  static constexpr int kUnknown = -2;  ///< a sender the caller could not identify

  /// @param active    one entry per AV index of the port block: whether that AV
  ///                  takes part in the run (only active AVs send and receive)
  /// @param rsu_sites where the RSU transmits from (needed when rsu_range > 0)
  /// @throws std::invalid_argument on bad params, or rsu_range > 0 with no site
  Channel(const ChannelParams& params, std::vector<bool> active, std::vector<ChannelPoint> rsu_sites = {});

  /// AV i's position now (nullopt: unknown, out of range). O(1): call it on
  /// every position update; an index beyond the AVs is ignored.
  void setPosition(std::size_t i, const std::optional<ChannelPoint>& p);

  /// Offers a datagram sent at `now` [s] by AV `sender` (or kRsu; anything
  /// else not an active AV is counted as unknown and dropped) to every other
  /// active AV, at the positions last set. Only the AVs in the grid cells
  /// around the sender are looked at; one delivery is scheduled per receiver
  /// in range (not lost). An unknown sender position puts every receiver out
  /// of V2V range. @throws std::invalid_argument if now is not finite.
  void submit(int sender, const std::vector<std::uint8_t>& data, double now);

  /// The same after setting every position: positions[i] is AV i's, nullopt =
  /// unknown; a shorter vector leaves the rest unknown.
  void submit(int sender, const std::vector<std::uint8_t>& data, double now,
              const std::vector<std::optional<ChannelPoint>>& positions);

  /// The deliveries due at `now` [s] (time <= now + 1 ns, ROS time's
  /// resolution), removed from the queue, in time order (equal times in the
  /// order they were scheduled).
  std::vector<Delivery> due(double now);

  std::size_t pending() const { return queue_.size(); }
  const ChannelCounters& counters() const { return counters_; }
  const ChannelParams& params() const { return params_; }

 private:
  double uniform01();  ///< [0, 1) with 53 bits, the same on every platform
  void schedule(std::size_t receiver, int sender, const std::vector<std::uint8_t>& data, double now);

  ChannelParams params_;
  std::vector<bool> active_;
  std::size_t active_count_ = 0;
  std::vector<ChannelPoint> rsu_sites_;
  SpatialGrid grid_;  ///< the active AVs' positions
  SpatialGrid site_grid_;  ///< the RSU sites (cell = rsu_range, or range if the RSU reaches everyone)
  std::mt19937_64 rng_;
  std::multimap<double, Delivery> queue_;  ///< by due time; equal keys keep insertion order
  ChannelCounters counters_;
};

}  // namespace v2x
}  // namespace coopdrive
