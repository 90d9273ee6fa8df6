// Scenario loading: strict validation with file positions, overrides, defaults per world
// family, the resolved round trip, and building a match. Uses only the fakes in fakes.cc.
#include "advat/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "advat/error.h"
#include "advat/registry.h"
#include "fakes.h"

namespace advat {
namespace {

namespace fs = std::filesystem;
using testing::fake_scenario_text;

// The message of the advat::Error that resolving `text` (named "s.yaml") throws, or "".
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ConfigDoc doc = ConfigDoc::load_string(text, "s.yaml");
    doc.apply_overrides(overrides);
    resolve_scenario(doc);
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "error messages are one line: " << m;
    return m;
  }
  return "";
}

Scenario resolve(const std::string& text, const std::vector<std::string>& overrides = {}) {
  ConfigDoc doc = ConfigDoc::load_string(text, "s.yaml");
  doc.apply_overrides(overrides);
  return resolve_scenario(doc);
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

using ConfigFile = testing::TempDirTest;

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.world.name, b.world.name);
  EXPECT_EQ(a.world.params.values(), b.world.params.values());
  EXPECT_EQ(a.reward.name, b.reward.name);
  EXPECT_EQ(a.reward.params.values(), b.reward.params.values());
  for (Role r : kRoles) {
    EXPECT_EQ(a.agent[r].name, b.agent[r].name);
    EXPECT_EQ(a.agent[r].params.values(), b.agent[r].params.values());
  }
  EXPECT_EQ(a.episode.params.values(), b.episode.params.values());
  EXPECT_EQ(a.plugins, b.plugins);
  EXPECT_EQ(a.world_spec.name, b.world_spec.name);
  EXPECT_EQ(a.world_spec.family, b.world_spec.family);
}

// ---- resolution and defaults ----------------------------------------------------------------

TEST(Config, MissingKeysTakeTheirDefaults) {
  Scenario s = resolve(fake_scenario_text());
  EXPECT_EQ(s.source, "s.yaml");
  EXPECT_EQ(s.world.name, "fake_line");
  EXPECT_EQ(s.world.params.get_int("size"), 10);
  EXPECT_EQ(s.world.params.get_string("kind"), "block");
  EXPECT_EQ(s.world.params.get_double("speed"), 1.5);
  EXPECT_FALSE(s.world.params.get_bool("verbose"));
  EXPECT_EQ(s.reward.params.get_double("mu"), 1.0);
  EXPECT_EQ(s.agent[Role::kTracker].name, "fake_still");
  EXPECT_EQ(s.agent[Role::kTarget].params.get_int("action"), 2);
  EXPECT_EQ(s.episode.params.get_int("max_steps"), 500);
  EXPECT_TRUE(s.plugins.empty());
  EXPECT_EQ(s.world_spec.name, "fake_line");
  EXPECT_EQ(s.world_spec.num_actions.tracker, 3);
}

TEST(Config, ValuesOfEveryTypeAreRead) {
  Scenario s = resolve(
      "world: {name: fake_line, size: 1e2, kind: maze, speed: 3, verbose: true, label: 42}\n"
      "reward: {name: fake_pzr, mu: 0.25}\n"
      "tracker: {policy: fake_still, action: 0}\n"
      "target: {policy: fake_still}\n");
  EXPECT_EQ(s.world.params.get_int("size"), 100);  // integral, so 1e2 is an int
  EXPECT_EQ(s.world.params.get_string("kind"), "maze");
  EXPECT_EQ(std::get<double>(s.world.params.values().at("speed")), 3.0);
  EXPECT_TRUE(s.world.params.get_bool("verbose"));
  EXPECT_EQ(s.world.params.get_string("label"), "42");  // a number is fine as text
  EXPECT_EQ(s.reward.params.get_double("mu"), 0.25);
  EXPECT_EQ(s.agent[Role::kTracker].params.get_int("action"), 0);
}

TEST(Config, DefaultsAdaptToTheWorldFamily) {
  const std::string text =
      "world: {name: fake_line3d}\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_oracle}\ntarget: {policy: fake_still}\n";
  Scenario s3 = resolve(text);
  EXPECT_EQ(s3.world_spec.family, WorldFamily::kPhysics3d);
  EXPECT_EQ(s3.reward.params.get_double("zeta"), 5.0);
  EXPECT_EQ(s3.agent[Role::kTracker].params.get_double("gain"), 3.0);
  EXPECT_EQ(s3.episode.params.get_int("lost_steps"), 20);
  EXPECT_EQ(s3.episode.params.get_string("lost_rule"), "reward");

  Scenario s2 = resolve(text, {"world.name=fake_line"});
  EXPECT_EQ(s2.reward.params.get_double("zeta"), 2.0);
  EXPECT_EQ(s2.agent[Role::kTracker].params.get_double("gain"), 1.0);
  EXPECT_EQ(s2.episode.params.get_int("lost_steps"), 10);
  // An explicit value beats the adapted default.
  Scenario s3z = resolve(text, {"reward.zeta=0.5"});
  EXPECT_EQ(s3z.reward.params.get_double("zeta"), 0.5);
}

TEST(Config, ProfileSetsTheDefaultsOfUnsetParameters) {
  const std::string text =
      "world: {name: fake_line}\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_oracle}\ntarget: {policy: fake_still}\n";
  Scenario paper = resolve(text);
  EXPECT_EQ(paper.profile, "paper");
  EXPECT_EQ(paper.episode.params.get_int("lost_steps"), 10);
  Scenario code = resolve("profile: code\n" + text);
  EXPECT_EQ(code.profile, "code");
  EXPECT_EQ(code.episode.params.get_int("lost_steps"), 11);
  EXPECT_EQ(code.reward.params.values(), paper.reward.params.values());
  // An explicit value wins over the profile, from the file or the command line.
  EXPECT_EQ(resolve(text + "episode: {lost_steps: 10}\n", {"profile=code"})
                .episode.params.get_int("lost_steps"),
            10);
  EXPECT_EQ(resolve("profile: code\n" + text, {"episode.lost_steps=12"})
                .episode.params.get_int("lost_steps"),
            12);
  // The 3D family declares no code default for it.
  EXPECT_EQ(resolve(text, {"profile=code", "world.name=fake_line3d"})
                .episode.params.get_int("lost_steps"),
            20);
  // resolved.yaml records the profile and every value; loading it gives the same scenario.
  const std::string yaml = to_yaml_string(code);
  EXPECT_CONTAINS(yaml, "profile: code");
  EXPECT_CONTAINS(yaml, "lost_steps: 11");
  Scenario again = resolve(yaml);
  EXPECT_EQ(again.profile, "code");
  expect_same(code, again);
}

// ---- errors: each names the file, the line and column, and the expected form ---------------

TEST(ConfigErrors, InvalidYaml) {
  std::string m = error_of("world:\n  name: [fake_line\nreward: {}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:3:")) << m;
  EXPECT_CONTAINS(m, ": invalid YAML: ");
}

TEST_F(ConfigFile, InvalidYamlInAFileNamesThePath) {
  const std::string path = write("bad.yaml", "world: {name: fake_line\n");
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(starts_with(e.what(), path + ":")) << e.what();
    EXPECT_CONTAINS(e.what(), "invalid YAML");
  }
}

TEST_F(ConfigFile, MissingFile) {
  const std::string path = (dir_ / "nope.yaml").string();
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(starts_with(e.what(), path + ": cannot read scenario: ")) << e.what();
    EXPECT_CONTAINS(e.what(), "No such file");
  }
}

TEST(ConfigErrors, UnknownTopLevelKeySuggests) {
  std::string m = error_of(fake_scenario_text() + "rewards:\n  name: x\n");
  EXPECT_TRUE(
      starts_with(m, "s.yaml:9:1: unknown top-level key 'rewards' (did you mean 'reward'?)"))
      << m;
  EXPECT_CONTAINS(m, "profile, world, reward, tracker, target, episode, plugins");
}

TEST(ConfigErrors, UnknownProfileSuggests) {
  std::string m = error_of(fake_scenario_text(), {"profile=cod"});
  EXPECT_EQ(m,
            "command line 'profile=cod': 'profile' must be one of code, paper, got 'cod' "
            "(did you mean 'code'?)");
  m = error_of("profile: [code]\n" + fake_scenario_text());
  EXPECT_TRUE(starts_with(m, "s.yaml:1:10: 'profile' must be one of code, paper, got a list")) << m;
}

TEST(ConfigErrors, UnknownParamKeySuggests) {
  std::string m = error_of(
      "world:\n  name: fake_line\nreward:\n  name: fake_pzr\n  zeat: 3\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m,
            "s.yaml:5:3: unknown key 'zeat' in reward 'fake_pzr' (did you mean 'zeta'?); known "
            "keys: A, zeta, mu, name");
}

// A key holding byte 0x1d and a value holding an ESC sequence are quoted as \x1d and
// \x1b: the message stays one line and sends nothing to the terminal.
TEST(ConfigErrors, ControlCharactersAreEscaped) {
  std::string m = error_of(
      "world:\n  name: fake_line\nreward:\n  name: fake_pzr\n  \"z\\x1deta\": 3\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:5:3: unknown key 'z\\x1deta' in reward 'fake_pzr'")) << m;
  m = error_of(
      "world: {name: fake_line}\nreward:\n  name: fake_pzr\n  mu: \"\\e[2J\\e]0;x\\a\"\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(
      m, "s.yaml:4:7: reward 'fake_pzr' key 'mu' must be a number, got '\\x1b[2J\\x1b]0;x\\x07'");
  m = error_of(fake_scenario_text(), {"reward.\x1b[31mmu=1"});
  EXPECT_TRUE(starts_with(m, "command line 'reward.\\x1b[31mmu=1': unknown key '\\x1b[31mmu'"))
      << m;
}

TEST(ConfigErrors, WrongType) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward:\n  name: fake_pzr\n  mu: abc\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m, "s.yaml:4:7: reward 'fake_pzr' key 'mu' must be a number, got 'abc'");
}

TEST(ConfigErrors, OutOfRange) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward:\n  name: fake_pzr\n  mu: -3\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:4:7: reward 'fake_pzr' key 'mu' must be ")) << m;
  EXPECT_CONTAINS(m, "in [0, 1000000000], got -3");
}

TEST(ConfigErrors, BadChoiceSuggests) {
  std::string m = error_of(
      "world:\n  name: fake_line\n  kind: mase\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m,
            "s.yaml:3:9: world 'fake_line' key 'kind' must be one of block, maze, got 'mase' (did "
            "you mean 'maze'?)");
}

TEST(ConfigErrors, IntsMustBeIntegralAndBoolsTrueOrFalse) {
  std::string m = error_of(
      "world:\n  name: fake_line\n  size: 3.5\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m, "s.yaml:3:9: world 'fake_line' key 'size' must be an integer, got '3.5'");
  m = error_of(
      "world:\n  name: fake_line\n  verbose: yes\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m, "s.yaml:3:12: world 'fake_line' key 'verbose' must be true or false, got 'yes'");
  m = error_of(
      "world:\n  name: fake_line\n  label: [a, b]\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m, "s.yaml:3:10: world 'fake_line' key 'label' must be a string, got a list");
}

TEST(ConfigErrors, UnknownPluginNameSuggests) {
  std::string m = error_of(
      "world:\n  name: fake_lin\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m,
                          "s.yaml:2:9: unknown world 'fake_lin' (did you mean 'fake_line'?); "
                          "known: "))
      << m;
  EXPECT_CONTAINS(m, "fake_line3d");
  m = error_of(
      "world: {name: fake_line}\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_stil}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(
      starts_with(m, "s.yaml:3:19: unknown policy 'fake_stil' (did you mean 'fake_still'?)"))
      << m;
}

TEST(ConfigErrors, RoleNotAllowed) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\ntarget:\n  policy: fake_oracle\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:5:11: policy 'fake_oracle' cannot play the target")) << m;
  EXPECT_CONTAINS(m, "fake_still");
}

TEST(ConfigErrors, MissingNameKeyListsKnownNames) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward:\n  mu: 2\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:3:3: 'reward' has no 'name'")) << m;
  EXPECT_CONTAINS(m, "fake_pzr");
  m = error_of(
      "world: {name: fake_line}\nreward: {name: fake_pzr}\n"
      "tracker: {action: 1}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:3:10: 'tracker' has no 'policy'")) << m;
  EXPECT_CONTAINS(m, "fake_oracle");
}

TEST(ConfigErrors, MissingBlock) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward: {name: fake_pzr}\n"
      "tracker: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:1:1: the scenario has no 'target' block")) << m;
}

TEST(ConfigErrors, NonMapBlock) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward: fake_pzr\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:2:9: 'reward' must be a map")) << m;
  EXPECT_CONTAINS(m, "got 'fake_pzr'");
  m = error_of(fake_scenario_text() + "episode: [1, 2]\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:9:10: 'episode' must be a map")) << m;
  m = error_of("- world\n- reward\n");
  EXPECT_TRUE(starts_with(m, "s.yaml:1:1: a scenario must be a map")) << m;
  m = error_of("");
  EXPECT_TRUE(starts_with(m, "s.yaml:1:1: the scenario is empty")) << m;
}

TEST(ConfigErrors, DuplicateKey) {
  std::string m = error_of(
      "world: {name: fake_line}\nreward:\n  name: fake_pzr\n  mu: 1\n  mu: 2\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n");
  EXPECT_EQ(m, "s.yaml:5:3: duplicate key 'mu' in reward 'fake_pzr'");
}

TEST(ConfigErrors, EpisodeBlockIsChecked) {
  std::string m = error_of(fake_scenario_text() + "episode:\n  max_step: 10\n");
  EXPECT_TRUE(starts_with(m,
                          "s.yaml:10:3: unknown key 'max_step' in episode (did you mean "
                          "'max_steps'?)"))
      << m;
}

// ---- overrides ------------------------------------------------------------------------------

TEST(ConfigOverrides, ChangeAValue) {
  Scenario s = resolve(fake_scenario_text(), {"reward.mu=2"});
  EXPECT_EQ(s.reward.params.get_double("mu"), 2.0);
  // The value is YAML: a later override of the same key wins.
  s = resolve(fake_scenario_text(), {"reward.mu=2", "reward.mu= 0.5"});
  EXPECT_EQ(s.reward.params.get_double("mu"), 0.5);
}

TEST(ConfigOverrides, SwitchPluginAndItsDefaultsApply) {
  Scenario s = resolve(fake_scenario_text(), {"tracker.policy=fake_other"});
  EXPECT_EQ(s.agent[Role::kTracker].name, "fake_other");
  EXPECT_EQ(s.agent[Role::kTracker].params.get_int("speed"), 7);
  EXPECT_FALSE(s.agent[Role::kTracker].params.has("action"));
  // Role-dependent defaults follow the role the policy plays.
  s = resolve(fake_scenario_text(), {"target.policy=fake_other"});
  EXPECT_EQ(s.agent[Role::kTarget].params.get_int("speed"), 9);
}

TEST(ConfigOverrides, CreateIntermediateMapsAndWholeBlocks) {
  Scenario s = resolve(fake_scenario_text(), {"episode.max_steps=50"});
  EXPECT_EQ(s.episode.params.get_int("max_steps"), 50);
  s = resolve(fake_scenario_text(), {"target={policy: fake_other, speed: 3}"});
  EXPECT_EQ(s.agent[Role::kTarget].params.get_int("speed"), 3);
  s = resolve(fake_scenario_text(), {"plugins=[]"});
  EXPECT_TRUE(s.plugins.empty());
}

TEST(ConfigOverrides, BadSyntaxNamesTheOverride) {
  ConfigDoc doc = ConfigDoc::load_string(fake_scenario_text(), "s.yaml");
  auto message = [&](const std::string& a) -> std::string {
    try {
      doc.apply_override(a);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  std::string m = message("reward.mu");
  EXPECT_TRUE(starts_with(m, "command line 'reward.mu': an override must look like key.path=value"))
      << m;
  m = message("=2");
  EXPECT_TRUE(starts_with(m, "command line '=2': empty key")) << m;
  m = message("reward..mu=2");
  EXPECT_TRUE(starts_with(m, "command line 'reward..mu=2': empty component")) << m;
  m = message("reward.mu=[1, 2");
  EXPECT_TRUE(starts_with(m, "command line 'reward.mu=[1, 2': invalid YAML value")) << m;
  m = message("reward.name.x=1");
  EXPECT_TRUE(
      starts_with(m, "command line 'reward.name.x=1': 'reward.name' is 'fake_pzr', not a map"))
      << m;
}

TEST(ConfigOverrides, WrongTypeNamesTheOverride) {
  std::string m = error_of(fake_scenario_text(), {"reward.mu=abc"});
  EXPECT_EQ(m,
            "command line 'reward.mu=abc': reward 'fake_pzr' key 'mu' must be a number, got 'abc'");
  m = error_of(fake_scenario_text(), {"reward.zeat=1"});
  EXPECT_TRUE(starts_with(m, "command line 'reward.zeat=1': unknown key 'zeat'")) << m;
  m = error_of(fake_scenario_text(), {"tracker.policy=nobody"});
  EXPECT_TRUE(starts_with(m, "command line 'tracker.policy=nobody': unknown policy 'nobody'")) << m;
  m = error_of(fake_scenario_text(), {"plugins=[no_such_plugin.so]"});
  EXPECT_EQ(m, "command line 'plugins=[no_such_plugin.so]': plugin '" +
                   (fs::current_path() / "no_such_plugin.so").string() + "': file not found");
  // Keys the override did not touch still point into the file.
  m = error_of(
      "world: {name: fake_line}\nreward:\n  name: fake_pzr\n  zeta: x\n"
      "tracker: {policy: fake_still}\ntarget: {policy: fake_still}\n",
      {"reward.mu=2"});
  EXPECT_TRUE(starts_with(m, "s.yaml:4:9: reward 'fake_pzr' key 'zeta'")) << m;
}

// ---- resolved form --------------------------------------------------------------------------

TEST(ConfigResolved, RoundTripIsExact) {
  Scenario a = resolve(
      "world: {name: fake_line3d, size: 17, kind: maze, speed: 0.30000000000000004, "
      "label: 'a: b # c'}\n"
      "reward: {name: fake_pzr, zeta: 1e-300, mu: 0.1}\n"
      "tracker: {policy: fake_oracle, gain: 2.718281828459045}\n"
      "target: {policy: fake_still, action: 1}\n"
      "episode: {max_steps: 123, lost_reward: -0.125}\n");
  const std::string text = to_yaml_string(a);
  Scenario b = resolve(text);
  expect_same(a, b);
  EXPECT_EQ(std::get<double>(b.world.params.values().at("speed")), 0.1 + 0.2);
  EXPECT_EQ(b.reward.params.get_double("zeta"), 1e-300);
  EXPECT_EQ(b.world.params.get_string("label"), "a: b # c");
  EXPECT_EQ(to_yaml_string(b), text);
  // Every parameter is written, defaults included, in declaration order.
  EXPECT_CONTAINS(text, "verbose: false");
  EXPECT_CONTAINS(text, "lost_rule: reward");
  EXPECT_LT(text.find("size:"), text.find("kind:"));
  EXPECT_LT(text.find("kind:"), text.find("speed:"));
}

TEST(ConfigResolved, StringsThatLookLikeOtherTypesSurvive) {
  for (const std::string label : {"null", "~", "true", "", "  x", "#x", "1e3", "- a", "[a]"}) {
    Scenario a = resolve(fake_scenario_text());
    a.world.params.set("label", label);
    Scenario b = resolve(to_yaml_string(a));
    EXPECT_EQ(b.world.params.get_string("label"), label);
  }
}

TEST_F(ConfigFile, WriteResolvedThenLoad) {
  const std::string src = write("scen.yaml", fake_scenario_text());
  Scenario a = load_scenario(src, {"reward.mu=3", "episode.max_steps=77"});
  EXPECT_EQ(a.source, src);
  const std::string out = (dir_ / "resolved.yaml").string();
  write_resolved(a, out);
  Scenario b = load_scenario(out);
  expect_same(a, b);
  EXPECT_EQ(b.reward.params.get_double("mu"), 3.0);
  EXPECT_EQ(b.episode.params.get_int("max_steps"), 77);
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 2) << "no temporary file is left behind";
}

// ---- building -------------------------------------------------------------------------------

TEST(ConfigMatch, MakeMatchPlaysTheScenario) {
  Scenario s = resolve(fake_scenario_text(),
                       {"target.action=1", "episode.max_steps=5", "episode.lost_distance=100"});
  std::unique_ptr<Match> m = make_match(s);
  EpisodeStats st = m->play_episode(1);
  EXPECT_EQ(st.length, 5);
  EXPECT_TRUE(st.truncated);
  // The tracker stays at 0, the target walks right from 1: rho = 2..6 after each step.
  EXPECT_EQ(m->world().pose(Role::kTarget).x, 6);
  EXPECT_DOUBLE_EQ(st.tracker_return, 5 * 1.0 - 2.0 * (2 + 3 + 4 + 5 + 6) / 100.0);

  std::unique_ptr<Policy> p = make_policy(s, Role::kTarget);
  Rng rng(0);
  EXPECT_EQ(p->act(PolicyInput{}, rng), 1);
}

}  // namespace
}  // namespace advat
