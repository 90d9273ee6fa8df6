// The experiment layer (libadvat_lab) from Python: `advat experiment`, `advat exploit`,
// `advat crossplay`, `advat nash`, `advat tune`, `advat psro`, `advat population`, `advat combine`
// and `advat report` as functions. advat/lab.py wraps them (program lookup, plots, results as dicts).
// Each call runs with the GIL released; its progress goes to a Python callable, one line at a time,
// with the GIL taken only for that line.
#include "lab.h"

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <signal.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

#include "advat/error.h"
#include "advat/lab/combine.h"
#include "advat/lab/crossplay.h"
#include "advat/lab/experiment.h"
#include "advat/lab/exploit.h"
#include "advat/lab/html_report.h"
#include "advat/lab/mpi.h"
#include "advat/lab/nash_report.h"
#include "advat/lab/population_report.h"
#include "advat/lab/psro.h"
#include "advat/lab/tune_search.h"
#include "advat/learner.h"
#include "advat/plugin.h"

namespace py = pybind11;

namespace advat::python {
namespace {

// An ostream buffer that hands every finished line (and what is left at the end) to a Python
// callable `write(text)`; None discards. The lab may log from its worker threads: a mutex
// keeps the lines whole.
class PythonLineBuf : public std::streambuf {
 public:
  explicit PythonLineBuf(py::object write) : write_(std::move(write)) {}
  ~PythonLineBuf() override {
    flush_line();
    py::gil_scoped_acquire gil;
    write_ = py::object();
  }

 protected:
  int_type overflow(int_type ch) override {
    if (ch == traits_type::eof()) return traits_type::not_eof(ch);
    std::lock_guard<std::mutex> lock(mu_);
    line_.push_back(char(ch));
    if (ch == '\n' || ch == '\r') emit_locked();
    return ch;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::lock_guard<std::mutex> lock(mu_);
    for (std::streamsize i = 0; i < n; ++i) {
      line_.push_back(s[i]);
      if (s[i] == '\n' || s[i] == '\r') emit_locked();
    }
    return n;
  }
  int sync() override {
    flush_line();
    return 0;
  }

 private:
  void flush_line() {
    std::lock_guard<std::mutex> lock(mu_);
    emit_locked();
  }
  void emit_locked() {
    if (line_.empty()) return;
    std::string text;
    text.swap(line_);
    py::gil_scoped_acquire gil;
    if (write_.is_none()) return;
    try {
      write_(text);
    } catch (py::error_already_set&) {
      // A log that cannot be written must not end the run; its error is dropped.
    }
  }

  py::object write_;
  std::mutex mu_;
  std::string line_;
};

// The errors the CLI prints as "advat: error: <text>" come out as advat.Error with the text.
template <typename F>
auto user_errors(F&& f) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    throw Error(e.what());
  }
}

// While the lab runs: the first SIGINT or SIGTERM asks for a clean stop, as in the CLI (the
// pool installs its own for the trainings); Python's handlers are back afterwards.
class StopSignals {
 public:
  StopSignals() {
    sigaction(SIGINT, nullptr, &int_);
    sigaction(SIGTERM, nullptr, &term_);
    clear_training_stop();
    lab::on_first_stop_signal(on_stop);
  }
  ~StopSignals() {
    sigaction(SIGINT, &int_, nullptr);
    sigaction(SIGTERM, &term_, nullptr);
    clear_training_stop();
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static void on_stop(int) { request_training_stop(); }
  struct sigaction int_ = {}, term_ = {};
};

// A command that trains through child `advat train` processes, as the CLI runs it: the plugins
// loaded, Ctrl-C / SIGTERM and the time limit stopping it cleanly, its log lines sent to
// Python's `write`, the GIL released meanwhile.
void run_training_command(const std::vector<std::string>& plugins, double time_limit_minutes,
                          py::object write, const std::function<void(std::ostream&)>& body) {
  PythonLineBuf buf(std::move(write));
  py::gil_scoped_release release;
  user_errors([&] {
    for (const auto& p : plugins) load_plugin(p);
    StopSignals signals;  // before the time limit: it clears a pending stop
    set_training_time_limit(60 * time_limit_minutes);
    struct NoLimitAfter {
      ~NoLimitAfter() { set_training_time_limit(0); }
    } no_limit_after;
    std::ostream log(&buf);
    body(log);
    log.flush();
    return 0;
  });
}

lab::PoolOptions pool_options(int jobs, int workers, int64_t budget, const std::string& program,
                              const std::vector<std::string>& plugins, double time_limit_minutes,
                              bool tty) {
  return {.jobs = jobs,
          .workers = workers,
          .budget = budget,
          .plugins = plugins,
          .time_limit_minutes = time_limit_minutes,
          .tty = tty,
          .program = program};
}

// Returns the experiment directory when this process wrote the tables (then plots may be
// drawn), "" when it trained a shard only.
std::string experiment(const std::string& config, const std::vector<std::string>& overrides,
                       const std::string& out, int jobs, int workers, int64_t budget,
                       const std::string& program, const std::vector<std::string>& plugins,
                       const std::string& shard, bool merge, const std::vector<std::string>& only,
                       double time_limit_minutes, bool tty, py::object write) {
  lab::ExperimentOptions o;
  o.config = config, o.overrides = overrides, o.out = out;
  o.shard = shard, o.merge = merge, o.only = only;
  o.pool = pool_options(jobs, workers, budget, program, plugins, time_limit_minutes, tty);
  o.join_ranks = lab::join_mpi_ranks;
  std::string tables_in;  // draw_plots is called once the tables are written
  o.draw_plots = [&tables_in](const std::string& dir) { tables_in = dir; };
  run_training_command(plugins, time_limit_minutes, std::move(write),
                       [&](std::ostream& log) { lab::run_experiment(o, log); });
  return tables_in;
}

// `advat exploit`: best responses trained (child `advat train` processes) against the
// config's frozen trackers (target: targets), then cross-played with the population.
void exploit(const std::string& config, const std::vector<std::string>& overrides,
             const std::string& out, bool target, int jobs, int workers, int64_t budget,
             const std::string& program, const std::vector<std::string>& plugins,
             double time_limit_minutes, bool tty, py::object write) {
  lab::ExploitOptions o;
  o.config = config, o.overrides = overrides, o.out = out, o.target = target;
  o.pool = pool_options(jobs, workers, budget, program, plugins, time_limit_minutes, tty);
  o.join_ranks = lab::join_mpi_ranks;
  run_training_command(plugins, time_limit_minutes, std::move(write),
                       [&](std::ostream& log) { lab::run_exploit(o, log); });
}

// `advat tune`: every point a small sweep trained by child `advat train` processes.
void tune(const std::string& config, const std::vector<std::string>& overrides,
          const std::string& out, int jobs, int workers, int64_t budget, const std::string& program,
          const std::vector<std::string>& plugins, double time_limit_minutes, bool tty,
          py::object write) {
  lab::TuneSearchOptions o{
      config, overrides, out,
      pool_options(jobs, workers, budget, program, plugins, time_limit_minutes, tty)};
  run_training_command(plugins, time_limit_minutes, std::move(write),
                       [&](std::ostream& log) { lab::run_tune(o, log); });
}

// `advat psro`: best responses trained by child `advat train` processes; `draw(dir, png,
// notebook, what)` (or None) draws psro.png in Python once the tables are written, with the
// GIL taken for it.
void psro(const std::string& config, const std::vector<std::string>& overrides,
          const std::string& out, int iterations, int jobs, int workers, int64_t budget,
          const std::string& program, const std::vector<std::string>& plugins,
          double time_limit_minutes, bool tty, py::object draw, py::object write) {
  lab::PsroOptions o;
  o.config = config, o.overrides = overrides, o.out = out, o.iterations = iterations;
  o.pool = pool_options(jobs, workers, budget, program, plugins, time_limit_minutes, tty);
  o.draw_plots = [&draw](const std::string& dir, const std::string& png,
                         const std::string& notebook, const std::string& what) {
    py::gil_scoped_acquire gil;
    if (!draw.is_none()) draw(dir, png, notebook, what);
  };
  run_training_command(plugins, time_limit_minutes, std::move(write),
                       [&](std::ostream& log) { lab::run_psro(o, log); });
}

// `advat population`; `draw(dir, png, notebook, what)` (or None) draws the plots in Python,
// with the GIL taken for it, before the closing lines that say whether they were drawn.
std::string population(const std::string& run_dir, const std::string& out,
                       const std::string& scenario, const std::vector<std::string>& overrides,
                       int episodes, int jobs, int every, uint64_t seed, double z, py::object draw,
                       py::object write) {
  lab::PopulationOptions o;
  o.run_dir = run_dir, o.out = out, o.scenario = scenario, o.overrides = overrides;
  o.episodes = episodes, o.jobs = jobs, o.every = every, o.seed = seed, o.z = z;
  std::string written;
  o.draw_plots = [&](const std::string& dir, const std::string& png, const std::string& notebook,
                     const std::string& what) {
    written = dir;
    py::gil_scoped_acquire gil;
    if (!draw.is_none()) draw(dir, png, notebook, what);
  };
  PythonLineBuf buf(std::move(write));
  py::gil_scoped_release release;
  user_errors([&] {
    std::ostream log(&buf);
    lab::run_population(o, log);
    log.flush();
    return 0;
  });
  return written;
}

std::vector<std::string> combine(const std::string& out, const std::vector<std::string>& parts) {
  py::gil_scoped_release release;
  return user_errors([&] { return lab::combine_experiments(out, parts); });
}

std::string report(const std::string& dir) {
  py::gil_scoped_release release;
  return user_errors([&] { return lab::write_html_report(dir); });
}

void crossplay(const std::string& config, const std::vector<std::string>& overrides,
               const std::string& out, int jobs, py::object write) {
  lab::CrossplayOptions o;
  o.config = config, o.overrides = overrides, o.out = out, o.jobs = jobs;
  PythonLineBuf buf(std::move(write));
  py::gil_scoped_release release;
  user_errors([&] {
    std::ostream log(&buf);
    lab::run_crossplay(o, log);
    log.flush();
    return 0;
  });
}

bool nash(const std::string& payoff, const std::string& out, const std::string& metric,
          const std::string& game, const std::string& target_metric,
          const std::vector<std::string>& where, int bootstrap, const std::string& episodes_csv,
          uint64_t seed, py::object write) {
  lab::NashOptions o;
  o.payoff = payoff, o.out = out, o.metric = metric, o.game = game;
  o.target_metric = target_metric, o.where = where, o.bootstrap = bootstrap;
  o.episodes_csv = episodes_csv, o.seed = seed;
  if (game != "zero-sum" && game != "general-sum")
    throw Error("nash: game '" + game + "' is neither 'zero-sum' nor 'general-sum'");
  if (bootstrap < 0)
    throw Error("nash: bootstrap must be at least 0, not " + std::to_string(bootstrap));
  PythonLineBuf buf(std::move(write));
  py::gil_scoped_release release;
  return user_errors([&] {
    std::ostream log(&buf);
    const bool certified = lab::run_nash(o, log);
    log.flush();
    return certified;
  });
}

}  // namespace

void bind_lab(py::module_& m) {
  // After advat.Error (module.cc), so that pybind11 tries it first.
  py::register_exception<TrainingStopped>(m, "TrainingStopped", m.attr("Error"));
  m.def("_experiment", &experiment, py::arg("config"), py::arg("overrides"), py::arg("out"),
        py::arg("jobs"), py::arg("workers"), py::arg("budget"), py::arg("program"),
        py::arg("plugins"), py::arg("shard"), py::arg("merge"), py::arg("only"),
        py::arg("time_limit_minutes"), py::arg("tty"), py::arg("write"));
  m.def("_exploit", &exploit, py::arg("config"), py::arg("overrides"), py::arg("out"),
        py::arg("target"), py::arg("jobs"), py::arg("workers"), py::arg("budget"),
        py::arg("program"), py::arg("plugins"), py::arg("time_limit_minutes"), py::arg("tty"),
        py::arg("write"));
  m.def("_crossplay", &crossplay, py::arg("config"), py::arg("overrides"), py::arg("out"),
        py::arg("jobs"), py::arg("write"));
  m.def("_tune", &tune, py::arg("config"), py::arg("overrides"), py::arg("out"), py::arg("jobs"),
        py::arg("workers"), py::arg("budget"), py::arg("program"), py::arg("plugins"),
        py::arg("time_limit_minutes"), py::arg("tty"), py::arg("write"));
  m.def("_psro", &psro, py::arg("config"), py::arg("overrides"), py::arg("out"),
        py::arg("iterations"), py::arg("jobs"), py::arg("workers"), py::arg("budget"),
        py::arg("program"), py::arg("plugins"), py::arg("time_limit_minutes"), py::arg("tty"),
        py::arg("draw"), py::arg("write"));
  m.def("_population", &population, py::arg("run_dir"), py::arg("out"), py::arg("scenario"),
        py::arg("overrides"), py::arg("episodes"), py::arg("jobs"), py::arg("every"),
        py::arg("seed"), py::arg("z"), py::arg("draw"), py::arg("write"));
  m.def("_combine", &combine, py::arg("out"), py::arg("parts"));
  m.def("_report", &report, py::arg("dir"));
  m.def("_nash", &nash, py::arg("payoff"), py::arg("out"), py::arg("metric"), py::arg("game"),
        py::arg("target_metric"), py::arg("where"), py::arg("bootstrap"), py::arg("episodes_csv"),
        py::arg("seed"), py::arg("write"));
}

}  // namespace advat::python
