// The app of `advat`: every subcommand registered, the options' one shape, and the one place
// where errors become a message and an exit code.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>
#include <yaml-cpp/exceptions.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>

#include "advat/build.h"
#include "advat/error.h"
#include "advat/lab/mpi.h"
#include "advat/lab/runner.h"
#include "advat/plugin.h"
#include "commands.h"
#include "exporter.h"

namespace advat::cli {
namespace {

constexpr int kExitInterrupted = 130, kExitTimeLimit = 4;

extern "C" void on_stop_signal(int) {
  request_training_stop();
  static const char msg[] =
      "\nadvat: stopping after the current updates or episodes; the run stays resumable (again "
      "to kill)\n";
  [[maybe_unused]] ssize_t n = ::write(2, msg, sizeof msg - 1);
}

// The final error line, to stderr and, when a sweep started this process, to the pool's
// pipe too (lab/runner.h): a full disk cannot take it into the trial's log.
void print_error(const char* kind, const char* what) {
  std::fprintf(stderr, "advat: %s%s\n", kind, what);
  const char* fd_text = std::getenv(lab::kErrorFdVariable);
  int fd = -1;
  if (!fd_text || std::from_chars(fd_text, fd_text + std::strlen(fd_text), fd).ec != std::errc() ||
      fd < 0)
    return;
  const std::string line = fmt::format("{}{}\n", kind, what);
  [[maybe_unused]] const ssize_t n = ::write(fd, line.data(), line.size());
}

template <class T>
CLI::Validator integer_at_least(long long lo) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        T x = 0;
        const char* end = text.data() + text.size();
        auto [p, ec] = std::from_chars(text.data(), end, x);
        if (ec == std::errc::result_out_of_range)
          return fmt::format("must be an integer from {} to {}, got {}", lo,
                             std::numeric_limits<T>::max(), text);
        if (ec != std::errc() || p != end) {
          long long y = 0;  // a negative number for an unsigned option is out of range
          auto [q, e] = std::from_chars(text.data(), end, y);
          if (e == std::errc() && q == end && y < lo)
            return fmt::format("must be at least {}, got {}", lo, text);
          return fmt::format("must be an integer of at least {}, got '{}'", lo, text);
        }
        if (static_cast<long long>(x) < lo)
          return fmt::format("must be at least {}, got {}", lo, text);
        return "";
      },
      fmt::format("INT>={}", lo));
}

template <class T>
CLI::Option* add_integer_of(CLI::App* app, const std::string& name, T& value,
                            const std::string& help, long long at_least) {
  return app->add_option(name, value, help)->check(integer_at_least<T>(at_least));
}

// "advat: error: unknown subcommand 'x'; known: ..." instead of CLI11's "a subcommand is
// required" for a mistyped one. Returns false after printing it.
bool known_subcommand(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--plugin" || word == "--allow-plugin-dir") {
      ++i;
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    std::vector<std::string> names;
    for (const auto* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), word) != names.end()) return true;
    std::fprintf(stderr, "advat: error: unknown subcommand '%s'%s; known: %s\n", word.c_str(),
                 did_you_mean(word, names).c_str(),
                 fmt::format("{}", fmt::join(names, ", ")).c_str());
    return false;
  }
  return true;
}

}  // namespace

CLI::Option* add_integer(CLI::App* app, const std::string& name, int& value,
                         const std::string& help, long long at_least) {
  return add_integer_of(app, name, value, help, at_least);
}
CLI::Option* add_integer(CLI::App* app, const std::string& name, int64_t& value,
                         const std::string& help, long long at_least) {
  return add_integer_of(app, name, value, help, at_least);
}
CLI::Option* add_integer(CLI::App* app, const std::string& name, uint64_t& value,
                         const std::string& help, long long at_least) {
  return add_integer_of(app, name, value, help, at_least);
}

CLI::Option* add_positive(CLI::App* app, const std::string& name, double& value,
                          const std::string& help) {
  const CLI::Validator positive(
      [](std::string& text) -> std::string {
        double x = 0;
        const char* end = text.data() + text.size();
        auto [p, ec] = std::from_chars(text.data(), end, x);
        if (ec != std::errc() || p != end || !(x > 0))
          return fmt::format("must be a number greater than 0, got '{}'", text);
        return "";
      },
      "NUMBER>0");
  return app->add_option(name, value, help)->check(positive);
}

CLI::Option* add_time_limit(CLI::App* app, double& minutes, const std::string& help) {
  return add_positive(app, "--time-limit", minutes, help)->type_name("MIN");
}

ConfigWords config_then_overrides(const std::vector<std::string>& words, const std::string& what) {
  ConfigWords w;
  for (const auto& word : words)
    if (word.find('=') != std::string::npos)
      w.overrides.push_back(word);
    else if (w.config.empty())
      w.config = word;
    else
      throw Error(fmt::format("advat {} takes one {} config", what, what));
  if (w.config.empty())
    throw Error(
        fmt::format("advat {} needs {} {} config", what, what == "exploit" ? "an" : "a", what));
  return w;
}

lab::PoolOptions pool_options(int jobs, int workers, int64_t budget, const Context& c) {
  return {.jobs = jobs,
          .workers = workers,
          .budget = budget,
          .plugins = c.plugins,
          .time_limit_minutes = c.time_limit_minutes,
          .tty = ::isatty(1) != 0};
}

void draw_exported_plots(const std::string& dir, const std::string& png,
                         const std::string& notebook, const std::string& what) {
  std::string why;
  try {
    if (run_exporter(dir, png, notebook, true) == 0) return;
  } catch (const Error& e) {
    why = std::string(" (") + e.what() + ")";
  }
  fmt::print("{} not drawn{} (the tables are written); retry with: {}\n", what, why,
             export_command(dir, png, notebook));
}

void draw_sweep_plots(const std::string& dir) {
  const std::filesystem::path out(dir);
  draw_exported_plots(dir, (out / "learning_curves.png").string(),
                      (out / "experiment.ipynb").string(), "learning curves");
}

Program make_program() {
  Program p;
  p.app = std::make_unique<CLI::App>(
      "advat: partially observable tracker/target games (AD-VAT, ICLR 2019)");
  p.context = std::make_unique<Context>();
  CLI::App& app = *p.app;
  const BuildInfo build = build_info();
  app.set_version_flag(
      "--version", fmt::format("advat {} (commit {}, {})", build.version, build.commit, build.isa));
  app.require_subcommand(1);
  // Options the subcommands do not know fall through to here, so that --plugin may stand
  // before or after the subcommand.
  app.fallthrough();
  app.add_option("--plugin", p.context->plugins, "load a plugin shared library (repeatable)")
      ->type_name("PATH");
  app.add_option("--allow-plugin-dir", p.context->allowed_plugin_dirs,
                 "let scenarios load plugins from this folder (repeatable; a plugin is native "
                 "code, docs/plugins.md)")
      ->type_name("DIR");
  for (auto add :
       {add_list_command, add_eval_command, add_trace_command, add_render_command,
        add_train_command, add_experiment_command, add_paired_command, add_combine_command,
        add_tune_command, add_exploit_command, add_psro_command, add_nash_command,
        add_crossplay_command, add_population_command, add_export_command, add_report_command})
    p.commands.push_back(add(app, *p.context));
  return p;
}

int run_advat(int argc, char** argv) {
  Program p = make_program();
  CLI::App& app = *p.app;
  try {
    if (!known_subcommand(app, argc, argv)) return 2;
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    const auto parsed = app.get_subcommands();       // point at the help of the command in use
    const std::string help =
        parsed.empty() ? "advat --help" : "advat " + parsed.front()->get_name() + " --help";
    std::fprintf(stderr, "advat: error: %s (see %s)\n", e.what(), help.c_str());
    return 2;
  }
  try {
    for (const Command& c : p.commands) {
      if (!c.app->parsed()) continue;
      if (c.trains) {
        // First Ctrl-C or SIGTERM: a clean stop (checkpoint, then exit); the second: the default.
        lab::on_first_stop_signal(on_stop_signal);
        set_training_time_limit(60 * p.context->time_limit_minutes);
      }
      for (const auto& dir : p.context->allowed_plugin_dirs) {
        allow_plugin_dir(dir);
        // Child trainings (sweeps, exploit, tune) read the same scenarios: they inherit it.
        const char* before = std::getenv("ADVAT_PLUGIN_DIRS");
        const std::string dirs = before && *before ? std::string(before) + ":" + dir : dir;
        ::setenv("ADVAT_PLUGIN_DIRS", dirs.c_str(), 1);
      }
      for (const auto& plugin : p.context->plugins) load_plugin(plugin);
      return c.run();
    }
  } catch (const TrainingStopped& e) {
    std::fprintf(stderr, "advat: %s\n", e.what());
    return training_stopped_by_time_limit() ? kExitTimeLimit : kExitInterrupted;
  } catch (const Error& e) {
    print_error("error: ", e.what());
    return 2;
  } catch (const YAML::Exception& e) {
    print_error("error: ", e.what());
    return 2;
  } catch (const std::exception& e) {
    print_error("internal error: ", e.what());
    return 3;
  }
  return 0;
}

}  // namespace advat::cli
