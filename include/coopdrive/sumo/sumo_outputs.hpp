#pragma once

// STL
#include <string>
#include <vector>

namespace coopdrive {
namespace sumo {

/// One output a scenario's SUMO files name, and where this run puts it.
struct RedirectedOutput {
  std::string source;  ///< the file that names it (the .sumocfg or an additional file)
  std::string what;    ///< the option ("tripinfo-output") or element and attribute ("e1Detector file")
  std::string from;    ///< the path as written there
  std::string to;      ///< the absolute path this run writes instead
};

/// How SUMO is started on a scenario's .sumocfg so that nothing it writes
/// lands outside the run folder (docs/scenarios.md, "Stock scenarios").
struct RunFiles {
  /// Command-line options that override the .sumocfg's outputs ("--tripinfo-output", path, ...).
  std::vector<std::string> args;
  /// The .sumocfg's additional files, absolute; those that name outputs
  /// replaced by rewritten copies in the run folder. SUMO's command-line
  /// --additional-files replaces the .sumocfg's list, so it gets all of them.
  std::vector<std::string> additional_files;
  std::vector<RedirectedOutput> outputs;
};

/// Reads the .sumocfg (and its additional files) and redirects every output
/// they name into `run_dir`/sumo_outputs/, whatever its path (relative,
/// absolute, or under an output-prefix): the options of the <output> section
/// and <report>'s logs; in additional files the `file` of detectors, mean
/// data, route and vType probes, a calibrator's `output`, a timed event's
/// `dest`. Two outputs of one name share one file, as SUMO itself does.
/// Relative input references in a rewritten additional file (`href`, a
/// rerouter's or VSS's `file`) are made absolute.
/// @throws std::invalid_argument naming the file if the .sumocfg or an
///         additional file cannot be read or parsed.
/// `own`: output options the caller sets itself ("fcd-output", "error-log"):
/// SUMO refuses an option given twice, so the .sumocfg's value of one of
/// them is left to the caller's and reported with `to` "(this run's own)".
RunFiles redirectOutputs(const std::string& sumo_config, const std::string& run_dir,
                         const std::vector<std::string>& own = {});

}  // namespace sumo
}  // namespace coopdrive
