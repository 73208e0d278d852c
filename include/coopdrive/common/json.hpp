#pragma once
// The few JSON pieces the C++ writers need (kpi.json, the tools' output): one
// escaping rule and one number format for all of them.

// STL
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace coopdrive {
namespace common {

/// `s` as a JSON string: quotes and backslashes escaped, control characters dropped.
inline std::string jsonQuoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) o += c;
  }
  return o + "\"";
}

/// `v` as a JSON number with `digits` significant digits; null when not finite.
inline std::string jsonNumber(double v, int digits = 10) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace common
}  // namespace coopdrive
