// sumo_outputs: where a scenario's SUMO outputs go in a run (sumo::redirectOutputs),
// for the Python tools that start SUMO themselves (coopdrive_tools.check's
// preflight, coopdrive_tools.sumo.baseline): one implementation for all.
//
//   sumo_outputs <file.sumocfg> <run folder> [OWN_OPTION...]
//
// OWN_OPTION: an output option the caller passes SUMO itself (error-log, ...).
// Writes the rewritten additional files into <run folder>/sumo_inputs and prints
// JSON: {"args": [...], "additional_files": [...], "outputs": [{source, what, from, to}]}.
#include <iostream>
#include <string>
#include <vector>

#include "coopdrive/common/json.hpp"
#include "coopdrive/sumo/sumo_outputs.hpp"

namespace {
using coopdrive::common::jsonQuoted;
std::string quoted(const std::string& s) { return jsonQuoted(s); }
}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: sumo_outputs <file.sumocfg> <run folder> [OWN_OPTION...]\n"
                            "  prints the SUMO options and additional files that put every output the\n"
                            "  .sumocfg and its additional files name into <run folder>/sumo_outputs (JSON);\n"
                            "  OWN_OPTION (e.g. error-log): an output option the caller gives SUMO itself\n";
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << usage;
    return 0;
  }
  if (argc < 3) {
    std::cerr << usage;
    return 2;
  }
  try {
    const std::vector<std::string> own(argv + 3, argv + argc);
    const coopdrive::sumo::RunFiles r = coopdrive::sumo::redirectOutputs(argv[1], argv[2], own);
    std::cout << "{\"args\": [";
    for (std::size_t i = 0; i < r.args.size(); ++i) std::cout << (i ? ", " : "") << quoted(r.args[i]);
    std::cout << "], \"additional_files\": [";
    for (std::size_t i = 0; i < r.additional_files.size(); ++i)
      std::cout << (i ? ", " : "") << quoted(r.additional_files[i]);
    std::cout << "], \"outputs\": [";
    for (std::size_t i = 0; i < r.outputs.size(); ++i) {
      const auto& o = r.outputs[i];
      std::cout << (i ? ", " : "") << "{\"source\": " << quoted(o.source) << ", \"what\": " << quoted(o.what)
                << ", \"from\": " << quoted(o.from) << ", \"to\": " << quoted(o.to) << "}";
    }
    std::cout << "]}\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sumo_outputs: " << e.what() << "\n";
    return 1;
  }
}
