// The unit tests build on their own parameters, test/data/config (COOPDRIVE_CONFIG_DIR), not on
// the shipped, tunable config/ (COOPDRIVE_SHIPPED_CONFIG_DIR): a tuned value never changes a
// test's arithmetic. The fixture must stay a config the loaders accept, so its files have the
// shipped files' keys, no more and no fewer (the values are the tests' own).
#include <gtest/gtest.h>

// STL
#include <filesystem>
#include <set>
#include <string>

// ours
#include "coopdrive/common/yaml.hpp"

namespace fs = std::filesystem;

namespace {
/// Every key path of a YAML tree ("ocp/max_jerk"; a sequence's elements as "[i]").
void keys(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = prefix + kv.first.as<std::string>();
      out.insert(k);
      keys(kv.second, k + "/", out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) keys(n[i], prefix + "[" + std::to_string(i) + "]/", out);
  }
}
std::set<std::string> keysOf(const fs::path& p) {
  std::set<std::string> out;
  keys(coopdrive::common::loadYamlFile(p.string()), "", out);
  return out;
}
}  // namespace

TEST(ConfigFixture, EachFixtureFileHasTheShippedFilesKeys) {
  const fs::path fixture(COOPDRIVE_CONFIG_DIR), shipped(COOPDRIVE_SHIPPED_CONFIG_DIR);
  ASSERT_NE(fs::canonical(fixture), fs::canonical(shipped));
  int files = 0;
  for (const auto& e : fs::directory_iterator(fixture)) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const fs::path twin = shipped / e.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << e.path() << " has no shipped twin";
    const std::set<std::string> mine = keysOf(e.path()), theirs = keysOf(twin);
    for (const std::string& k : theirs)
      EXPECT_TRUE(mine.count(k)) << e.path().filename() << ": the fixture lacks the shipped key '" << k << "'";
    for (const std::string& k : mine)
      EXPECT_TRUE(theirs.count(k)) << e.path().filename() << ": the fixture has '" << k << "', the shipped file not";
  }
  EXPECT_GE(files, 7);  // tactical, platoon, planner, plant, controller, dmm, v2x
}
