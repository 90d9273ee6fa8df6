// Shared-library plugins: loading from a scenario's plugins list and directly, and every way a
// library can be rejected. The libraries are built by tests/plugin/CMakeLists.txt.
#include "advat/plugin.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "advat/config.h"
#include "advat/error.h"
#include "fakes.h"

namespace advat {
namespace {

namespace fs = std::filesystem;

// The message of the advat::Error that load_plugin(path) throws, or "".
std::string load_error(const std::string& path) {
  try {
    load_plugin(path);
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "error messages are one line: " << m;
    return m;
  }
  return "";
}

using PluginTest = testing::TempDirTest;

constexpr const char* kSampleScenarioBody =
    "world: {name: fake_line}\n"
    "reward: {name: sample_constant, value: -0.25}\n"
    "tracker: {policy: fake_still}\n"
    "target: {policy: sample_scripted, script: '12'}\n"
    "episode: {max_steps: 4, lost_distance: 100}\n";

TEST_F(PluginTest, ScenarioPluginsListMakesItsNamesUsable) {
  // Relative to the scenario file, not to the working directory: lib/ beside the scenario
  // holds (a link to) the library.
  fs::create_directories(dir_ / "lib");
  fs::create_symlink(SAMPLE_PLUGIN, dir_ / "lib" / "sample.so");
  const std::string path =
      write("scen.yaml", std::string("plugins: [lib/sample.so]\n") + kSampleScenarioBody);
  Scenario s = load_scenario(path);
  ASSERT_EQ(s.plugins.size(), 1u);
  EXPECT_TRUE(fs::path(s.plugins[0].path).is_absolute());
  EXPECT_TRUE(fs::equivalent(s.plugins[0].path, SAMPLE_PLUGIN));
  EXPECT_EQ(s.plugins[0].sha256, file_sha256(SAMPLE_PLUGIN));
  EXPECT_EQ(s.agent[Role::kTarget].params.get_string("script"), "12");

  std::unique_ptr<Match> m = make_match(s);
  EpisodeStats st = m->play_episode(3);
  EXPECT_EQ(st.length, 4);
  // Script "12": right, stay, right, stay from cell 1.
  EXPECT_EQ(m->world().pose(Role::kTarget).x, 3);
  EXPECT_DOUBLE_EQ(st.tracker_return, 4 * -0.25);

  // The resolved form names the library by absolute path and pins its bytes, so it loads
  // from anywhere (a pinned entry needs no allowance).
  const std::string out = (dir_ / "sub" / "resolved.yaml").string();
  fs::create_directories(dir_ / "sub");
  write_resolved(s, out);
  Scenario again = load_scenario(out);
  EXPECT_EQ(again.plugins, s.plugins);
  EXPECT_EQ(again.agent[Role::kTarget].name, "sample_scripted");
}

// A scenario is code when it names plugins: outside its own folder it needs a pin or the
// user's allowance.
TEST_F(PluginTest, ScenarioPluginOutsideItsFolderNeedsAnAllowanceOrAPin) {
  const std::string rel = fs::relative(SAMPLE_PLUGIN, dir_).string();
  ASSERT_EQ(rel.rfind("..", 0), 0u) << "the test needs a library outside the scenario's folder";
  const fs::path resolved = (dir_ / rel).lexically_normal();
  for (const std::string& entry : {rel, std::string(SAMPLE_PLUGIN)}) {
    const std::string path = write("scen.yaml", "plugins: [" + entry + "]\n" + kSampleScenarioBody);
    try {
      load_scenario(path);
      FAIL() << "loaded " << entry << " without an allowance";
    } catch (const Error& e) {
      const std::string want = path + ":1:11: plugin '" +
                               (entry == rel ? resolved.string() : entry) +
                               "' is outside the scenario's folder;";
      EXPECT_EQ(std::string(e.what()).rfind(want, 0), 0u) << e.what();
    }
  }
  // Allowed by ADVAT_PLUGIN_DIRS (one of several folders).
  const std::string dirs = "/nonexistent:" + fs::path(SAMPLE_PLUGIN).parent_path().string();
  ASSERT_EQ(setenv("ADVAT_PLUGIN_DIRS", dirs.c_str(), 1), 0);
  const std::string path = write("scen.yaml", "plugins: [" + rel + "]\n" + kSampleScenarioBody);
  EXPECT_NO_THROW(load_scenario(path));
  unsetenv("ADVAT_PLUGIN_DIRS");
  EXPECT_FALSE(plugin_path_allowed(fs::canonical(SAMPLE_PLUGIN).string()));

  // Pinned by its SHA-256: loads; a wrong pin is refused, naming both digests.
  const std::string sha = file_sha256(SAMPLE_PLUGIN);
  const std::string pinned = write(
      "pinned.yaml", "plugins: [{path: " + rel + ", sha256: " + sha + "}]\n" + kSampleScenarioBody);
  EXPECT_EQ(load_scenario(pinned).plugins[0].sha256, sha);
  const std::string wrong(64, 'a');
  const std::string bad = write(
      "bad.yaml", "plugins: [{path: " + rel + ", sha256: " + wrong + "}]\n" + kSampleScenarioBody);
  try {
    load_scenario(bad);
    FAIL() << "a wrong pin loaded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":1:11: plugin '" + resolved.string() +
                                         "': its sha256 is " + sha + ", not the pinned " + wrong);
  }
  // A typed override is the user's own choice.
  EXPECT_NO_THROW(
      load_scenario(write("plain.yaml", std::string("plugins: []\n") + kSampleScenarioBody),
                    {"plugins=[" + std::string(SAMPLE_PLUGIN) + "]"}));
}

TEST(Plugin, FileSha256IsTheStandardDigest) {
  const fs::path p = fs::temp_directory_path() / "advat_sha256_abc.txt";
  std::ofstream(p) << "abc";
  EXPECT_EQ(file_sha256(p.string()),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  fs::remove(p);
  EXPECT_THROW(file_sha256("/nonexistent/x.so"), Error);
}

TEST_F(PluginTest, ScenarioPluginErrorNamesThePosition) {
  const std::string path =
      write("scen.yaml", "plugins:\n  - missing.so\n" + testing::fake_scenario_text());
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ":2:5: plugin '" + (dir_ / "missing.so").string() + "': file not found");
  }
}

TEST(Plugin, DirectLoadRegistersAndTwiceIsANoOp) {
  EXPECT_EQ(load_error(SAMPLE_PLUGIN), "");
  EXPECT_TRUE(Registry::global().policies.has("sample_scripted"));
  EXPECT_TRUE(Registry::global().rewards.has("sample_constant"));
  EXPECT_FALSE(Registry::global().policies.get("sample_scripted").for_tracker);
  // The same file again, also under a different spelling of its path: no duplicate error.
  EXPECT_EQ(load_error(SAMPLE_PLUGIN), "");
  const fs::path p = SAMPLE_PLUGIN;
  EXPECT_EQ(load_error((p.parent_path() / "." / p.filename()).string()), "");
}

TEST(Plugin, MissingFile) {
  EXPECT_EQ(load_error("/nonexistent/dir/x.so"), "plugin '/nonexistent/dir/x.so': file not found");
}

TEST_F(PluginTest, NotASharedLibrary) {
  const std::string path = write("fake.so", "not an ELF file\n");
  std::string m = load_error(path);
  EXPECT_EQ(m.rfind("plugin '" + path + "': cannot load: ", 0), 0u) << m;
}

TEST(Plugin, NoEntryPoint) {
  EXPECT_EQ(load_error(NO_ENTRY_PLUGIN), std::string("plugin '") + NO_ENTRY_PLUGIN +
                                             "': not an advat plugin (no advat_plugin_entry "
                                             "symbol)");
}

TEST(Plugin, WrongApiVersion) {
  const size_t policies = Registry::global().policies.names().size();
  const size_t rewards = Registry::global().rewards.names().size();
  EXPECT_EQ(load_error(WRONG_API_PLUGIN),
            std::string("plugin '") + WRONG_API_PLUGIN + "': built against advat plugin API v" +
                std::to_string(kPluginApiVersion + 1) + ", this advat has v" +
                std::to_string(kPluginApiVersion) + "; rebuild it");
  // The check runs before the plugin's register function.
  EXPECT_EQ(Registry::global().policies.names().size(), policies);
  EXPECT_EQ(Registry::global().rewards.names().size(), rewards);
}

// The message for a plugin whose PluginInfo reports sizeof(type) 8 bytes larger than ours.
std::string size_error(const std::string& path, const std::string& type, size_t ours) {
  return "plugin '" + path + "': built against different advat headers (sizeof(" + type + ") " +
         std::to_string(ours + 8) + " != " + std::to_string(ours) + "); rebuild it";
}

TEST(Plugin, WrongHeaderSizes) {
  EXPECT_EQ(load_error(WRONG_SIZE_PLUGIN),
            size_error(WRONG_SIZE_PLUGIN, "WorldEntry", sizeof(WorldEntry)));
}

TEST(Plugin, WrongLearnerEntrySize) {
  const size_t policies = Registry::global().policies.names().size();
  EXPECT_EQ(load_error(WRONG_LEARNER_SIZE_PLUGIN),
            size_error(WRONG_LEARNER_SIZE_PLUGIN, "LearnerEntry", sizeof(LearnerEntry)));
  EXPECT_EQ(Registry::global().policies.names().size(), policies);  // not registered
}

TEST(Plugin, RegistrationErrorNamesThePlugin) {
  std::string m = load_error(DUPLICATE_PLUGIN);
  EXPECT_EQ(m.rfind(std::string("plugin '") + DUPLICATE_PLUGIN + "': ", 0), 0u) << m;
  EXPECT_NE(m.find("'fake_still'"), std::string::npos) << m;
  EXPECT_NE(m.find("registered twice"), std::string::npos) << m;
}

}  // namespace
}  // namespace advat
