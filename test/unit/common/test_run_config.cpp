// The rosparam-loaded config files (v2x.yaml, route.yaml, sumo_bridge.yaml, lockstep.yaml):
// each reader is its file's schema, and checkRosparamFiles refuses what no reader reads.
#include <gtest/gtest.h>

// STL
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <iterator>
#include <string>

// ours
#include "coopdrive/common/param_source.hpp"
#include "coopdrive/common/run_config.hpp"

namespace fs = std::filesystem;
using namespace coopdrive::common;

namespace {

class RunConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coopdrive_run_config_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // Each file written here, not copied from config/: tuning a shipped value cannot break this test.
    write("v2x.yaml",
          "port_base: 47100\npoll_period: 0.05\nstep_frame_wait: 1.0\ncam_rate: 10.0\n"
          "cam:\n  heading_deg: 4.0\n  position_m: 4.0\n  speed_mps: 0.5\n  min_interval_s: 0.1\n  max_interval_s: 1.0\n"
          "platoon_rate: 10.0\ngreen_horizon: 180.0\narrival_delay: 1.5\nprediction_tolerance: 2.0\n"
          "channel:\n  range: 300.0\n  rsu_range: 0.0\n  latency: 0.0\n  jitter: 0.0\n  loss: 0.25\n  duplicate: 0.0\n"
          "  duplicate_delay: 0.05\n  reorder: 0.0\n  reorder_delay: 0.2\n  corrupt: 0.0\n  spoof: none\n"
          "max_future_skew: 2.0\n"
          "its:\n  rsu_station_id: 1000\n  av_station_id_base: 2000\n  mapem_interval: 1.0\n  utc_second_of_hour_at_zero: 0.0\n"
          "  origin_latitude: 44.4949\n  origin_longitude: 11.3426\n  match:\n    max_mean_distance: 1.0\n"
          "    max_end_distance: 3.0\n    max_heading: 20.0\n    ambiguity_margin: 0.3\n    search_radius: 250.0\n"
          "    max_rotation: 10.0\n    max_shift: 6.0\n    fit_iterations: 8\n"
          "security:\n  enabled: true\n  certificate_interval: 1.0\n  max_age: 2.0\n  replay_window: 10.0\n"
          "  validity_hours: 48\n");
    write("route.yaml", "route_resolution: 1.0\nroute_smoothing: 8\nrepublish_period: 0.5\n");
    write("sumo_bridge.yaml",
          "sensor_range: 150.0\nlockstep_timeout: 20.0\ninsertion_timeout: 120.0\nlane_half_width: 1.6\n"
          "arrival_margin: 15.0\nheadway_floor: 0.5\nsafety_braking_window: 1.0\nheadway_grace: 3.0\n"
          "contact_range: 30.0\ncontact_tolerance: 0.0\n");
    write("lockstep.yaml", "lockstep: true\nlockstep_solve_limit: 10.0\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  /// The message checkRosparamFiles throws, or "" if it passes.
  std::string check() {
    try {
      checkRosparamFiles(dir_.string());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

}  // namespace

TEST_F(RunConfigFiles, CompleteFilesPassAndReadAsWritten) {
  EXPECT_EQ(check(), "");
  const YamlParamSource src((dir_ / "v2x.yaml").string());
  const V2xConfig c = readV2xConfig(src);
  EXPECT_EQ(c.port_base, 47100);
  EXPECT_DOUBLE_EQ(c.cam.min_interval_s, 0.1);
  EXPECT_DOUBLE_EQ(c.channel.loss, 0.25);
  EXPECT_EQ(c.channel.spoof, "none");
  EXPECT_NO_THROW(src.checkKnown());
}

TEST_F(RunConfigFiles, TheShippedConfigPasses) { EXPECT_NO_THROW(checkRosparamFiles(COOPDRIVE_SHIPPED_CONFIG_DIR)); }

TEST_F(RunConfigFiles, AMisspeltNestedKeyNamesTheFileTheKeyAndTheClosestOne) {
  std::ifstream in(dir_ / "v2x.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string loss = "  loss: 0.25\n";
  text.replace(text.find(loss), loss.size(), "  los: 0.25\n");  // channel/loss misspelt
  write("v2x.yaml", text);
  // The misspelt key's absence is found first (the reader needs channel/loss) ...
  EXPECT_NE(check().find("v2x.yaml: missing key 'channel/loss' (the file has 'channel/los': misspelt?)"),
            std::string::npos)
      << check();
  // ... and with loss back but the typo still there, the typo itself.
  text.replace(text.find("  los: 0.25\n"), 12, loss + "  los: 0.3\n");
  write("v2x.yaml", text);
  const std::string e = check();
  EXPECT_NE(e.find((dir_ / "v2x.yaml").string() + ": unknown key 'channel/los' (did you mean 'channel/loss'?)"),
            std::string::npos)
      << e;
}

TEST_F(RunConfigFiles, AKeyNothingReadsIsRefusedInEveryFile) {
  write("lockstep.yaml", "lockstep: true\nlockstep_solve_limit: 10.0\nlockstep_slove_limit: 5.0\n");
  EXPECT_NE(check().find("lockstep.yaml: unknown key 'lockstep_slove_limit' (did you mean 'lockstep_solve_limit'?)"),
            std::string::npos);
  SetUp();
  write("route.yaml", "route_resolution: 1.0\nroute_smoothing: 8\nrepublish_period: 0.5\nwhatever_else: 1\n");
  EXPECT_NE(check().find("route.yaml: unknown key 'whatever_else' (nothing reads it)"), std::string::npos) << check();
}

TEST_F(RunConfigFiles, AMissingKeyAndAWrongTypeAreNamed) {
  write("sumo_bridge.yaml", "sensor_range: 150.0\n");
  EXPECT_NE(check().find("sumo_bridge.yaml: missing key 'lockstep_timeout'"), std::string::npos) << check();
  SetUp();
  write("route.yaml", "route_resolution: 1.0\nroute_smoothing: eight\nrepublish_period: 0.5\n");
  EXPECT_NE(check().find("route.yaml: key 'route_smoothing' has the wrong type: it must be an integer, not 'eight'"),
            std::string::npos)
      << check();
}

TEST_F(RunConfigFiles, ASectionWrittenAsOneValueIsMissingItsKeys) {
  const std::string bad = "port_base: 47100\ncam: 4\n";
  write("v2x.yaml", bad);
  EXPECT_NE(check().find("v2x.yaml: missing key"), std::string::npos) << check();
}

TEST_F(RunConfigFiles, AnIntegerIsANumber) {
  write("route.yaml", "route_resolution: 1\nroute_smoothing: 8\nrepublish_period: 1\n");
  EXPECT_EQ(check(), "");
  EXPECT_DOUBLE_EQ(readRouteConfig(YamlParamSource((dir_ / "route.yaml").string())).route_resolution, 1.0);
}

TEST(YamlParamSource, AFileThatIsNotAMappingIsRefused) {
  const fs::path p = fs::temp_directory_path() / ("coopdrive_not_a_map_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << "- a\n- b\n";
  EXPECT_THROW(YamlParamSource{p.string()}, std::runtime_error);
  fs::remove(p);
  EXPECT_THROW(YamlParamSource{"/nonexistent/v2x.yaml"}, std::runtime_error);
}
