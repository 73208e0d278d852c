#include "coopdrive/world/mapem_match.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <cstdio>
#include <cstdlib>

#include "coopdrive/infra/mapem.hpp"

namespace coopdrive {
namespace world {

namespace its = v2x::its;
using Eigen::Vector2d;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Vector2d point{0.0, 0.0};
  Vector2d direction{1.0, 0.0};
  bool inside = false;  ///< the foot lies on the polyline, not beyond an end
};

Nearest nearestOn(const std::vector<Vector2d>& line, const Vector2d& p) {
  Nearest best;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vector2d a = line[i - 1], d = line[i] - a;
    const double len2 = d.squaredNorm();
    if (len2 <= 0.0) continue;
    const double u = (p - a).dot(d) / len2;
    const double uc = std::clamp(u, 0.0, 1.0);
    const Vector2d q = a + uc * d;
    const double dist = (p - q).norm();
    if (dist < best.distance) {
      best.distance = dist;
      best.point = q;
      best.direction = d.normalized();
      const double len = std::sqrt(len2), tol = 0.5;  // [m] a foot this far beyond an end still counts
      best.inside = (u * len >= -tol || i > 1) && ((u - 1.0) * len <= tol || i + 1 < line.size());
    }
  }
  return best;
}

double angleBetween(const Vector2d& a, const Vector2d& b) {
  return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))) * 180.0 / kPi;
}

struct MapemLane {
  int id = 0;
  bool ingress = false;
  std::vector<Vector2d> points;  ///< map frame, before the fit
};

struct MapLane {
  std::string id;
  std::vector<Vector2d> ingress_form, egress_form;  ///< from its end upstream / from its start
};

Vector2d apply(double theta, const Vector2d& t, const Vector2d& centre, const Vector2d& p) {
  const double c = std::cos(theta), s = std::sin(theta);
  const Vector2d d = p - centre;
  return centre + Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y()) + t;
}
}  // namespace

std::string MapemMatch::laneOf(int mapem_lane) const {
  for (const LaneMatch& m : lanes)
    if (m.mapem_lane == mapem_lane) return m.lane;
  return "";
}

std::optional<int> MapemMatch::mapemLaneOf(const std::string& lane) const {
  for (const LaneMatch& m : lanes)
    if (m.lane == lane) return m.mapem_lane;
  return std::nullopt;
}

std::optional<int> MapemMatch::signalGroup(const its::IntersectionGeometry& geometry, const std::string& from,
                                           const std::string& to) const {
  const std::optional<int> a = mapemLaneOf(from), b = mapemLaneOf(to);
  if (!a || !b) return std::nullopt;
  for (const its::GenericLane& l : geometry.laneSet.items) {
    if (l.laneID != *a || !l.connectsTo) continue;
    for (const its::Connection& c : l.connectsTo->items)
      if (c.connectingLane.lane == *b && c.signalGroup) return static_cast<int>(c.signalGroup->value);
  }
  return std::nullopt;
}

MapemMatch matchMapem(const its::IntersectionGeometry& geometry, const map::HdMap& net,
                      const map::Projection& projection, const MapemMatchParams& params) {
  MapemMatch out;
  // A reference point that is unavailable (900000001 / 1800000001) or near a pole (no tangent
  // plane for the node offsets): nothing to place the lanes by.
  const std::int64_t lat = geometry.refPoint.lat, lon = geometry.refPoint.long_;
  if (std::abs(lat) > 890000000 || std::abs(lon) > 1800000000) {
    out.problems.push_back("the reference point (" + std::to_string(lat) + ", " + std::to_string(lon) +
                           ") is unavailable or beyond 89 degree: the MAPEM is not used");
    return out;
  }
  const Vector2d ref = projection.toXY({map::fromTenthMicroDegree(lat), map::fromTenthMicroDegree(lon)});
  if (!ref.allFinite()) {
    out.problems.push_back("the reference point does not project onto the map: the MAPEM is not used");
    return out;
  }
  std::vector<MapemLane> mlanes;
  for (const its::GenericLane& l : geometry.laneSet.items) {
    MapemLane m;
    m.id = static_cast<int>(l.laneID.value);
    m.ingress = l.laneAttributes.directionalUse.bits.size() == 2 && l.laneAttributes.directionalUse.bits[0];
    m.points = infra::lanePoints(l, geometry.refPoint, projection);
    if (m.points.size() < 2) {
      out.problems.push_back("lane " + std::to_string(m.id) + ": no node list of two nodes or more: not used");
      continue;
    }
    // Every node within twice the search radius of the reference point (a lane described from
    // the junction, as MAPEMs are): a node far off (an absolute lat / lon anywhere) would cut the
    // lane into millions of points and fit nothing.
    const bool near = std::all_of(m.points.begin(), m.points.end(), [&](const Vector2d& p) {
      return p.allFinite() && (p - ref).norm() <= 2.0 * params.search_radius;
    });
    if (!near) {
      out.problems.push_back("lane " + std::to_string(m.id) + ": a node beyond " +
                             std::to_string(static_cast<int>(2.0 * params.search_radius)) +
                             " m of the reference point: not used");
      continue;
    }
    mlanes.push_back(std::move(m));
  }
  std::vector<MapLane> cands;
  for (const auto& [id, lane] : net.lanes()) {
    if (lane.internal || lane.shape.size() < 2) continue;
    if ((lane.shape.front() - ref).norm() > params.search_radius && (lane.shape.back() - ref).norm() > params.search_radius)
      continue;
    MapLane c;
    c.id = id;
    c.egress_form = lane.shape;
    c.ingress_form.assign(lane.shape.rbegin(), lane.shape.rend());
    cands.push_back(std::move(c));
  }
  // 1a. A coarse fit by votes: for each rotation in +-max_rotation (0.5 degree steps), every
  // pair of a MAPEM lane's first node and a map lane end of its kind and heading proposes a
  // translation; the translation most MAPEM lanes agree on (within 0.4 m) wins. Nearest points
  // alone lock onto the neighbour lane once the frame is off by half a lane width.
  double theta = 0.0;
  Vector2d t(0.0, 0.0);
  int best_support = 0;
  {
    double best_norm = std::numeric_limits<double>::infinity();
    const int steps = static_cast<int>(std::round(params.max_rotation / 0.5));
    for (int k = -steps; k <= steps; ++k) {
      const double th = k * 0.5 * kPi / 180.0;
      std::vector<std::pair<std::size_t, Vector2d>> proposals;  // (MAPEM lane index, translation)
      for (std::size_t i = 0; i < mlanes.size(); ++i) {
        const MapemLane& m = mlanes[i];
        const Vector2d p0 = apply(th, Vector2d::Zero(), ref, m.points[0]);
        const Vector2d d0 = (apply(th, Vector2d::Zero(), ref, m.points[1]) - p0).normalized();
        for (const MapLane& c : cands) {
          const std::vector<Vector2d>& form = m.ingress ? c.ingress_form : c.egress_form;
          const Vector2d tr = form.front() - p0;
          if (tr.norm() > params.max_shift) continue;
          if (angleBetween(d0, (form[1] - form[0]).normalized()) > 10.0) continue;
          proposals.emplace_back(i, tr);
        }
      }
      for (const auto& [i, tr] : proposals) {
        std::vector<bool> agrees(mlanes.size(), false);
        for (const auto& [j, other] : proposals)
          if ((other - tr).norm() < 0.4) agrees[j] = true;
        const int support = static_cast<int>(std::count(agrees.begin(), agrees.end(), true));
        const double norm = tr.norm() + std::abs(th);
        if (support > best_support || (support == best_support && norm < best_norm)) {
          best_support = support;
          best_norm = norm;
          theta = th;
          t = tr;
        }
      }
    }
  }
  // Too few lanes agree: the MAPEM does not fit the map within the searched frame errors
  // (another intersection, or a survey off by more): nothing is matched rather than a guess.
  // Three lanes, or all of a smaller MAPEM (a junction of one ingress and one egress lane: both;
  // a single lane is never enough, a shift of one lane width would fit it as well).
  const int n = static_cast<int>(mlanes.size());
  const int needed = n < 2 ? 2 : std::max(std::min(3, n), static_cast<int>(std::ceil(0.5 * static_cast<double>(n))));
  if (best_support < needed) {
    std::ostringstream why;
    why << "the MAPEM does not fit the map: the best rotation and shift (within " << params.max_rotation << " degree and "
        << params.max_shift << " m) agree with " << best_support << " of its " << mlanes.size() << " lanes: none used";
    out.problems.push_back(why.str());
    return out;
  }
  // 1b. Refined by iterated closest points over the lanes' points every 5 m, pairs within 1 m
  // only: a lane of the MAPEM the map does not have (or one between two) cannot pull it.
  std::vector<MapemLane> dense = mlanes;
  for (MapemLane& m : dense) {
    std::vector<Vector2d> d;
    for (std::size_t i = 1; i < m.points.size(); ++i) {
      const Vector2d a = m.points[i - 1], b = m.points[i];
      const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 5.0)));
      for (int k = 0; k < pieces; ++k) d.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
    }
    d.push_back(m.points.back());
    m.points = d;
  }
  for (int it = 0; it < params.fit_iterations; ++it) {
    const double gate = 1.0;
    std::vector<std::pair<Vector2d, Vector2d>> pairs;  // (fitted MAPEM node, map point)
    for (const MapemLane& m : dense) {
      for (std::size_t i = 0; i < m.points.size(); ++i) {
        const Vector2d p = apply(theta, t, ref, m.points[i]);
        const std::size_t j = i + 1 < m.points.size() ? i + 1 : i;
        const std::size_t k = i + 1 < m.points.size() ? i : i - 1;
        const Vector2d dir = (apply(theta, t, ref, m.points[j]) - apply(theta, t, ref, m.points[k])).normalized();
        Nearest best;
        for (const MapLane& c : cands) {
          const Nearest n = nearestOn(m.ingress ? c.ingress_form : c.egress_form, p);
          if (n.distance < best.distance && angleBetween(n.direction, dir) < 45.0) best = n;
        }
        if (best.distance < gate) pairs.emplace_back(p, best.point);
      }
    }
    if (pairs.size() < 3) break;
    Vector2d cp(0.0, 0.0), cq(0.0, 0.0);
    for (const auto& [p, q] : pairs) {
      cp += p;
      cq += q;
    }
    cp /= static_cast<double>(pairs.size());
    cq /= static_cast<double>(pairs.size());
    double sdot = 0.0, scross = 0.0;
    for (const auto& [p, q] : pairs) {
      const Vector2d a = p - cp, b = q - cq;
      sdot += a.dot(b);
      scross += a.x() * b.y() - a.y() * b.x();
    }
    const double dtheta = std::atan2(scross, sdot);
    // New transform: p -> R(dtheta) (T(p) - cp) + cq, composed with the old one about ref.
    const Vector2d shifted = apply(dtheta, Vector2d::Zero(), cp, apply(theta, t, ref, ref)) + (cq - cp);
    theta += dtheta;
    t = shifted - ref;
    if (std::abs(dtheta) < 1e-6 && (cq - cp).norm() < 1e-4) break;
  }
  out.fit_rotation = theta * 180.0 / kPi;
  out.fit_translation = t;
  // 2. Each MAPEM lane against each map lane.
  std::map<std::string, std::pair<double, std::size_t>> taken;  // map lane -> (score, index in out.lanes)
  for (const MapemLane& m : mlanes) {
    std::vector<Vector2d> p;
    for (const Vector2d& q : m.points) p.push_back(apply(theta, t, ref, q));
    const Vector2d dir0 = (p[1] - p[0]).normalized();
    struct Score {
      double mean;
      std::string lane;
    };
    std::vector<Score> scores;
    double nearest_seen = std::numeric_limits<double>::infinity();
    for (const MapLane& c : cands) {
      const std::vector<Vector2d>& form = m.ingress ? c.ingress_form : c.egress_form;
      const double end = (p[0] - form.front()).norm();
      nearest_seen = std::min(nearest_seen, end);
      if (end > params.max_end_distance) continue;
      if (angleBetween(dir0, (form[1] - form[0]).normalized()) > params.max_heading) continue;
      double sum = 0.0;
      int n = 0;
      for (const Vector2d& q : p) {
        const Nearest near = nearestOn(form, q);
        if (!near.inside) continue;  // beyond the map lane's length: the MAPEM's lane goes on
        sum += near.distance;
        ++n;
      }
      if (n < 2) continue;
      scores.push_back({sum / n, c.id});
    }
    std::sort(scores.begin(), scores.end(), [](const Score& a, const Score& b) { return a.mean < b.mean; });
    std::ostringstream why;
    why.precision(3);
    // Two map lanes about as near (within twice the distance a match may have): ambiguous,
    // whether or not either is near enough (a lane between two lanes is both's and neither's).
    if (scores.size() > 1 && scores[1].mean <= 2.0 * params.max_mean_distance &&
        scores[1].mean - scores[0].mean < params.ambiguity_margin) {
      why << "lane " << m.id << ": ambiguous: " << scores[0].lane << " (" << scores[0].mean << " m) and "
          << scores[1].lane << " (" << scores[1].mean << " m): not used";
      out.problems.push_back(why.str());
      continue;
    }
    if (scores.empty() || scores.front().mean > params.max_mean_distance) {
      why << "lane " << m.id << ": matches no map lane (" << (scores.empty() ? "no lane end within " : "best ")
          << (scores.empty() ? params.max_end_distance : scores.front().mean) << " m)";
      out.problems.push_back(why.str());
      continue;
    }
    const auto it = taken.find(scores[0].lane);
    if (it != taken.end()) {
      out.problems.push_back("lane " + std::to_string(m.id) + " and lane " +
                             std::to_string(out.lanes[it->second.second].mapem_lane) + " both match " +
                             scores[0].lane + ": neither used");
      out.lanes[it->second.second].lane.clear();
      continue;
    }
    taken[scores[0].lane] = {scores[0].mean, out.lanes.size()};
    out.lanes.push_back({m.id, scores[0].lane, m.ingress, scores[0].mean});
  }
  out.lanes.erase(std::remove_if(out.lanes.begin(), out.lanes.end(), [](const LaneMatch& l) { return l.lane.empty(); }),
                  out.lanes.end());
  return out;
}

}  // namespace world
}  // namespace coopdrive
