#include "coopdrive/common/param_source.hpp"

// STL
#include <algorithm>
#include <stdexcept>

// ours
#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace common {

namespace {
void leafKeys(const YAML::Node& n, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& kv : n) {
    const std::string name = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap())
      leafKeys(kv.second, name + "/", out);
    else
      out.push_back(name);
  }
}
}  // namespace

YamlParamSource::YamlParamSource(std::string path) : path_(std::move(path)), root_(loadYamlFile(path_)) {
  if (!root_.IsMap()) throw std::runtime_error(path_ + ": not a mapping of keys");
}

YAML::Node YamlParamSource::scalar(const std::string& name) const {
  read_.push_back(name);
  YAML::Node n = root_;
  std::size_t from = 0;
  while (true) {
    const std::size_t slash = name.find('/', from);
    const std::string key = name.substr(from, slash == std::string::npos ? std::string::npos : slash - from);
    if (!n.IsMap() || !n[key].IsDefined() || n[key].IsNull()) {
      std::vector<std::string> keys;
      leafKeys(root_, "", keys);
      const std::string close = closestKey(name, keys);
      throw std::invalid_argument(path_ + ": missing key '" + name + "'" +
                                  (close.empty() || close == name ? "" : " (the file has '" + close + "': misspelt?)"));
    }
    n.reset(n[key]);  // not n = n[key]: yaml-cpp's assignment would write into root_
    if (slash == std::string::npos) break;
    from = slash + 1;
  }
  if (!n.IsScalar()) throw std::invalid_argument(path_ + ": key '" + name + "' must be a single value");
  return n;
}

template <class T>
T YamlParamSource::as(const std::string& name, const char* kind) const {
  const YAML::Node n = scalar(name);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(path_ + ": key '" + name + "' has the wrong type: it must be " + kind + ", not '" +
                                n.Scalar() + "'");
  }
}

bool YamlParamSource::boolean(const std::string& name) const { return as<bool>(name, "true or false"); }
int YamlParamSource::integer(const std::string& name) const { return as<int>(name, "an integer"); }
double YamlParamSource::number(const std::string& name) const { return as<double>(name, "a number"); }
std::string YamlParamSource::text(const std::string& name) const { return as<std::string>(name, "a string"); }


void YamlParamSource::checkKnown() const {
  std::vector<std::string> keys;
  leafKeys(root_, "", keys);
  for (const std::string& k : keys) {
    if (std::find(read_.begin(), read_.end(), k) != read_.end()) continue;
    // The closest key of the same section (a sibling), compared by its own name.
    const std::size_t cut = k.rfind('/') == std::string::npos ? 0 : k.rfind('/') + 1;
    std::vector<std::string> siblings;
    for (const std::string& r : read_)
      if (r.size() > cut && r.compare(0, cut, k, 0, cut) == 0 && r.find('/', cut) == std::string::npos)
        siblings.push_back(r.substr(cut));
    const std::string leaf = closestKey(k.substr(cut), siblings);
    const std::string close = leaf.empty() ? "" : k.substr(0, cut) + leaf;
    throw std::invalid_argument(path_ + ": unknown key '" + k + "'" +
                                (close.empty() ? " (nothing reads it)" : " (did you mean '" + close + "'?)"));
  }
}

}  // namespace common
}  // namespace coopdrive
