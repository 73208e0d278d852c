#include "coopdrive/v2x/step_frame.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace coopdrive {
namespace v2x {

namespace {

void put32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
std::uint32_t get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return v;
}
void putDouble(std::vector<std::uint8_t>& b, double d) {
  std::uint64_t v = 0;
  std::memcpy(&v, &d, sizeof v);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
double getDouble(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  double d = 0.0;
  std::memcpy(&d, &v, sizeof d);
  return d;
}

}  // namespace

std::vector<std::uint8_t> encodeFrame(const StepFrame& f) {
  if (!std::isfinite(f.step)) throw std::invalid_argument("[encodeFrame] step is not finite");
  if (f.kind == FrameKind::kEnd && !f.payload.empty())
    throw std::invalid_argument("[encodeFrame] an end frame carries no payload");
  std::vector<std::uint8_t> b;
  b.reserve(kStepFrameHeader + f.payload.size());
  put32(b, kStepFrameMagic);
  b.push_back(kStepFrameVersion);
  b.push_back(static_cast<std::uint8_t>(f.kind));
  b.push_back(0);
  b.push_back(0);
  putDouble(b, f.step);
  put32(b, f.index);
  b.insert(b.end(), f.payload.begin(), f.payload.end());
  return b;
}

std::vector<std::vector<std::uint8_t>> encodeStep(double step, const std::vector<std::vector<std::uint8_t>>& datagrams) {
  std::vector<std::vector<std::uint8_t>> frames;
  frames.reserve(datagrams.size() + 1);
  for (std::size_t i = 0; i < datagrams.size(); ++i)
    frames.push_back(encodeFrame({step, FrameKind::kData, static_cast<std::uint32_t>(i), datagrams[i]}));
  frames.push_back(encodeFrame({step, FrameKind::kEnd, static_cast<std::uint32_t>(datagrams.size()), {}}));
  return frames;
}

bool isStepFrame(const std::uint8_t* data, std::size_t size) {
  return size >= 4 && get32(data) == kStepFrameMagic;
}

std::optional<StepFrame> decodeFrame(const std::uint8_t* data, std::size_t size) {
  if (size < kStepFrameHeader || !isStepFrame(data, size)) return std::nullopt;
  if (data[4] != kStepFrameVersion || data[5] > static_cast<std::uint8_t>(FrameKind::kEnd) || data[6] != 0 ||
      data[7] != 0)
    return std::nullopt;
  StepFrame f;
  f.kind = static_cast<FrameKind>(data[5]);
  f.step = getDouble(data + 8);
  f.index = get32(data + 16);
  if (!std::isfinite(f.step)) return std::nullopt;
  if (f.kind == FrameKind::kEnd && size != kStepFrameHeader) return std::nullopt;
  f.payload.assign(data + kStepFrameHeader, data + size);
  return f;
}

long long StepAssembler::key(double t) { return std::llround(t * 1e6); }

StepAssembler::Added StepAssembler::add(const StepFrame& f) {
  if (key(f.step) <= key(taken_)) {
    late_++;
    return Added::kLate;
  }
  Step& s = steps_[key(f.step)];
  s.t = f.step;
  if (f.kind == FrameKind::kEnd) {
    if (s.count) {
      duplicates_++;
      return Added::kDuplicate;
    }
    s.count = f.index;
    return Added::kNew;
  }
  if (!s.data.emplace(f.index, f.payload).second) {
    duplicates_++;
    return Added::kDuplicate;
  }
  return Added::kNew;
}

bool StepAssembler::ended(double t) const {
  const auto it = steps_.find(key(t));
  return it != steps_.end() && it->second.count.has_value();
}

std::optional<double> StepAssembler::earliestEnded() const {
  for (const auto& [k, s] : steps_)
    if (s.count) return s.t;
  return std::nullopt;
}

bool StepAssembler::complete(double t) const {
  const long long k = key(t);
  if (k <= key(taken_)) return false;
  const auto it = steps_.find(k);
  if (it != steps_.end() && it->second.count) {
    const Step& s = it->second;
    // every index below the count is here (indices at or above it are not of this step)
    const auto end = s.data.lower_bound(*s.count);
    if (static_cast<std::uint32_t>(std::distance(s.data.begin(), end)) == *s.count) return true;
  }
  for (auto later = steps_.upper_bound(k); later != steps_.end(); ++later)
    if (later->second.count) return true;
  return false;
}

std::vector<std::vector<std::uint8_t>> StepAssembler::take(double t) {
  std::vector<std::vector<std::uint8_t>> out;
  const long long k = key(t);
  for (auto it = steps_.begin(); it != steps_.end() && it->first <= k;) {
    Step& s = it->second;
    if (it->first == k) {
      const std::uint32_t n = s.count.value_or(0);
      for (auto& [index, payload] : s.data) {
        if (s.count && index >= n) break;
        out.push_back(std::move(payload));
      }
      if (s.count && out.size() < n) lost_ += n - out.size();
    } else {
      lost_ += s.count.value_or(static_cast<std::uint32_t>(s.data.size()));  // an earlier step never taken
    }
    it = steps_.erase(it);
  }
  taken_ = t;
  return out;
}

}  // namespace v2x
}  // namespace coopdrive
