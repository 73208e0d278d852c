#include "coopdrive/dmm/params.hpp"
#include "coopdrive/common/param_check.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace dmm {

namespace {
const common::ParamCheck check("DmmParams");
}  // namespace

void DmmParams::validate() const {
  check(cruise_speed > 0.0, "cruise_speed", "must be > 0", cruise_speed);
  check(static_speed > 0.0, "static_speed", "must be > 0", static_speed);
  check(obstacle_range > 0.0, "obstacle_range", "must be > 0", obstacle_range);
  check(faster_margin >= 0.0, "faster_margin", "must be >= 0", faster_margin);
  check(slower_margin > faster_margin, "slower_margin", "must be > faster_margin (hysteresis)", slower_margin);
  check(keep_standstill > 0.0, "keep_standstill", "must be > 0", keep_standstill);
  check(keep_time_gap >= 0.0, "keep_time_gap", "must be >= 0", keep_time_gap);
  check(gap_min > 0.0, "gap_min", "must be > 0", gap_min);
  check(gap_time_front >= 0.0, "gap_time_front", "must be >= 0", gap_time_front);
  check(gap_time_rear >= 0.0, "gap_time_rear", "must be >= 0", gap_time_rear);
  check(gap_ttc_min > 0.0, "gap_ttc_min", "must be > 0", gap_ttc_min);
  check(olv_gap_min > 0.0, "olv_gap_min", "must be > 0", olv_gap_min);
  check(abort_decel > 0.0, "abort_decel", "must be > 0", abort_decel);
  check(abort_gap_min > 0.0 && abort_gap_min <= gap_min, "abort_gap_min", "must be in (0, gap_min]", abort_gap_min);
  check(abort_gap_time >= 0.0 && abort_gap_time <= std::min(gap_time_front, gap_time_rear), "abort_gap_time",
        "must be in [0, min(gap_time_front, gap_time_rear)]", abort_gap_time);
  check(done_offset > 0.0, "done_offset", "must be > 0", done_offset);
  check(return_margin > 0.0, "return_margin", "must be > 0", return_margin);
  check(retry_after_abort >= 0.0, "retry_after_abort", "must be >= 0", retry_after_abort);
  check(stop_standoff >= 5.0, "stop_standoff", "must be >= 5 (stop at least 5 m behind a static obstacle)",
        stop_standoff);
  check(olv_gap_min <= stop_standoff, "olv_gap_min", "must be <= stop_standoff (a stopped ego can pull out)",
        olv_gap_min);
  check(stop_line_range > 0.0, "stop_line_range", "must be > 0", stop_line_range);
  check(change_timeout > 0.0, "change_timeout", "must be > 0", change_timeout);
  check(queue_range >= stop_line_range, "queue_range", "must be >= stop_line_range", queue_range);
  check(destination_min > 0.0, "destination_min", "must be > 0", destination_min);
  check(destination_decel > 0.0, "destination_decel", "must be > 0", destination_decel);
  check(destination_margin >= 0.0, "destination_margin", "must be >= 0", destination_margin);
  check(threat_ttc > 0.0, "threat_ttc", "must be > 0", threat_ttc);
  check(threat_distance > 0.0, "threat_distance", "must be > 0", threat_distance);
  check(threat_time_gap >= 0.0, "threat_time_gap", "must be >= 0", threat_time_gap);
}

DmmParams loadDmmParams(const std::string& yaml_path) {
  using common::requireValue;
  const YAML::Node n = common::requireNode(common::loadYamlFile(yaml_path), "dmm", yaml_path);
  const std::string c = yaml_path + ":dmm";
  common::KnownKeys known(n, c);  // a key not read below is refused (did you mean ...)
  DmmParams p;
  p.cruise_speed = requireValue<double>(n, "cruise_speed", c);
  p.static_speed = requireValue<double>(n, "static_speed", c);
  p.obstacle_range = requireValue<double>(n, "obstacle_range", c);
  p.slower_margin = requireValue<double>(n, "slower_margin", c);
  p.faster_margin = requireValue<double>(n, "faster_margin", c);
  p.keep_standstill = requireValue<double>(n, "keep_standstill", c);
  p.keep_time_gap = requireValue<double>(n, "keep_time_gap", c);
  p.gap_min = requireValue<double>(n, "gap_min", c);
  p.gap_time_front = requireValue<double>(n, "gap_time_front", c);
  p.gap_time_rear = requireValue<double>(n, "gap_time_rear", c);
  p.gap_ttc_min = requireValue<double>(n, "gap_ttc_min", c);
  p.olv_gap_min = requireValue<double>(n, "olv_gap_min", c);
  p.abort_decel = requireValue<double>(n, "abort_decel", c);
  p.abort_gap_min = requireValue<double>(n, "abort_gap_min", c);
  p.abort_gap_time = requireValue<double>(n, "abort_gap_time", c);
  p.done_offset = requireValue<double>(n, "done_offset", c);
  p.return_margin = requireValue<double>(n, "return_margin", c);
  p.retry_after_abort = requireValue<double>(n, "retry_after_abort", c);
  p.stop_standoff = requireValue<double>(n, "stop_standoff", c);
  p.stop_line_range = requireValue<double>(n, "stop_line_range", c);
  p.queue_range = requireValue<double>(n, "queue_range", c);
  p.change_timeout = requireValue<double>(n, "change_timeout", c);
  p.destination_min = requireValue<double>(n, "destination_min", c);
  p.destination_decel = requireValue<double>(n, "destination_decel", c);
  p.destination_margin = requireValue<double>(n, "destination_margin", c);
  p.threat_ttc = requireValue<double>(n, "threat_ttc", c);
  p.threat_distance = requireValue<double>(n, "threat_distance", c);
  p.threat_time_gap = requireValue<double>(n, "threat_time_gap", c);
  known.check();
  return common::validatedFrom(yaml_path, p);
}

}  // namespace dmm
}  // namespace coopdrive
