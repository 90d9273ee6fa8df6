"""The experiment layer from Python: `advat experiment`, `advat exploit`, `advat crossplay`,
`advat nash`, `advat tune`, `advat psro`, `advat population`, `advat combine` and `advat report` as
functions running the same C++ (libadvat_lab) as the program, and load_results, the CSV tables of a run or
experiment directory as arrays. See docs/python.md."""

import os
import shutil
import sys
import tempfile

import numpy as np

from . import _advat
from ._advat import Error

__all__ = ["experiment", "exploit", "crossplay", "nash", "tune", "psro", "population", "combine",
           "report", "load_results", "find_program"]


def _writer(quiet):
    """The callable the C++ log lines go to: sys.stdout as it is at call time (a notebook's
    cell output included), flushed each line."""
    try:
        sys.stdout.flush()  # what Python printed before comes first
    except (AttributeError, ValueError):
        pass
    if quiet:
        return None
    out = sys.stdout

    def write(text):
        out.write(text)
        out.flush()

    return write


def _isatty():
    try:
        return bool(sys.stdout.isatty())
    except (AttributeError, ValueError):
        return False


def _words(value, what):
    """A list of strings from a string (one word) or an iterable of them."""
    if value is None:
        return []
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    out = [os.fspath(v) if isinstance(v, os.PathLike) else v for v in value]
    for v in out:
        if not isinstance(v, str):
            raise TypeError(f"{what}: expected strings, got {type(v).__name__}")
    return out


def _count(value, name, minimum):
    """None -> 0 (the program's default); else an int >= minimum."""
    if value is None:
        return 0
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{name} must be an int, not {type(value).__name__}")
    if value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, not {value}")
    return value


def find_program(program=None):
    """The `advat` program the experiment's child trainings run (`advat train`): `program`
    when given, else $ADVAT_BIN, else the program beside this package (the build tree's
    BUILD/advat for BUILD/python/advat, an installation's PREFIX/bin/advat for
    PREFIX/lib/advat/python/advat), else `advat` on $PATH. Raises advat.Error when none is
    an executable file."""
    tried = []

    def usable(path):
        tried.append(path)
        return os.path.isfile(path) and os.access(path, os.X_OK)

    if program is not None:
        p = os.path.abspath(os.fspath(program))
        if usable(p):
            return p
        raise Error(f"program={program}: not an executable file")
    env = os.environ.get("ADVAT_BIN")
    if env:
        p = os.path.abspath(env)
        if usable(p):
            return p
        raise Error(f"ADVAT_BIN={env}: not an executable file")
    d = os.path.dirname(os.path.abspath(__file__))
    for _ in range(5):
        d = os.path.dirname(d)
        for p in (os.path.join(d, "advat"), os.path.join(d, "bin", "advat")):
            if usable(p):
                return p
    on_path = shutil.which("advat")
    if on_path:
        return os.path.abspath(on_path)
    raise Error("cannot find the advat program (the experiment's trainings run `advat train`): "
                "pass program=PATH or set ADVAT_BIN; looked at " + ", ".join(tried)
                + " and $PATH")


def experiment(config, out="runs/experiment", jobs=1, workers=None, budget=None, overrides=(),
               program=None, plugins=(), shard=None, merge=False, only=(), time_limit=None,
               plots=True, quiet=False):
    """Runs an experiment config as `advat experiment CONFIG [OVERRIDES] --out OUT --jobs JOBS
    --workers W --budget B` does and returns the output directory OUT.

    Several trainings (the config's runs x grid x seeds), `jobs` at a time, then every trained
    tracker evaluated in every setting, then the tables (trials.csv, arms.csv, evaluation.csv,
    table.csv, ...) and, with plots=True and matplotlib/nbformat installed, learning_curves.png
    and experiment.ipynb. Resumable: call it again with the same arguments to continue.
    overrides: "key=value" as on the command line; the experiment config's own keys (seeds,
    evaluate.*, profile, ...) change it, every other key (learner.*, validation.*, test.*,
    scenario keys) goes to every run after its own overrides.

    Each training is a child process `advat train ...` of the advat *program*, not of Python:
    find_program(program) picks it (program=, else $ADVAT_BIN, else the program beside this
    package, else `advat` on $PATH). workers/budget: None keeps each run's own; shard "K/N",
    merge and only=[run, ...] are --shard, --merge and --only; time_limit=MIN is --time-limit
    (no trial starts after it, running ones stop at it); plugins are loaded here and
    passed on to the trainings (--plugin). Progress is printed on sys.stdout (quiet=True: not).
    The GIL is released while it runs, so other Python threads go on.

    Raises advat.Error with the program's one-line message (file:line for a bad config), and
    advat.TrainingStopped (a subclass) after Ctrl-C / SIGTERM / the time limit stopped it
    cleanly (resumable).
    """
    out = os.fspath(out)
    shard_text = "" if shard is None else str(shard)
    jobs = _count(1 if jobs is None else jobs, "jobs", 1)
    minutes = _minutes(time_limit)
    exe = find_program(program)
    tables = _advat._experiment(
        os.fspath(config), _words(overrides, "overrides"), out, jobs,
        _count(workers, "workers", 1), _count(budget, "budget", 1), exe,
        _words(plugins, "plugins"), shard_text, bool(merge), _words(only, "only"), minutes,
        _isatty(),
        _writer(quiet))
    if tables and plots:
        _draw_plots(tables, quiet)
        report(tables)  # again, now with the plots
    return out


def exploit(config, out="runs/exploit", jobs=1, workers=None, budget=None, overrides=(),
            target=False, program=None, plugins=(), time_limit=None, quiet=False):
    """Runs an exploit config as `advat exploit CONFIG [OVERRIDES] --out OUT --jobs JOBS
    --workers W --budget B [--target]` does and returns the output directory OUT.

    Best responses are trained against every frozen tracker of the config (target=True: every
    frozen target) over its seeds, `jobs` at a time, then the population with the best
    responses added is cross-played (`jobs` cells at once); OUT then holds exploit.csv,
    best_responses.csv, payoff.csv (what nash() reads) and crossplay.csv. Resumable: call it
    again with the same arguments to continue.

    As for experiment(), each training is a child process `advat train ...` of the advat
    program that find_program(program) picks; workers/budget: None keeps the config's own;
    time_limit=MIN is --time-limit; plugins are loaded here and passed on to the trainings.
    Progress is printed on sys.stdout (quiet=True: not); the GIL is released while it runs.

    Raises advat.Error with the program's one-line message (file:line for a bad config), and
    advat.TrainingStopped after Ctrl-C / SIGTERM / the time limit stopped it cleanly.
    """
    out = os.fspath(out)
    jobs = _count(1 if jobs is None else jobs, "jobs", 1)
    minutes = _minutes(time_limit)
    exe = find_program(program)
    _advat._exploit(
        os.fspath(config), _words(overrides, "overrides"), out, bool(target), jobs,
        _count(workers, "workers", 1), _count(budget, "budget", 1), exe,
        _words(plugins, "plugins"), minutes, _isatty(), _writer(quiet))
    return out


def _minutes(time_limit):
    minutes = 0.0 if time_limit is None else float(time_limit)
    if time_limit is not None and not minutes > 0:
        raise ValueError(f"time_limit must be a positive number of minutes, not {time_limit}")
    return minutes


def tune(config, out="runs/tune", jobs=1, workers=None, budget=None, overrides=(),
         program=None, plugins=(), time_limit=None, quiet=False):
    """Runs a tune config as `advat tune CONFIG [OVERRIDES] --out OUT --jobs JOBS --workers W
    --budget B` does and returns the output directory OUT, which then holds trials.csv (one
    row per point: its field values, objective and interval) and points/ (each point a small
    sweep). As for experiment(), each training is a child process `advat train ...` of the
    advat program that find_program(program) picks, `jobs` trials of a point at once;
    workers/budget: None keeps the config's own; time_limit=MIN is --time-limit. Resumable:
    call it again with the same arguments. Progress on sys.stdout (quiet=True: not); the GIL
    is released while it runs. Raises advat.Error with the program's one-line message, and
    advat.TrainingStopped after Ctrl-C / SIGTERM / the time limit stopped it cleanly."""
    out = os.fspath(out)
    jobs = _count(1 if jobs is None else jobs, "jobs", 1)
    minutes = _minutes(time_limit)
    exe = find_program(program)
    _advat._tune(os.fspath(config), _words(overrides, "overrides"), out, jobs,
                 _count(workers, "workers", 1), _count(budget, "budget", 1), exe,
                 _words(plugins, "plugins"), minutes, _isatty(), _writer(quiet))
    return out


def psro(config, out="runs/psro", iterations=None, jobs=1, workers=None, budget=None,
         overrides=(), program=None, plugins=(), time_limit=None, plots=True, quiet=False):
    """Runs a PSRO config as `advat psro CONFIG [OVERRIDES] --out OUT --iterations N --jobs
    JOBS --workers W --budget B` does and returns the output directory OUT, which then holds
    psro.csv (one row per iteration: meta value and NashConv with their intervals),
    meta_strategies.csv, tracker_mixture.yaml and target_mixture.yaml (the final Nash
    mixtures as `mixture` policy blocks) and, with plots=True and matplotlib/nbformat
    installed, psro.png and psro.ipynb. Resumable: call it again with the same arguments.

    overrides: "key=value"; the PSRO config's own keys (iterations, best_response.*, ...)
    change it, every other key goes to both roles' best-response trainings. iterations: None
    keeps the config's. As for experiment(), each best response is a child process
    `advat train ...` of the advat program that find_program(program) picks, `jobs` at a time;
    workers/budget: None keeps the configs' own (budget: global updates of each best
    response); time_limit=MIN is --time-limit. Progress on sys.stdout (quiet=True: not); the
    GIL is released while it runs. Raises advat.Error with the program's one-line message,
    and advat.TrainingStopped after Ctrl-C / SIGTERM / the time limit stopped it cleanly."""
    out = os.fspath(out)
    jobs = _count(1 if jobs is None else jobs, "jobs", 1)
    minutes = _minutes(time_limit)
    exe = find_program(program)

    def draw(d, png, notebook, what):
        _export_plots(d, png, notebook, what, quiet)

    _advat._psro(os.fspath(config), _words(overrides, "overrides"), out,
                 _count(iterations, "iterations", 1), jobs, _count(workers, "workers", 1),
                 _count(budget, "budget", 1), exe, _words(plugins, "plugins"), minutes,
                 _isatty(), draw if plots else None, _writer(quiet))
    return out


def population(run, out=None, scenario=None, overrides=(), episodes=20, jobs=1, every=1, seed=1,
               z=2.0, plots=True, quiet=False):
    """One training run's snapshots against each other, as `advat population RUN [OVERRIDES]
    --out OUT --scenario S --episodes N --jobs J --every M --seed S --z Z` does; returns the
    output directory (default RUN/population), which then holds payoff.csv, crossplay.csv,
    nash_over_time.csv, cycling.csv and, with plots=True and matplotlib/nbformat installed,
    population.png and population.ipynb. Resumable cell by cell. In this process, with the
    GIL released; progress on sys.stdout (quiet=True: not). Raises advat.Error like the
    program."""
    for name, value, minimum in (("episodes", episodes, 2), ("jobs", jobs, 1),
                                 ("every", every, 1), ("seed", seed, 0)):
        _count(value, name, minimum)
    if not float(z) > 0:
        raise ValueError(f"z must be a positive number, not {z}")
    run = os.fspath(run)

    def draw(d, png, notebook, what):
        _export_plots(d, png, notebook, what, quiet)

    written = _advat._population(run, "" if out is None else os.fspath(out),
                                 "" if scenario is None else os.fspath(scenario),
                                 _words(overrides, "overrides"), episodes, jobs, every, seed,
                                 float(z), draw if plots else None, _writer(quiet))
    return written or (os.path.join(run, "population") if out is None else os.fspath(out))


def combine(out, parts, plots=True, quiet=False):
    """Puts the parts of one experiment together as `advat combine OUT PART...` does (each
    part an experiment directory of `advat experiment ... --only RUN` or of its own seeds) and
    returns OUT, which then holds the tables of the whole, parts.csv and, with plots=True,
    learning_curves.png, evaluation.png and experiment.ipynb. Prints the files written on
    sys.stdout (quiet=True: not). Raises advat.Error with the program's one-line message
    (parts that are not of one experiment, an arm's seed in two parts, an OUT already
    used)."""
    out = os.fspath(out)
    written = _advat._combine(out, _words(parts, "parts"))
    if plots:
        _draw_plots(out, quiet)
    if not quiet:
        for f in written + [os.path.join(out, n) for n in
                            ("learning_curves.png", "evaluation.png", "experiment.ipynb")]:
            if os.path.exists(f):
                print(f)
    return out


def report(dir):
    """Writes DIR/report.html as `advat report DIR` does: one static page of a result
    directory (its tables with intervals, plots, videos, resolved configuration and a link to
    every CSV, by relative paths; no script, no network) and returns its path. experiment(),
    exploit() write it at their end. Raises advat.Error if DIR is not a directory."""
    return _advat._report(os.fspath(dir))


def _export_plots(d, png, notebook, what, quiet):
    """As the program's draw_exported_plots: the plots fail softly (the tables are
    written)."""
    try:
        from .results import export

        export.export(d, png, notebook)
    except Exception as e:  # noqa: BLE001 - a missing plotting library must not fail the run
        if not quiet:
            print(f"{what} not drawn ({e}) (the tables are written); retry with: "
                  f"advat export {d} --png {png} --notebook {notebook}")


def _draw_plots(d, quiet):
    """As the program's draw_sweep_plots."""
    _export_plots(d, os.path.join(d, "learning_curves.png"),
                  os.path.join(d, "experiment.ipynb"), "learning curves", quiet)


def crossplay(config, out="runs/crossplay", jobs=1, overrides=(), quiet=False):
    """Runs a crossplay config as `advat crossplay CONFIG [OVERRIDES] --out OUT --jobs JOBS`
    does (every tracker against every target in every scenario, `jobs` cells at once,
    resumable) and returns OUT, which then holds crossplay.csv and payoff.csv (what nash()
    reads). In this process, with the GIL released. Raises advat.Error like the program."""
    out = os.fspath(out)
    _advat._crossplay(os.fspath(config), _words(overrides, "overrides"), out,
                      _count(1 if jobs is None else jobs, "jobs", 1), _writer(quiet))
    return out


def _payoff_path(path):
    path = os.fspath(path)
    if os.path.isdir(path):
        for name in ("payoff.csv", "summary.csv"):
            if os.path.isfile(os.path.join(path, name)):
                return os.path.join(path, name)
        raise Error(f"{path}: a directory without payoff.csv or summary.csv")
    return path


def _strategies(rows):
    by_role = {}
    for r in rows:
        d = by_role.setdefault(r["role"], {"strategies": [], "probabilities": [],
                                           "payoff_vs_mix": [], "support_frequency": []})
        d["strategies"].append(r["strategy"])
        d["probabilities"].append(float(r["probability"]))
        d["payoff_vs_mix"].append(float(r["payoff_vs_mix"]))
        d["support_frequency"].append(float(r["support_frequency"]))
    for d in by_role.values():
        for k in ("probabilities", "payoff_vs_mix", "support_frequency"):
            d[k] = np.array(d[k], dtype=float)
    return by_role


def nash(payoff, metric="ar", game="zero-sum", target_metric="target_return", where=(),
         bootstrap=None, episodes_csv=None, seed=1, out=None, quiet=True):
    """The Nash equilibrium of a trackers x targets payoff table, as `advat nash PAYOFF
    --metric M --game G ...` solves and certifies it. `payoff` is a payoff.csv / summary.csv
    or a directory holding one (crossplay's output); where=["COLUMN=VALUE", ...] filters rows;
    bootstrap=B with episodes_csv (crossplay.csv, eval.csv) adds intervals; out: also write
    nash.csv, value.csv and command.yaml there (default: nothing is kept).

    Returns a dict: "game"; "certified" (every equilibrium found is certified; the program
    exits 1 otherwise); for the first equilibrium "value", "target_value", "gap", "solver",
    "status", "value_low", "value_high", and per role "tracker" / "target": {"strategies":
    [names], "probabilities": array, "payoff_vs_mix": array, "support_frequency": array};
    "equilibria": a list of such dicts, one per equilibrium (zero-sum: one; general-sum: every
    one found, best for the tracker first; empty when none was found). Raises advat.Error with
    the program's one-line message (file:line)."""
    from .results import read_csv

    keep = out is not None
    d = os.fspath(out) if keep else tempfile.mkdtemp(prefix="advat-nash-")
    try:
        certified = _advat._nash(
            _payoff_path(payoff), d, metric, game, target_metric, _words(where, "where"),
            _count(bootstrap, "bootstrap", 1), "" if episodes_csv is None else
            os.fspath(episodes_csv), int(seed), _writer(quiet))
        values = read_csv(os.path.join(d, "value.csv"))
        mixes = read_csv(os.path.join(d, "nash.csv"))
    finally:
        if not keep:
            shutil.rmtree(d, ignore_errors=True)
    value_rows = [dict(zip(values, r)) for r in zip(*values.values())]
    mix_rows = [dict(zip(mixes, r)) for r in zip(*mixes.values())]
    equilibria = []
    for v in value_rows:
        e = {k: v[k] for k in ("value", "target_value", "gap", "solver", "status", "value_low",
                               "value_high") if k in v}
        for k in ("value", "target_value", "gap", "value_low", "value_high"):
            if k in e:
                e[k] = float(e[k])
        e["equilibrium"] = int(v["equilibrium"])
        e.update(_strategies([m for m in mix_rows
                              if int(m["equilibrium"]) == e["equilibrium"]]))
        equilibria.append(e)
    result = {"game": game, "certified": bool(certified), "equilibria": equilibria}
    if equilibria:
        result.update({k: v for k, v in equilibria[0].items() if k != "equilibrium"})
    if keep:
        result["out"] = d
    return result


def _column(values):
    """A numpy array of a column of numbers (int64 when every one is an integer), the list of
    strings otherwise."""
    if values and all(isinstance(v, (int, float)) for v in values):
        if all(isinstance(v, int) for v in values):
            return np.array(values, dtype=np.int64)
        return np.array(values, dtype=float)
    if not values:
        return np.array([], dtype=float)
    return list(values)


def load_results(path, pandas=None):
    """Every CSV table under a run, experiment or crossplay directory: {name: table}, name the
    file's path relative to `path` without .csv ("trials", "evaluation", "zero_sum/seed1/
    metrics", ...), in sorted order. A table is {column: numpy array} (int64 or float64; '' and
    nan are nan), with string columns as lists; or a pandas DataFrame when pandas=True, or with
    pandas=None when pandas is importable. Raises advat.Error for a missing directory or a
    malformed file (file line N: ...)."""
    from .results import ResultsError, read_csv

    root = os.fspath(path)
    if not os.path.isdir(root):
        raise Error(f"{root}: not a directory")
    pd = None
    if pandas or pandas is None:
        try:
            import pandas as pd
        except ImportError:
            if pandas:
                raise
            pd = None
    tables = {}
    for d, dirs, files in os.walk(root):
        dirs.sort()
        for f in sorted(files):
            if not f.endswith(".csv"):
                continue
            full = os.path.join(d, f)
            name = os.path.relpath(full, root)[:-4].replace(os.sep, "/")
            try:
                raw = read_csv(full)
            except ResultsError as e:
                raise Error(str(e)) from None
            table = {c: _column(v) for c, v in raw.items()}
            tables[name] = pd.DataFrame(table) if pd is not None else table
    return dict(sorted(tables.items()))

