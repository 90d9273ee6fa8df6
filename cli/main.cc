// advat: command-line front end. Every user error ends as one line on stderr and exit code 2.
// A training stopped early and cleanly (resumable) exits 130 after Ctrl-C / SIGTERM and 4
// after --time-limit.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/exceptions.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <exception>

#include "advat/build.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/plugin.h"
#include "commands.h"
#include "exporter.h"
#include "render_frames.h"

namespace advat::cli {

void on_first_stop_signal(void (*handler)(int)) {
  struct sigaction sa = {};
  sa.sa_handler = handler;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace advat::cli

namespace {

constexpr int kExitInterrupted = 130, kExitTimeLimit = 4;

extern "C" void on_stop_signal(int) {
  advat::request_training_stop();
  static const char msg[] =
      "\nadvat: stopping after the current updates or episodes; the run stays resumable (again "
      "to kill)\n";
  [[maybe_unused]] ssize_t n = ::write(2, msg, sizeof msg - 1);
}

// First Ctrl-C or SIGTERM: a clean stop (checkpoint, then exit); the second: the default.
void stop_training_on_signals() { advat::cli::on_first_stop_signal(on_stop_signal); }

// `advat experiment|tune CONFIG key=value...`: one config file, then overrides.
void split_config_words(const std::vector<std::string>& words, const char* command,
                        std::string& config, std::vector<std::string>& overrides) {
  for (const auto& w : words)
    if (w.find('=') != std::string::npos)
      overrides.push_back(w);
    else if (config.empty())
      config = w;
    else
      throw advat::Error(fmt::format("advat {} takes one {} config", command, command));
  if (config.empty())
    throw advat::Error(fmt::format("advat {} needs a {} config", command, command));
}

// Range checks that speak plain numbers, so that an error reads "--episodes: must be at
// least 1, got 0" (CLI11's own ranges print their type's limits, up to 1.8e308).
CLI::Validator integer_at_least(long long lo) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        long long x = 0;
        const char* end = text.data() + text.size();
        auto [p, ec] = std::from_chars(text.data(), end, x);
        if (ec != std::errc() || p != end)
          return fmt::format("must be an integer of at least {}, got '{}'", lo, text);
        if (x < lo) return fmt::format("must be at least {}, got {}", lo, text);
        return "";
      },
      fmt::format("INT>={}", lo));
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0;
        const char* end = text.data() + text.size();
        auto [p, ec] = std::from_chars(text.data(), end, x);
        if (ec != std::errc() || p != end || !(x > 0))
          return fmt::format("must be a number greater than 0, got '{}'", text);
        return "";
      },
      "NUMBER>0");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace advat::cli;
  CLI::App app{"advat: partially observable tracker/target games (AD-VAT, ICLR 2019)"};
  const advat::BuildInfo build = advat::build_info();
  app.set_version_flag(
      "--version", fmt::format("advat {} (commit {}, {})", build.version, build.commit, build.isa));
  app.require_subcommand(1);
  // Options the subcommands do not know fall through to here, so that --plugin may stand
  // before or after the subcommand.
  app.fallthrough();
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins, "load a plugin shared library (repeatable)")
      ->type_name("PATH");

  auto add_inputs = [](CLI::App* sub, std::vector<std::string>& words) {
    sub->add_option("SCENARIO", words, "scenario files, then key.path=value overrides")->required();
  };

  bool markdown = false;
  auto* list = app.add_subcommand("list", "show every registered world, reward, policy, learner");
  list->add_flag("--markdown", markdown, "print as Markdown tables");

  std::vector<std::string> eval_words, trace_words, render_words;
  EvalOptions eval;
  auto* ev = app.add_subcommand("eval", "play episodes and write eval.csv and summary.csv");
  add_inputs(ev, eval_words);
  ev->add_option("--episodes,-n", eval.episodes, "episodes per scenario")
      ->check(integer_at_least(1));
  ev->add_option("--seed", eval.seed, "base seed; episode i uses a seed derived from (seed, i)")
      ->check(integer_at_least(0));
  ev->add_option("--jobs,-j", eval.jobs, "scenarios played at once (the results do not change)")
      ->check(integer_at_least(1));
  ev->add_option("--out,-o", eval.out, "output directory");

  auto add_episode = [&](CLI::App* sub, std::vector<std::string>& words, EpisodeOptions& o,
                         const char* out_help) {
    add_inputs(sub, words);
    sub->add_option("--seed", o.seed, "base seed, as in eval")->check(integer_at_least(0));
    sub->add_option("--episode", o.episode, "which episode of `eval --seed` to replay")
        ->check(integer_at_least(0));
    sub->add_option("--out,-o", o.out, out_help);
  };
  EpisodeOptions trace;
  trace.out = "runs/trace";
  auto* tr = app.add_subcommand("trace", "play one episode and write steps.csv and map.png");
  add_episode(tr, trace_words, trace, "output directory");
  EpisodeOptions render;
  render.out = "runs/render.png";
  auto* rd = app.add_subcommand("render", "draw one episode's map and trajectories as PNG");
  add_episode(rd, render_words, render, "output PNG file");
  FrameOptions frames;
  rd->add_option("--frames", frames.dir,
                 "also write both agents' first-person views, the final top-down view and a "
                 "contact sheet as PNGs into this directory")
      ->type_name("DIR");
  rd->add_option("--every", frames.every, "with --frames: the views of every N-th step")
      ->check(integer_at_least(1));

  TrainOptions train;
  std::vector<std::string> train_words;
  auto* tn = app.add_subcommand("train", "train the learning agents of a training config");
  tn->add_option("CONFIG", train_words, "training config, then key.path=value overrides");
  tn->add_option("--out,-o", train.out, "run directory");
  tn->add_option("--resume", train.resume, "continue the run in this directory")->type_name("DIR");
  tn->add_flag("--overwrite", train.overwrite,
               "start afresh even if --out already holds a run (its files are replaced)");
  tn->add_option("--workers", train.workers, "worker threads (overrides learner.workers)")
      ->check(integer_at_least(1));
  tn->add_option("--budget", train.budget,
                 "global updates (overrides learner.global_updates), for a short run")
      ->check(integer_at_least(1));
  double time_limit_minutes = 0;
  const char* time_limit_help =
      "stop cleanly after this many minutes (checkpoint kept, resumable; exit code 4)";
  tn->add_option("--time-limit", time_limit_minutes, time_limit_help)
      ->check(positive_number())
      ->type_name("MIN");

  ExperimentOptions exp;
  std::vector<std::string> exp_words;
  auto* ex = app.add_subcommand(
      "experiment", "train several configs, then evaluate every tracker in every setting");
  ex->add_option("CONFIG", exp_words, "experiment config, then key.path=value overrides")
      ->required();
  ex->add_option("--out,-o", exp.out, "experiment directory (one subdirectory per run)");
  ex->add_option("--workers", exp.workers, "worker threads of every run")
      ->check(integer_at_least(1));
  ex->add_option("--budget", exp.budget, "global updates of every run (short version)")
      ->check(integer_at_least(1));
  ex->add_option("--time-limit", time_limit_minutes, time_limit_help)
      ->check(positive_number())
      ->type_name("MIN");
  ex->add_option("--jobs,-j", exp.jobs, "trials trained at once, each with --workers threads")
      ->check(CLI::PositiveNumber);
  ex->add_option("--shard", exp.shard,
                 "train only share K of N of the trials (1 <= K <= N); Slurm job arrays and "
                 "mpirun pick their share by themselves")
      ->type_name("K/N");
  ex->add_flag("--merge", exp.merge,
               "train nothing: evaluate the finished trials and write the tables (after shards)");
  ex->add_option("--only", exp.only,
                 "train and evaluate only these runs of the config, as the whole experiment "
                 "would: a part of it, for a machine of its own (combine the parts' tables with "
                 "notebooks_export/combine_experiments.py)")
      ->delimiter(',')
      ->type_name("RUN[,RUN...]");

  std::string export_dir, export_png, export_notebook;
  auto* xo = app.add_subcommand(
      "export", "draw a run directory's plots and write a notebook that redraws them");
  xo->add_option("RUN_DIR", export_dir,
                 "directory of advat train, eval, trace, experiment or population")
      ->required();
  xo->add_option("--png", export_png, "plot path (default RUN_DIR/<plot>.png)");
  xo->add_option("--notebook", export_notebook, "notebook path (default RUN_DIR/<plot>.ipynb)");

  std::string paired_dir;
  auto* pa = app.add_subcommand(
      "paired", "compare an experiment's arms on the same test episodes (evaluation_paired.csv)");
  pa->add_option("DIR", paired_dir,
                 "experiment directory, also one put together by combine_experiments.py")
      ->required();

  TuneCommandOptions tune;
  std::vector<std::string> tune_words;
  auto* tu = app.add_subcommand(
      "tune", "search training-config fields with NLopt; each point trains a few seeds");
  tu->add_option("CONFIG", tune_words, "tune config, then key.path=value overrides")->required();
  tu->add_option("--out,-o", tune.out, "tune directory (trials.csv, points/)");
  tu->add_option("--workers", tune.workers, "worker threads of every trial")
      ->check(CLI::PositiveNumber);
  tu->add_option("--jobs,-j", tune.jobs, "trials of a point trained at once")
      ->check(CLI::PositiveNumber);
  tu->add_option("--budget", tune.budget, "global updates of every trial (short version)")
      ->check(CLI::PositiveNumber);
  tu->add_option("--time-limit", time_limit_minutes, time_limit_help)
      ->check(CLI::PositiveNumber)
      ->type_name("MIN");

  ExploitOptions exploit;
  auto* xp = add_exploit_command(app, exploit);
  NashOptions nash;
  auto* na = add_nash_command(app, nash);
  CrossplayOptions crossplay;
  auto* cp = add_crossplay_command(app, crossplay);
  PopulationOptions population;
  auto* po = add_population_command(app, population);

  try {
    // CLI11 reports a mistyped subcommand as "a subcommand is required"; name it instead.
    for (int i = 1; i < argc; ++i) {
      const std::string word = argv[i];
      if (word == "--plugin") {
        ++i;
        continue;
      }
      if (word.empty() || word[0] == '-') continue;
      std::vector<std::string> names;
      for (const auto* sub : app.get_subcommands({})) names.push_back(sub->get_name());
      if (std::find(names.begin(), names.end(), word) == names.end()) {
        std::fprintf(stderr, "advat: error: unknown subcommand '%s'%s; known: %s\n", word.c_str(),
                     advat::did_you_mean(word, names).c_str(),
                     fmt::format("{}", fmt::join(names, ", ")).c_str());
        return 2;
      }
      break;
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    const auto parsed = app.get_subcommands();       // point at the help of the command in use
    const std::string help =
        parsed.empty() ? "advat --help" : "advat " + parsed.front()->get_name() + " --help";
    std::fprintf(stderr, "advat: error: %s (see %s)\n", e.what(), help.c_str());
    return 2;
  }

  if (tn->parsed() || ex->parsed() || tu->parsed()) {
    stop_training_on_signals();
    advat::set_training_time_limit(60 * time_limit_minutes);
  }
  if (xp->parsed()) {
    stop_training_on_signals();
    advat::set_training_time_limit(60 * exploit.time_limit_minutes);
  }
  try {
    for (const auto& p : plugins) advat::load_plugin(p);
    if (list->parsed()) return run_list(markdown);
    if (ev->parsed()) {
      eval.inputs = Inputs::split(eval_words);
      return run_eval(eval);
    }
    if (tr->parsed()) {
      trace.inputs = Inputs::split(trace_words);
      return run_trace(trace);
    }
    if (tn->parsed()) {
      train.inputs.overrides.clear();
      for (const auto& w : train_words)
        (w.find('=') != std::string::npos ? train.inputs.overrides : train.inputs.files)
            .push_back(w);
      train.plugins = plugins;
      return run_train(train);
    }
    if (ex->parsed()) {
      split_config_words(exp_words, "experiment", exp.config, exp.overrides);
      exp.plugins = plugins;
      exp.time_limit_minutes = time_limit_minutes;
      return run_experiment(exp);
    }
    if (tu->parsed()) {
      split_config_words(tune_words, "tune", tune.config, tune.overrides);
      tune.plugins = plugins;
      tune.time_limit_minutes = time_limit_minutes;
      return run_tune(tune);
    }
    if (xp->parsed()) {
      exploit.plugins = plugins;
      return run_exploit(exploit);
    }
    if (xo->parsed()) return run_export(export_dir, export_png, export_notebook);
    if (pa->parsed()) return run_paired(paired_dir);
    if (na->parsed()) return run_nash(nash);
    if (cp->parsed()) return run_crossplay(crossplay);
    if (po->parsed()) return run_population(population);
    if (rd->parsed()) {
      render.inputs = Inputs::split(render_words);
      return run_render(render, frames);
    }
  } catch (const advat::TrainingStopped& e) {
    std::fprintf(stderr, "advat: %s\n", e.what());
    return advat::training_stopped_by_time_limit() ? kExitTimeLimit : kExitInterrupted;
  } catch (const advat::Error& e) {
    std::fprintf(stderr, "advat: error: %s\n", e.what());
    return 2;
  } catch (const YAML::Exception& e) {
    std::fprintf(stderr, "advat: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "advat: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
