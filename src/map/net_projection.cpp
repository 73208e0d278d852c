#include "coopdrive/map/net_projection.hpp"

#include <proj.h>
#include <zlib.h>

// pugixml
#include <pugixml.hpp>

// STL
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace coopdrive {
namespace map {

namespace {
/// The file's bytes, gunzipped if it is gzip (zlib reads a plain file as it is).
std::string readAll(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) throw std::runtime_error("[readNetLocation] cannot read '" + path + "'");
  std::string out;
  std::vector<char> buf(1 << 16);
  int n = 0;
  while ((n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()))) > 0) out.append(buf.data(), static_cast<std::size_t>(n));
  const bool bad = n < 0;
  gzclose(f);
  if (bad) throw std::runtime_error("[readNetLocation] '" + path + "' is truncated or not gzip");
  return out;
}
}  // namespace

std::optional<NetLocation> readNetLocation(const std::string& net_file) {
  const std::string text = readAll(net_file);
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_buffer(text.data(), text.size());
  if (!r) throw std::runtime_error("[readNetLocation] '" + net_file + "': " + r.description());
  const pugi::xml_node loc = doc.child("net").child("location");
  if (!loc) return std::nullopt;
  NetLocation l;
  l.proj_parameter = loc.attribute("projParameter").as_string("!");
  const std::string off = loc.attribute("netOffset").as_string("0,0");
  double x = 0.0, y = 0.0;
  char comma = 0;
  std::istringstream in(off);
  if (!(in >> x >> comma >> y) || comma != ',' || !std::isfinite(x) || !std::isfinite(y))
    throw std::runtime_error("[readNetLocation] '" + net_file + "': netOffset '" + off + "' is not \"x,y\"");
  l.net_offset = Eigen::Vector2d(x, y);
  return l;
}

struct NetProjection::Impl {
  PJ_CONTEXT* ctx = nullptr;
  PJ* pj = nullptr;  // WGS84 (lat, lon in degrees, normalised to lon, lat) -> the net's CRS
  std::mutex mutex;
};

NetProjection::NetProjection(const NetLocation& location) : impl_(new Impl), location_(location) {
  impl_->ctx = proj_context_create();
  std::string crs = location.proj_parameter;
  if (crs.find("+type=crs") == std::string::npos && crs.rfind("+proj", 0) == 0) crs += " +type=crs";
  PJ* raw = proj_create_crs_to_crs(impl_->ctx, "EPSG:4326", crs.c_str(), nullptr);
  if (raw != nullptr) {
    impl_->pj = proj_normalize_for_visualization(impl_->ctx, raw);  // (lon, lat) order
    proj_destroy(raw);
  }
  if (impl_->pj == nullptr) {
    const std::string why = proj_context_errno_string(impl_->ctx, proj_context_errno(impl_->ctx));
    proj_context_destroy(impl_->ctx);
    throw std::invalid_argument("[NetProjection] PROJ does not accept the net's projParameter '" +
                                location.proj_parameter + "': " + why);
  }
}

NetProjection::~NetProjection() {
  if (impl_->pj != nullptr) proj_destroy(impl_->pj);
  if (impl_->ctx != nullptr) proj_context_destroy(impl_->ctx);
}

GeoPoint NetProjection::toGeo(const Eigen::Vector2d& xy) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const Eigen::Vector2d p = xy - location_.net_offset;
  const PJ_COORD c = proj_trans(impl_->pj, PJ_INV, proj_coord(p.x(), p.y(), 0.0, 0.0));
  return {c.lpzt.phi, c.lpzt.lam};  // normalised: x = lon, y = lat
}

Eigen::Vector2d NetProjection::toXY(const GeoPoint& g) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const PJ_COORD c = proj_trans(impl_->pj, PJ_FWD, proj_coord(g.longitude, g.latitude, 0.0, 0.0));
  return Eigen::Vector2d(c.xy.x, c.xy.y) + location_.net_offset;
}

std::shared_ptr<const Projection> netProjection(const std::string& net_file, const GeoPoint& fallback_origin) {
  const std::optional<NetLocation> l = readNetLocation(net_file);
  if (!l || l->proj_parameter.empty() || l->proj_parameter == "!")
    return std::make_shared<LocalTangentPlane>(fallback_origin);
  try {
    return std::make_shared<NetProjection>(*l);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(net_file + ": " + e.what());
  }
}

}  // namespace map
}  // namespace coopdrive
