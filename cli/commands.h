// The `advat` subcommands. cli/ only parses arguments and prints; the work is in the core and
// the lab. Every subcommand lives in cli/<name>_command.cc with one registration function of
// the shape `Command add_<name>_command(CLI::App&, Context&)`; main() registers them all and
// runs the one that was parsed. User errors are thrown as advat::Error and turned into a
// one-line message by run_advat().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "advat/lab/frames.h"
#include "advat/lab/runner.h"
#include "advat/learner.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace advat::cli {

// What every subcommand may read after parsing: the --plugin libraries (passed on to child
// trainings), the folders --allow-plugin-dir opens to scenarios' plugins, and the shared
// --time-limit.
struct Context {
  std::vector<std::string> plugins;
  std::vector<std::string> allowed_plugin_dirs;  // --allow-plugin-dir (plugin.h's trust rule)
  double time_limit_minutes = 0;
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // the exit code
  bool trains = false;       // Ctrl-C / SIGTERM / --time-limit stop it cleanly
};

// The one app of `advat` with every subcommand registered (the test walks its options).
struct Program {
  std::unique_ptr<CLI::App> app;
  std::unique_ptr<Context> context;
  std::vector<Command> commands;
};
Program make_program();
int run_advat(int argc, char** argv);

// `advat X CONFIG key=value...`: one config file, then key.path=value overrides.
struct ConfigWords {
  std::string config;
  std::vector<std::string> overrides;
};
ConfigWords config_then_overrides(const std::vector<std::string>& words, const std::string& what);

// Numeric options, declared so that every bad value reads "--jobs: must be at least 1, got 0"
// (CLI11's own ranges print their type's limits, up to 1.8e308).
CLI::Option* add_integer(CLI::App* app, const std::string& name, int& value,
                         const std::string& help, long long at_least);
CLI::Option* add_integer(CLI::App* app, const std::string& name, int64_t& value,
                         const std::string& help, long long at_least);
CLI::Option* add_integer(CLI::App* app, const std::string& name, uint64_t& value,
                         const std::string& help, long long at_least);
CLI::Option* add_positive(CLI::App* app, const std::string& name, double& value,
                          const std::string& help);
// --time-limit MIN, shared by the commands that train.
CLI::Option* add_time_limit(CLI::App* app, double& minutes, const std::string& help);
// The pool of child trainings (ours: this executable, with a progress line on a terminal).
lab::PoolOptions pool_options(int jobs, int workers, int64_t budget, const Context& c);
// Draws plots of `dir` with the Python exporter; says so (and how to retry) when it cannot,
// since the tables are already written.
void draw_exported_plots(const std::string& dir, const std::string& png,
                         const std::string& notebook, const std::string& what);
void draw_sweep_plots(const std::string& dir);

Command add_list_command(CLI::App& app, Context& c);
Command add_eval_command(CLI::App& app, Context& c);
Command add_trace_command(CLI::App& app, Context& c);
Command add_render_command(CLI::App& app, Context& c);
Command add_train_command(CLI::App& app, Context& c);
Command add_experiment_command(CLI::App& app, Context& c);
Command add_paired_command(CLI::App& app, Context& c);
Command add_combine_command(CLI::App& app, Context& c);
Command add_tune_command(CLI::App& app, Context& c);
Command add_exploit_command(CLI::App& app, Context& c);
Command add_psro_command(CLI::App& app, Context& c);
Command add_nash_command(CLI::App& app, Context& c);
Command add_crossplay_command(CLI::App& app, Context& c);
Command add_population_command(CLI::App& app, Context& c);
Command add_export_command(CLI::App& app, Context& c);
Command add_report_command(CLI::App& app, Context& c);

// The positional words of eval, trace and render (in any order): a word with '=' is a
// key.path=value override applied to every scenario, any other word a scenario file (at least
// one, else advat::Error). `role.checkpoint=PATH` without `role.policy=` also gets the policy
// that reads PATH (with_checkpoint_policies). The lab's commands take one config first
// instead (config_then_overrides).
struct Inputs {
  std::vector<std::string> files, overrides;
  static Inputs split(const std::vector<std::string>& words);
};
// One episode for trace and render: episode `episode` of `advat eval --seed seed`, exactly.
struct EpisodeOptions {
  Inputs inputs;
  uint64_t seed = 1;
  uint64_t episode = 0;
  std::string out;  // trace: a directory; render: a PNG file
};
int run_trace(const EpisodeOptions& o);
struct RenderOptions {
  lab::FrameOptions frames;  // frames.dir empty: no frames
  std::string video;         // empty: no video
  double fps = 10;
};
int run_render(const EpisodeOptions& o, const RenderOptions& r = {});

struct EvalOptions {
  Inputs inputs;
  int episodes = 100;
  uint64_t seed = 1;
  int jobs = 1;  // scenarios played at once
  std::string out = "runs/eval";
  int videos = 0;  // K: videos of the first, K best and K worst episodes of each setting
  std::string video_format = "mp4";
  double fps = 10;
};
int run_eval(const EvalOptions& o);

}  // namespace advat::cli
