#include "coopdrive/eval/contact.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace coopdrive {
namespace eval {

namespace {

struct Box {
  double cx, cy, ux, uy, hl, hw;  // centre, unit heading, half length, half width
};

Box toBox(const Footprint& f) {
  if (!std::isfinite(f.front_x) || !std::isfinite(f.front_y) || !std::isfinite(f.yaw))
    throw std::invalid_argument("[eval::overlaps] vehicle '" + f.id + "' has a non-finite pose");
  if (!(f.length > 0.0) || !(f.width > 0.0) || !std::isfinite(f.length) || !std::isfinite(f.width))
    throw std::invalid_argument("[eval::overlaps] vehicle '" + f.id + "' needs length and width > 0");
  Box b;
  b.ux = std::cos(f.yaw);
  b.uy = std::sin(f.yaw);
  b.hl = 0.5 * f.length;
  b.hw = 0.5 * f.width;
  b.cx = f.front_x - b.hl * b.ux;
  b.cy = f.front_y - b.hl * b.uy;
  return b;
}

// The half extent of box b projected on the unit axis (ax, ay).
double radius(const Box& b, double ax, double ay) {
  return b.hl * std::abs(b.ux * ax + b.uy * ay) + b.hw * std::abs(-b.uy * ax + b.ux * ay);
}

double boxDepth(const Box& p, const Box& q) {
  const double dx = q.cx - p.cx, dy = q.cy - p.cy;
  const double axes[4][2] = {{p.ux, p.uy}, {-p.uy, p.ux}, {q.ux, q.uy}, {-q.uy, q.ux}};
  double depth = std::numeric_limits<double>::infinity();
  for (const auto& a : axes) {
    const double gap = radius(p, a[0], a[1]) + radius(q, a[0], a[1]) - std::abs(dx * a[0] + dy * a[1]);
    depth = std::min(depth, gap);  // <= 0 on a separating axis
  }
  return depth;
}

}  // namespace

bool overlaps(const Footprint& p, const Footprint& q, double tolerance, double* depth) {
  const double d = boxDepth(toBox(p), toBox(q));
  if (depth != nullptr) *depth = std::max(0.0, d);
  return d > tolerance;
}

std::vector<Contact> findContacts(const std::vector<Footprint>& vehicles, const std::set<std::string>& avs,
                                  double near_range, double tolerance) {
  if (!(near_range >= 0.0)) throw std::invalid_argument("[eval::findContacts] near_range must be >= 0 [m]");
  struct Item {
    const Footprint* f;
    Box b;
    double r;  // bounding-circle radius
  };
  std::vector<Item> items;
  std::set<std::string> seen;
  for (const Footprint& f : vehicles) {
    if (!seen.insert(f.id).second) continue;
    const Box b = toBox(f);
    items.push_back({&f, b, std::hypot(b.hl, b.hw)});
  }
  // Which vehicles are near an AV (an AV is near itself).
  std::vector<bool> near(items.size(), false);
  for (const Item& av : items) {
    if (!avs.count(av.f->id)) continue;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (!near[i] && std::hypot(items[i].f->front_x - av.f->front_x, items[i].f->front_y - av.f->front_y) <= near_range)
        near[i] = true;
  }
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < items.size(); ++i) order.push_back(i);
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return items[i].b.cx - items[i].r < items[j].b.cx - items[j].r; });
  std::vector<Contact> out;
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const Item& p = items[order[oi]];
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const Item& q = items[order[oj]];
      if (q.b.cx - q.r > p.b.cx + p.r) break;  // sorted by left edge: no later one meets p either
      if (!near[order[oi]] && !near[order[oj]]) continue;
      if (std::hypot(q.b.cx - p.b.cx, q.b.cy - p.b.cy) > p.r + q.r) continue;
      const double d = boxDepth(p.b, q.b);
      if (d <= tolerance) continue;
      Contact c;
      c.a = std::min(p.f->id, q.f->id);
      c.b = std::max(p.f->id, q.f->id);
      c.depth = d;
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(), [](const Contact& x, const Contact& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  return out;
}

std::vector<ContactEpisode> ContactTracker::step(double t, const std::vector<Contact>& boxes,
                                                 const std::vector<std::pair<std::string, std::string>>& sumo) {
  std::map<std::pair<std::string, std::string>, ContactEpisode> now;
  for (const Contact& c : boxes) {
    ContactEpisode& e = now[{c.a, c.b}];
    e.box = true;
    e.depth = std::max(e.depth, c.depth);
  }
  for (const auto& [x, y] : sumo) {
    if (x == y) continue;
    now[{std::min(x, y), std::max(x, y)}].sumo = true;
  }
  std::vector<ContactEpisode> began;
  std::map<std::pair<std::string, std::string>, std::size_t> still;
  for (auto& [pair, e] : now) {
    const auto it = open_.find(pair);
    if (it != open_.end()) {  // goes on: what the other check saw joins the episode
      ContactEpisode& old = episodes_[it->second];
      old.box = old.box || e.box;
      old.sumo = old.sumo || e.sumo;
      old.depth = std::max(old.depth, e.depth);
      still[pair] = it->second;
      continue;
    }
    e.a = pair.first;
    e.b = pair.second;
    e.t_begin = t;
    still[pair] = episodes_.size();
    episodes_.push_back(e);
    began.push_back(e);
  }
  open_ = std::move(still);
  return began;
}

}  // namespace eval
}  // namespace coopdrive
