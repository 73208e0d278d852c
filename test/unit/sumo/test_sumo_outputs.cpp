#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <pugixml.hpp>

#include "coopdrive/sumo/sumo_outputs.hpp"

using namespace coopdrive;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path p;
  TempDir() {
    p = fs::temp_directory_path() / ("coopdrive_outputs_" + std::to_string(::getpid()) + "_" +
                                     std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(p);
  }
  ~TempDir() { fs::remove_all(p); }
};

void write(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f) << text;
}

std::string argAfter(const std::vector<std::string>& args, const std::string& opt) {
  auto it = std::find(args.begin(), args.end(), opt);
  return it == args.end() || it + 1 == args.end() ? std::string("<missing>") : *(it + 1);
}

// A scenario as public ones come: relative outputs in the .sumocfg and in a
// detector file one folder down, a shared detector output, one switched off,
// an absolute one elsewhere, and an output prefix.
struct Scenario {
  TempDir dir;
  fs::path cfg, run;
  Scenario() {
    cfg = dir.p / "scen" / "run.sumocfg";
    run = dir.p / "run";
    write(cfg, R"(<sumoConfiguration>
  <input>
    <net-file value="net.net.xml"/>
    <additional-files value="add/detectors.add.xml, vtypes.add.xml"/>
  </input>
  <output>
    <tripinfo-output value="tripinfos.xml"/>
    <tripinfo-output.write-unfinished value="true"/>
    <summary-output value="/dev/null"/>
    <output-prefix value="x_"/>
  </output>
  <report>
    <log value="logs/sumo_log.txt"/>
    <no-step-log value="true"/>
  </report>
</sumoConfiguration>)");
    write(dir.p / "scen" / "add" / "detectors.add.xml", R"(<additional>
  <e1Detector id="a" lane="1_0" pos="5" freq="60" file="e1_output.xml"/>
  <e1Detector id="b" lane="1_1" pos="5" freq="60" file="e1_output.xml"/>
  <laneAreaDetector id="c" lane="1_0" pos="5" length="20" freq="60" file=")" +
                                                        (dir.p / "elsewhere" / "e2.xml").string() + R"("/>
  <e1Detector id="d" lane="1_0" pos="9" freq="60" file="NUL"/>
  <rerouter id="r" edges="1" file="rerouter_def.xml"/>
</additional>)");
    write(dir.p / "scen" / "vtypes.add.xml", R"(<additional><vType id="car"/></additional>)");
  }
};

}  // namespace

TEST(RedirectOutputs, EveryOutputOfTheConfigAndItsAdditionalFilesGoesIntoTheRunFolder) {
  Scenario s;
  const sumo::RunFiles r = sumo::redirectOutputs(s.cfg.string(), s.run.string());
  const fs::path out = fs::absolute(s.run) / "sumo_outputs";
  EXPECT_EQ(argAfter(r.args, "--tripinfo-output"), (out / "tripinfos.xml").string());
  EXPECT_EQ(argAfter(r.args, "--log"), (out / "sumo_log.txt").string());
  // Not outputs: the sub-option's value, a switched-off output, the prefix (neutralised).
  EXPECT_EQ(argAfter(r.args, "--tripinfo-output.write-unfinished"), "<missing>");
  EXPECT_EQ(argAfter(r.args, "--summary-output"), "<missing>");
  EXPECT_EQ(argAfter(r.args, "--output-prefix"), "");
  // The detector file is rewritten into the run folder; the vTypes stay where they are.
  ASSERT_EQ(r.additional_files.size(), 2u);
  const fs::path copy = r.additional_files[0];
  EXPECT_EQ(copy.parent_path(), fs::absolute(s.run) / "sumo_inputs");
  EXPECT_EQ(r.additional_files[1], (s.dir.p / "scen" / "vtypes.add.xml").lexically_normal().string());
  pugi::xml_document d;
  ASSERT_TRUE(d.load_file(copy.c_str()));
  auto det = [&](const char* id) { return d.document_element().find_child_by_attribute("id", id); };
  EXPECT_EQ(std::string(det("a").attribute("file").value()), (out / "e1_output.xml").string());
  EXPECT_EQ(std::string(det("b").attribute("file").value()), (out / "e1_output.xml").string());  // shared
  EXPECT_EQ(std::string(det("c").attribute("file").value()), (out / "e2.xml").string());
  EXPECT_EQ(std::string(det("d").attribute("file").value()), "NUL");
  // The rerouter's definitions are an input: kept, and made absolute for the copy.
  EXPECT_EQ(std::string(det("r").attribute("file").value()),
            (s.dir.p / "scen" / "add" / "rerouter_def.xml").lexically_normal().string());
  // Reported: where each came from and went.
  ASSERT_EQ(r.outputs.size(), 4u);  // tripinfo, log, e1 (two detectors, one file), e2
  EXPECT_EQ(r.outputs[0].what, "tripinfo-output");
  EXPECT_EQ(r.outputs[0].from, "tripinfos.xml");
  EXPECT_EQ(r.outputs[2].what, "e1Detector file");
  EXPECT_TRUE(fs::is_directory(out));
  // Nothing was written next to the scenario.
  for (const auto& e : fs::recursive_directory_iterator(s.dir.p / "scen"))
    EXPECT_EQ(e.path().filename().string().find("output"), std::string::npos) << e.path();
}

TEST(RedirectOutputs, TwoOutputsOfOneNameInDifferentFoldersStayApart) {
  TempDir dir;
  const fs::path cfg = dir.p / "run.sumocfg";
  write(cfg, R"(<configuration><output><tripinfo-output value="a/out.xml"/><vehroute-output value="b/out.xml"/>
    </output></configuration>)");
  const sumo::RunFiles r = sumo::redirectOutputs(cfg.string(), (dir.p / "run").string());
  EXPECT_NE(argAfter(r.args, "--tripinfo-output"), argAfter(r.args, "--vehroute-output"));
  EXPECT_TRUE(r.additional_files.empty());
}

TEST(RedirectOutputs, AnOptionTheCallerSetsItselfIsLeftToIt) {
  TempDir dir;
  const fs::path cfg = dir.p / "run.sumocfg";
  write(cfg, R"(<configuration><output><fcd-output value="fcd.xml"/><tripinfo-output value="t.xml"/></output>
    <report><error-log value="err.txt"/></report></configuration>)");
  const sumo::RunFiles r = sumo::redirectOutputs(cfg.string(), (dir.p / "run").string(), {"fcd-output", "error-log"});
  // SUMO refuses an option given twice: only tripinfo-output is passed.
  EXPECT_EQ(r.args.size(), 2u);
  EXPECT_EQ(argAfter(r.args, "--fcd-output"), "<missing>");
  ASSERT_EQ(r.outputs.size(), 3u);
  EXPECT_EQ(r.outputs[0].what, "fcd-output");
  EXPECT_EQ(r.outputs[0].to, "(this run's own)");
}

TEST(RedirectOutputs, AnUnreadableFileIsAnErrorNamingIt) {
  TempDir dir;
  const fs::path cfg = dir.p / "run.sumocfg";
  write(cfg, "<configuration><input><additional-files value=\"missing.add.xml\"/></input></configuration>");
  try {
    sumo::redirectOutputs(cfg.string(), (dir.p / "run").string());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing.add.xml"), std::string::npos) << e.what();
  }
  write(cfg, "<configuration><output>");
  EXPECT_THROW(sumo::redirectOutputs(cfg.string(), (dir.p / "run").string()), std::invalid_argument);
}
