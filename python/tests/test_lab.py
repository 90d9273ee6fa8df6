"""The experiment layer from Python (advat.experiment, exploit, crossplay, nash, tune, psro,
population, combine, load_results) against the program: the same config through the API and
through `advat ...` gives the same tables, errors are the program's one-line messages, the C++
runs without the GIL and prints nothing on file descriptor 1 itself."""

import contextlib
import csv
import io
import os
import re
import signal
import subprocess
import sys
import threading
import time
import types

import numpy as np
import pytest

import advat
from conftest import GRID, ROOT

QUICK = ROOT / "configs" / "quick_2d.yaml"

# Two arms x 2 seeds of a 40-update training (tests/e2e/tiny_sweep.yaml, smaller still).
EXPERIMENT = f"""description: tiny experiment (test_lab)
seeds: 2
runs:
  zero_sum:
    config: {QUICK}
    overrides: [reward.name=zero_sum, validation.episodes=3, validation.every=20]
  PZR: {{config: {QUICK}, overrides: [validation.episodes=3, validation.every=20]}}
evaluate:
  episodes: 3
  settings:
    - {{map: Block, target: Nav, scenario: {GRID}}}
    - {{map: Block, target: PZR, scenario: {GRID}, target_from: PZR}}
statistics: {{bootstrap: 200, seed: 7}}
"""
TRIALS = ["zero_sum/seed1", "zero_sum/seed2", "PZR/seed1", "PZR/seed2"]
ARGS = dict(workers=1, budget=40)

# analysis_cli_test.cc's crossplay: scripted agents only.
CROSSPLAY = f"""episodes: 4
seed: 3
scenarios:
  - {{label: Block, scenario: {GRID}}}
trackers:
  - {{label: Oracle, policy: oracle}}
  - {{label: Random, policy: random}}
  - {{label: Ram, policy: rambler}}
targets:
  - {{label: Nav, policy: navigator}}
  - {{label: Ram, policy: rambler}}
"""


def cli(advat_bin, *args, check=True):
    r = subprocess.run([advat_bin, *map(str, args)], capture_output=True, text=True,
                       cwd=ROOT)
    if check:
        assert r.returncode == 0, r.stderr
    return r


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def wall_time(name):
    return name == "wall_seconds" or name.startswith("seconds_to_")


def deterministic_part(path):
    """The table without what may differ between two runs (sweep_test.cc): wall-time columns
    and the rows of wall-time metrics (arms.csv, paired.csv)."""
    rows = read_rows(path)
    header = rows[0]
    metric = header.index("metric") if "metric" in header else None
    keep = [i for i, h in enumerate(header) if not wall_time(h)]
    return [[r[i] for i in keep] for r in rows
            if metric is None or r is header or not wall_time(r[metric])]


def error_line(stderr):
    """The program's user error: its last line (plugin notices may come before it)."""
    lines = stderr.strip("\n").split("\n")
    assert lines[-1].startswith("advat: error: "), stderr
    return lines[-1][len("advat: error: "):]


@pytest.fixture(scope="module")
def experiments(tmp_path_factory):
    """One experiment through the API (in a thread, the main thread ticking meanwhile) and the
    same through the program."""
    advat_bin = os.environ.get("ADVAT_BIN") or str(ROOT / "build" / "advat")
    d = tmp_path_factory.mktemp("lab")
    config = d / "tiny.yaml"
    config.write_text(EXPERIMENT)
    api, prog = d / "api", d / "cli"
    result, ticks = {}, [0]

    def run():
        try:
            result["out"] = advat.experiment(config, api, jobs=2, plots=False, quiet=True, **ARGS)
        except BaseException as e:  # noqa: BLE001 - reported by the test
            result["error"] = e

    t = threading.Thread(target=run)
    t.start()
    while t.is_alive():
        time.sleep(0.01)
        ticks[0] += 1
    t.join()
    if "error" in result:
        raise result["error"]
    cli(advat_bin, "experiment", config, "--out", prog, "--jobs", 2, "--workers", 1,
        "--budget", 40)
    return types.SimpleNamespace(api=api, cli=prog, out=result["out"], ticks=ticks[0],
                                 config=config, dir=d)


def test_experiment_gives_the_programs_tables(experiments):
    assert experiments.out == str(experiments.api)
    for name in ["trials.csv", "arms.csv", "evaluation.csv", "table.csv", "summary.csv",
                 "eval.csv", "paired.csv"]:
        a = deterministic_part(experiments.api / name)
        assert len(a) > 1, name
        assert a == deterministic_part(experiments.cli / name), name
    # Byte for byte once the wall-time columns are gone, and every trial trained.
    trials = read_rows(experiments.api / "trials.csv")
    assert sorted(r[0] for r in trials[1:]) == sorted(TRIALS)
    assert all(r[trials[0].index("global_updates")] == "40" for r in trials[1:])
    for t in TRIALS:
        assert deterministic_part(experiments.api / t / "metrics.csv") == \
            deterministic_part(experiments.cli / t / "metrics.csv"), t
    assert (experiments.api / "evaluation.csv").read_bytes() == \
        (experiments.cli / "evaluation.csv").read_bytes()


def test_experiment_releases_the_gil(experiments):
    # The main thread slept in 10 ms steps while the experiment ran (seconds): with the GIL
    # held by C++ it could not have come back.
    assert experiments.ticks > 20


def test_experiment_resumes_prints_its_progress_and_draws(experiments, capfd):
    # Every trial is done: a second call trains nothing, rewrites the same tables, prints the
    # program's summary on sys.stdout and, with plots=True, draws what the program draws.
    before = deterministic_part(experiments.api / "trials.csv")
    png = experiments.api / "learning_curves.png"
    assert not png.exists()
    advat.experiment(experiments.config, experiments.api, jobs=2, **ARGS)
    out = capfd.readouterr().out
    assert "results: " + str(experiments.api / "table.csv") in out
    assert deterministic_part(experiments.api / "trials.csv") == before
    try:
        import matplotlib  # noqa: F401
        import nbformat  # noqa: F401
    except ImportError:
        assert "learning curves not drawn" in out
    else:
        assert png.stat().st_size > 1000
        assert (experiments.api / "experiment.ipynb").exists()
        assert (experiments.cli / "learning_curves.png").exists()
        # report.html written again once the plots are drawn, so that it shows them.
        assert '<img src="learning_curves.png"' in (experiments.api / "report.html").read_text()


def test_report(tmp_path):
    (tmp_path / "summary.csv").write_text("scenario,ar_mean\n<b>x</b>,1.5\n")
    page = advat.report(tmp_path)
    assert page == str(tmp_path / "report.html")
    text = (tmp_path / "report.html").read_text()
    assert "&lt;b&gt;x&lt;/b&gt;" in text and '<a href="summary.csv">' in text
    with pytest.raises(advat.Error, match="not a directory"):
        advat.report(tmp_path / "missing")


def test_time_limit(experiments, tmp_path):
    with pytest.raises(ValueError, match="time_limit"):
        advat.experiment(experiments.config, tmp_path / "t", time_limit=0, **ARGS)
    # Trainings far longer than the limit (2 s): stopped cleanly there, resumable, no tables.
    start = time.time()
    with pytest.raises(advat.TrainingStopped):
        advat.experiment(experiments.config, tmp_path / "t", jobs=2, workers=1, budget=100000,
                         time_limit=2 / 60, plots=False, quiet=True)
    assert time.time() - start < 30
    assert not (tmp_path / "t" / "trials.csv").exists()
    assert list((tmp_path / "t").glob("*/seed1/train.log"))


def test_load_results(experiments):
    r = advat.load_results(experiments.api, pandas=False)
    assert {"trials", "arms", "evaluation", "eval", "zero_sum/seed1/metrics"} <= set(r)
    trials = r["trials"]
    assert trials["trial"] == [row[0] for row in read_rows(experiments.api / "trials.csv")[1:]]
    assert trials["seed"].dtype == np.int64 and list(trials["seed"]) == [1, 2, 1, 2]
    assert trials["wall_seconds"].dtype == np.float64 and (trials["wall_seconds"] > 0).all()
    ev = read_rows(experiments.api / "evaluation.csv")
    col = ev[0].index("mean")
    np.testing.assert_array_equal(r["evaluation"]["mean"], [float(x[col]) for x in ev[1:]])


def test_load_results_as_dataframes_when_pandas_is_there(experiments, monkeypatch):
    made = []

    class DataFrame:
        def __init__(self, columns):
            made.append(self)
            self.columns = columns

    monkeypatch.setitem(sys.modules, "pandas", types.SimpleNamespace(DataFrame=DataFrame))
    r = advat.load_results(experiments.api)
    assert all(isinstance(t, DataFrame) for t in r.values()) and len(made) == len(r)
    assert list(r["trials"].columns["seed"]) == [1, 2, 1, 2]
    monkeypatch.setitem(sys.modules, "pandas", None)  # not importable: dicts
    assert isinstance(advat.load_results(experiments.api)["trials"], dict)
    with pytest.raises(ImportError):
        advat.load_results(experiments.api, pandas=True)


def test_load_results_errors(tmp_path):
    with pytest.raises(advat.Error, match="not a directory"):
        advat.load_results(tmp_path / "absent")
    (tmp_path / "bad.csv").write_text("a,b\n1,2\n3\n")
    with pytest.raises(advat.Error, match=r"bad\.csv line 3: expected 2 fields"):
        advat.load_results(tmp_path)


def test_bad_experiment_config_is_the_programs_error(tmp_path, advat_bin):
    bad = tmp_path / "bad.yaml"
    bad.write_text(EXPERIMENT.replace("seeds: 2", "seeds: 2\nseeds_: 3"))
    with pytest.raises(advat.Error) as e:
        advat.experiment(bad, tmp_path / "out", **ARGS)
    msg = str(e.value)
    assert msg.startswith(f"{bad}:3:1: unknown key 'seeds_'"), msg
    assert "\n" not in msg
    r = cli(advat_bin, "experiment", bad, "--out", tmp_path / "out_cli", check=False)
    assert r.returncode == 2
    assert error_line(r.stderr) == msg
    assert not (tmp_path / "out" / "trials.csv").exists()
    # A missing evaluate: block, too (lab/experiment.cc's own check).
    bad.write_text(EXPERIMENT.split("evaluate:")[0])
    with pytest.raises(advat.Error, match=str(bad)):
        advat.experiment(bad, tmp_path / "out", **ARGS)


def test_the_program_is_found(tmp_path, monkeypatch, advat_bin):
    assert advat.find_program(advat_bin) == os.path.abspath(advat_bin)
    with pytest.raises(advat.Error, match="program=.*not an executable"):
        advat.find_program(tmp_path / "none")
    monkeypatch.setenv("ADVAT_BIN", str(tmp_path / "none"))
    with pytest.raises(advat.Error, match="ADVAT_BIN=.*not an executable"):
        advat.experiment(ROOT / "tests" / "e2e" / "tiny_sweep.yaml", tmp_path / "x", **ARGS)
    assert not (tmp_path / "x").exists()
    # Without ADVAT_BIN: the program beside the package (the build tree's BUILD/advat).
    monkeypatch.delenv("ADVAT_BIN")
    beside = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(advat.__file__)))), "advat")
    if os.access(beside, os.X_OK):
        assert advat.find_program() == beside


@pytest.fixture(scope="module")
def crossplays(tmp_path_factory):
    advat_bin = os.environ.get("ADVAT_BIN") or str(ROOT / "build" / "advat")
    d = tmp_path_factory.mktemp("cp")
    config = d / "cp.yaml"
    config.write_text(CROSSPLAY)
    api = advat.crossplay(config, d / "api", jobs=2, quiet=True)
    cli(advat_bin, "crossplay", config, "--out", d / "cli")
    return types.SimpleNamespace(api=d / "api", cli=d / "cli", out=api, config=config, dir=d,
                                 bin=advat_bin)


def test_crossplay_gives_the_programs_tables(crossplays):
    assert crossplays.out == str(crossplays.api)
    for name in ["payoff.csv", "crossplay.csv"]:
        a = (crossplays.api / name).read_bytes()
        assert a.count(b"\n") > 1, name
        assert a == (crossplays.cli / name).read_bytes(), name
    assert len(read_rows(crossplays.api / "payoff.csv")) == 1 + 3 * 2


def test_crossplay_errors_are_the_programs(crossplays, tmp_path):
    # Other cells into a finished directory: refused, as by the program.
    with pytest.raises(advat.Error) as e:
        advat.crossplay(crossplays.config, crossplays.api, overrides=["episodes=5"], quiet=True)
    r = cli(crossplays.bin, "crossplay", crossplays.config, "episodes=5", "--out", crossplays.cli,
            check=False)
    assert r.returncode == 2
    assert error_line(r.stderr).replace(str(crossplays.cli), str(crossplays.api)) == str(e.value)
    assert str(e.value).startswith(f"{crossplays.api}: holds a crossplay of other cells")
    bad = tmp_path / "u.yaml"
    bad.write_text(CROSSPLAY.replace("{label: Ram, policy: rambler}\ntargets",
                                     "{label: Ram, polcy: rambler}\ntargets"))
    with pytest.raises(advat.Error) as e:
        advat.crossplay(bad, tmp_path / "u", quiet=True)
    assert str(e.value).startswith(f"{bad}:"), str(e.value)
    r = cli(crossplays.bin, "crossplay", bad, "--out", tmp_path / "u_cli", check=False)
    assert error_line(r.stderr) == str(e.value)


def floats(rows, column):
    i = rows[0].index(column)
    return [float(r[i]) for r in rows[1:]]


def test_nash_gives_the_programs_numbers(crossplays, tmp_path):
    cli(crossplays.bin, "nash", crossplays.api / "payoff.csv", "--out", tmp_path / "n")
    mix, value = read_rows(tmp_path / "n" / "nash.csv"), read_rows(tmp_path / "n" / "value.csv")
    r = advat.nash(crossplays.api)  # the directory: its payoff.csv
    assert r["certified"] and r["game"] == "zero-sum" and len(r["equilibria"]) == 1
    assert r["value"] == floats(value, "value")[0]
    assert r["gap"] == floats(value, "gap")[0]
    assert r["target_value"] == -r["value"]
    assert r["status"] == "optimal"
    n_tr = sum(row[0] == "tracker" for row in mix[1:])
    assert r["tracker"]["strategies"] == [row[1] for row in mix[1:n_tr + 1]]
    assert r["target"]["strategies"] == [row[1] for row in mix[n_tr + 1:]]
    probs = floats(mix, "probability")
    assert list(r["tracker"]["probabilities"]) == probs[:n_tr]
    assert list(r["target"]["probabilities"]) == probs[n_tr:]
    # The oracle dominates the scripted trackers (analysis_cli_test.cc).
    assert r["tracker"]["strategies"][0] == "Oracle"
    assert r["tracker"]["probabilities"][0] == pytest.approx(1.0, abs=1e-9)
    # out=: the program's files.
    kept = advat.nash(crossplays.api / "payoff.csv", out=tmp_path / "api")
    assert kept["out"] == str(tmp_path / "api")
    for name in ["nash.csv", "value.csv"]:
        assert (tmp_path / "api" / name).read_bytes() == (tmp_path / "n" / name).read_bytes()


def write_game(path, a, b=None):
    with open(path, "w") as f:
        f.write("tracker,target,ar_mean" + (",target_return_mean" if b else "") + "\n")
        for i, row in enumerate(a):
            for j, v in enumerate(row):
                f.write(f"T{i},G{j},{v}" + (f",{b[i][j]}" if b else "") + "\n")


def test_nash_known_games(tmp_path, advat_bin):
    # Rock-paper-scissors: uniform mixtures, value 0.
    rps = tmp_path / "rps.csv"
    write_game(rps, [[0, -1, 1], [1, 0, -1], [-1, 1, 0]])
    r = advat.nash(rps)
    np.testing.assert_allclose(r["tracker"]["probabilities"], [1 / 3] * 3, atol=1e-6)
    np.testing.assert_allclose(r["target"]["probabilities"], [1 / 3] * 3, atol=1e-6)
    assert r["value"] == pytest.approx(0, abs=1e-9) and r["certified"]
    # A coordination game, general-sum: the two pure equilibria and the mixed one, as the
    # program finds them.
    coord = tmp_path / "coord.csv"
    write_game(coord, [[2, 0], [0, 1]], [[2, 0], [0, 1]])
    g = advat.nash(coord, game="general-sum", seed=4)
    cli(advat_bin, "nash", coord, "--game", "general-sum", "--seed", 4, "--out", tmp_path / "g")
    values = read_rows(tmp_path / "g" / "value.csv")
    assert [e["value"] for e in g["equilibria"]] == floats(values, "value")
    assert [e["target_value"] for e in g["equilibria"]] == floats(values, "target_value")
    assert len(g["equilibria"]) == 3 and g["value"] == pytest.approx(2)
    assert list(g["tracker"]["probabilities"]) == pytest.approx([1, 0])


def test_nash_errors_are_the_programs(tmp_path, advat_bin):
    dup = tmp_path / "d.csv"
    dup.write_text("tracker,target,ar_mean\nA,X,1\nA,Y,2\nA,Y,2\n")
    with pytest.raises(advat.Error) as e:
        advat.nash(dup)
    assert str(e.value).startswith(str(dup)), str(e.value)
    r = cli(advat_bin, "nash", dup, "--out", tmp_path / "o", check=False)
    assert r.returncode == 2 and error_line(r.stderr) == str(e.value)
    with pytest.raises(advat.Error, match="cannot read"):
        advat.nash(tmp_path / "absent.csv")
    with pytest.raises(advat.Error, match="without payoff.csv"):
        advat.nash(tmp_path)
    with pytest.raises(advat.Error, match="neither"):
        advat.nash(dup, game="zero_sum")


def test_ctrl_c_stops_an_experiment_cleanly(experiments):
    # A longer training, interrupted: advat.TrainingStopped (an advat.Error), the trials left
    # resumable, and Python's own Ctrl-C handling back afterwards.
    out = experiments.dir / "stopped"
    caught = {}

    def run():
        try:
            advat.experiment(experiments.config, out, jobs=2, workers=1, budget=100000,
                             plots=False, quiet=True)
        except BaseException as e:  # noqa: BLE001
            caught["e"] = e

    t = threading.Thread(target=run)
    t.start()
    deadline = time.time() + 30
    while not list(out.glob("*/seed*/train.log")) and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)
    os.kill(os.getpid(), signal.SIGINT)
    t.join(60)
    assert not t.is_alive()
    assert isinstance(caught.get("e"), advat.TrainingStopped), caught
    assert isinstance(caught["e"], advat.Error)
    assert not (out / "trials.csv").exists()
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)


# analysis_cli_test.cc's exploit: a tiny tracker from `advat train`, frozen; best-response
# targets of tests/e2e/tiny_exploit.yaml, shortened to 20 updates.
EXPLOIT = ROOT / "tests" / "e2e" / "tiny_exploit.yaml"
EXPLOIT_ARGS = dict(jobs=2, workers=1, budget=20)


@pytest.fixture(scope="module")
def exploits(tmp_path_factory):
    advat_bin = os.environ.get("ADVAT_BIN") or str(ROOT / "build" / "advat")
    d = tmp_path_factory.mktemp("ex")
    cli(advat_bin, "train", "configs/ram_2d.yaml", "--budget", 20, "--workers", 1,
        "episode.max_steps=50", "validation.episodes=2", "validation.every=10", "--out",
        d / "tracker")
    frozen = f"trackers=[{{label: Tiny, checkpoint: {d / 'tracker' / 'best.ckpt'}}}]"
    api = advat.exploit(EXPLOIT, d / "api", overrides=[frozen], quiet=True, **EXPLOIT_ARGS)
    cli(advat_bin, "exploit", EXPLOIT, frozen, "--out", d / "cli", "--jobs", 2, "--workers", 1,
        "--budget", 20)
    return types.SimpleNamespace(api=d / "api", cli=d / "cli", out=api, frozen=frozen, dir=d,
                                 bin=advat_bin)


def test_exploit_gives_the_programs_tables(exploits):
    assert exploits.out == str(exploits.api)
    for name in ["exploit.csv", "best_responses.csv", "payoff.csv", "crossplay.csv"]:
        a = deterministic_part(exploits.api / name)
        assert len(a) > 1, name
        assert a == deterministic_part(exploits.cli / name), name
    assert len(read_rows(exploits.api / "payoff.csv")) == 1 + 4  # Tiny x {Nav, Ram, 2 BRs}
    for seed in ["seed1", "seed2"]:
        t = exploits.api / "train" / "Tiny" / seed
        assert (t / "done").exists(), seed
        m = deterministic_part(t / "metrics.csv")
        assert m == deterministic_part(exploits.cli / "train" / "Tiny" / seed / "metrics.csv")
        assert m[-1][m[0].index("global_updates")] == "20", seed


def test_exploit_resumes_and_prints_its_progress(exploits, capfd):
    before = (exploits.api / "exploit.csv").read_bytes()
    advat.exploit(EXPLOIT, exploits.api, overrides=[exploits.frozen], **EXPLOIT_ARGS)
    out = capfd.readouterr().out
    # Nothing retrained or replayed (analysis_cli_test.cc): the 4 cells were done before.
    assert "4 done before" in out and "running" not in out, out
    assert "results: " + str(exploits.api / "exploit.csv") in out
    assert (exploits.api / "exploit.csv").read_bytes() == before


def test_bad_exploit_config_is_the_programs_error(tmp_path, advat_bin):
    bad = tmp_path / "u.yaml"
    bad.write_text("seeds: 2\nepisods: 3\n")
    with pytest.raises(advat.Error) as e:
        advat.exploit(bad, tmp_path / "out", **EXPLOIT_ARGS)
    msg = str(e.value)
    assert msg.startswith(f"{bad}:2:"), msg
    assert "unknown key 'episods'" in msg and "\n" not in msg
    r = cli(advat_bin, "exploit", bad, "--out", tmp_path / "out_cli", check=False)
    assert r.returncode == 2
    assert error_line(r.stderr) == msg
    # An override naming nobody: the lab's own check, as the program words it.
    oracle = "trackers=[{label: O, policy: oracle}]"
    with pytest.raises(advat.Error) as e:
        advat.exploit(EXPLOIT, tmp_path / "out", overrides=[oracle, "exploited=[Nobody]"],
                      **EXPLOIT_ARGS)
    r = cli(advat_bin, "exploit", EXPLOIT, oracle, "exploited=[Nobody]", "--out",
            tmp_path / "out_cli", check=False)
    assert r.returncode == 2 and error_line(r.stderr) == str(e.value)
    assert "'Nobody' is not one of the trackers" in str(e.value)
    assert not (tmp_path / "out").exists() and not (tmp_path / "out_cli").exists()
    with pytest.raises(ValueError, match="jobs"):
        advat.exploit(EXPLOIT, tmp_path / "out", jobs=0)


def _top_level_block(text, key):
    """The lines of a top-level YAML block (`key:` and what is indented under it)."""
    m = re.search(rf"^{key}:\n((?:[ -].*\n?)*)", text, re.M)
    assert m, text
    return m.group(1)


def test_experiment_training_overrides_reach_every_trial(tmp_path, advat_bin):
    config = tmp_path / "one.yaml"
    config.write_text(EXPERIMENT.replace("seeds: 2", "seeds: 1")
                      .replace("episodes: 3\n  settings", "episodes: 1\n  settings"))
    overrides = ["validation.episodes=2", "validation.every=2", "test.episodes=1",
                 "episode.max_steps=20"]
    out = advat.experiment(config, tmp_path / "out", workers=1, budget=4, overrides=overrides,
                           plots=False, quiet=True)
    for trial in ["zero_sum/seed1", "PZR/seed1"]:
        text = (tmp_path / "out" / trial / "resolved.yaml").read_text()
        validation = _top_level_block(text, "validation")
        # After the run's own overrides (validation.episodes=3, validation.every=20).
        assert re.search(r"^  episodes: 2$", validation, re.M), validation
        assert re.search(r"^  every: 2$", validation, re.M), validation
        assert re.search(r"^  episodes: 1$", _top_level_block(text, "test"), re.M)
        assert re.search(r"^    max_steps: 20$", _top_level_block(text, "scenario"), re.M)
    zero_sum = (tmp_path / "out" / "zero_sum/seed1/resolved.yaml").read_text()
    assert re.search(r"^    name: zero_sum$", _top_level_block(zero_sum, "scenario"), re.M)
    assert out == str(tmp_path / "out")
    # A key no run takes: the program's one-line error, nothing trained.
    with pytest.raises(advat.Error) as e:
        advat.experiment(config, tmp_path / "bad", overrides=["learner.bogus=1"], **ARGS)
    msg = str(e.value)
    assert msg.startswith("command line 'learner.bogus=1': no run accepts it"), msg
    assert "\n" not in msg
    r = cli(advat_bin, "experiment", config, "learner.bogus=1", "--out", tmp_path / "bad_cli",
            check=False)
    assert r.returncode == 2 and error_line(r.stderr) == msg
    assert not (tmp_path / "bad" / "zero_sum").exists()


def test_nothing_reaches_file_descriptor_1_unless_asked(experiments, capfd):
    # The evaluation's "evaluated i/n" lines go through the caller's stream like the rest:
    # quiet, nothing reaches fd 1; else they reach sys.stdout, and still not fd 1 itself.
    capfd.readouterr()
    advat.experiment(experiments.config, experiments.api, jobs=2, plots=False, quiet=True,
                     **ARGS)
    assert capfd.readouterr().out == ""
    mine = io.StringIO()
    with contextlib.redirect_stdout(mine):
        advat.experiment(experiments.config, experiments.api, jobs=2, plots=False, **ARGS)
    assert capfd.readouterr().out == ""
    assert "evaluated 1/8: " in mine.getvalue(), mine.getvalue()
    assert "results: " + str(experiments.api / "table.csv") in mine.getvalue()


# tests/e2e/tiny_tune.yaml, smaller: 2 points of 20 updates.
TUNE_ARGS = dict(workers=1, budget=20,
                 overrides=["points=2", "run.overrides=[validation.episodes=2, validation.every=10]"])


def test_tune_gives_the_programs_table(tmp_path, advat_bin, capfd):
    config = ROOT / "tests" / "e2e" / "tiny_tune.yaml"
    out = advat.tune(config, tmp_path / "api", quiet=True, **TUNE_ARGS)
    assert out == str(tmp_path / "api")
    assert capfd.readouterr().out == ""
    cli(advat_bin, "tune", config, *TUNE_ARGS["overrides"], "--out", tmp_path / "cli",
        "--workers", 1, "--budget", 20)
    a = deterministic_part(tmp_path / "api" / "trials.csv")
    assert len(a) == 1 + 2
    seconds = a[0].index("seconds") if "seconds" in a[0] else None
    b = deterministic_part(tmp_path / "cli" / "trials.csv")
    if seconds is not None:
        a = [r[:seconds] + r[seconds + 1:] for r in a]
        b = [r[:seconds] + r[seconds + 1:] for r in b]
    assert a == b
    # Resumed: every point read back, the same table; its progress on sys.stdout.
    advat.tune(config, tmp_path / "api", **TUNE_ARGS)
    assert "NLopt ended" in capfd.readouterr().out
    bad = tmp_path / "t.yaml"
    bad.write_text(config.read_text().replace("points: 3", "point: 3"))
    with pytest.raises(advat.Error) as e:
        advat.tune(bad, tmp_path / "bad")
    r = cli(advat_bin, "tune", bad, "--out", tmp_path / "bad_cli", check=False)
    assert r.returncode == 2 and error_line(r.stderr) == str(e.value)
    assert "unknown key 'point' in tune config (did you mean 'points'?)" in str(e.value)
    with pytest.raises(ValueError, match="jobs"):
        advat.tune(config, tmp_path / "x", jobs=0)


# tests/e2e/psro_test.cc's run, smaller: 2 iterations of 20-update best responses, 3
# episodes of 100 steps a cell.
PSRO = ROOT / "configs" / "psro_2d.yaml"
PSRO_OVERRIDES = [
    "episodes=3", "validation.episodes=2", "validation.every=10",
    "best_response.overrides=[episode.max_steps=100]",
    "scenarios=[{label: Block, scenario: ../scenarios/grid_block_nav.yaml, overrides: "
    "[episode.max_steps=100]}]"]


def test_psro_gives_the_programs_tables_and_its_plot(tmp_path, advat_bin, capfd):
    out = advat.psro(PSRO, tmp_path / "api", iterations=2, workers=1, budget=20,
                     overrides=PSRO_OVERRIDES, quiet=True)
    assert out == str(tmp_path / "api")
    assert capfd.readouterr().out == ""
    cli(advat_bin, "psro", PSRO, *PSRO_OVERRIDES, "--iterations", 2, "--workers", 1,
        "--budget", 20, "--out", tmp_path / "cli")
    a = deterministic_part(tmp_path / "api" / "psro.csv")
    assert len(a) == 1 + 2 and a[0][0] == "iteration"
    assert a == deterministic_part(tmp_path / "cli" / "psro.csv")
    assert (read_rows(tmp_path / "api" / "meta_strategies.csv")
            == read_rows(tmp_path / "cli" / "meta_strategies.csv"))
    # Both drew psro.png through the exporter, once the tables were written.
    for d in ("api", "cli"):
        assert (tmp_path / d / "psro.png").stat().st_size > 10000, d
        assert (tmp_path / d / "psro.ipynb").exists(), d
    # Resumed: nothing trained again, the same table; its progress on sys.stdout.
    advat.psro(PSRO, tmp_path / "api", iterations=2, workers=1, budget=20,
               overrides=PSRO_OVERRIDES, plots=False)
    printed = capfd.readouterr().out
    assert "psro iteration 2/2" in printed and "results: " in printed
    assert a == deterministic_part(tmp_path / "api" / "psro.csv")
    # A bad key is the program's one-line error; a bad count is Python's.
    bad = tmp_path / "p.yaml"
    bad.write_text(PSRO.read_text().replace("meta_solver:", "meta_solvr:"))
    with pytest.raises(advat.Error) as e:
        advat.psro(bad, tmp_path / "bad")
    r = cli(advat_bin, "psro", bad, "--out", tmp_path / "bad_cli", check=False)
    assert r.returncode == 2 and error_line(r.stderr) == str(e.value)
    assert "p.yaml:" in str(e.value) and "did you mean 'meta_solver'" in str(e.value)
    with pytest.raises(ValueError, match="iterations"):
        advat.psro(PSRO, tmp_path / "x", iterations=0)


def test_population_gives_the_programs_tables(tmp_path, advat_bin, capfd):
    run = tmp_path / "run"
    cli(advat_bin, "train", "configs/quick_2d.yaml", "--budget", 6, "--workers", 1,
        "learner.snapshot_every=2", "validation.episodes=1", "validation.every=3",
        "episode.max_steps=30", "--out", run)
    out = advat.population(run, tmp_path / "api", episodes=2, jobs=2, plots=False, quiet=True)
    assert out == str(tmp_path / "api")
    assert capfd.readouterr().out == ""
    cli(advat_bin, "population", run, "--episodes", 2, "--out", tmp_path / "cli")
    for name in ["payoff.csv", "crossplay.csv", "nash_over_time.csv", "cycling.csv"]:
        a = (tmp_path / "api" / name).read_bytes()
        assert a.count(b"\n") > 1, name
        assert a == (tmp_path / "cli" / name).read_bytes(), name
    # The default output directory, and the program's errors.
    assert advat.population(run, episodes=2, plots=False, quiet=True) == str(run / "population")
    with pytest.raises(advat.Error) as e:
        advat.population(tmp_path / "nothing", quiet=True)
    r = cli(advat_bin, "population", tmp_path / "nothing", check=False)
    assert r.returncode == 2 and error_line(r.stderr) == str(e.value)
    with pytest.raises(ValueError, match="episodes"):
        advat.population(run, episodes=1)


def test_combine_gives_the_programs_tables(experiments, tmp_path, advat_bin, capfd):
    # The tiny experiment's seeds as two parts of their own, combined by the API and by the
    # program: the tables of the run with both seeds.
    parts = []
    for seed in (1, 2):
        parts.append(advat.experiment(experiments.config, tmp_path / f"seed{seed}", jobs=2,
                                      overrides=[f"seeds=[{seed}]"], plots=False, quiet=True,
                                      **ARGS))
    capfd.readouterr()
    out = advat.combine(tmp_path / "api", parts, plots=False, quiet=True)
    assert out == str(tmp_path / "api")
    assert capfd.readouterr().out == ""
    r = cli(advat_bin, "combine", tmp_path / "cli", *parts)
    assert str(tmp_path / "cli" / "arms.csv") in r.stdout
    for name in ["trials.csv", "arms.csv", "paired.csv", "curves.csv", "evaluation.csv",
                 "evaluation_paired.csv", "table.csv", "summary.csv", "eval.csv"]:
        whole = deterministic_part(experiments.cli / name)
        # Arms with seeds are compared over seeds: evaluation_paired.csv has its header only.
        assert len(whole) > 1 or name == "evaluation_paired.csv", name
        assert deterministic_part(tmp_path / "api" / name) == whole, name
        assert deterministic_part(tmp_path / "cli" / name) == whole, name
    with pytest.raises(advat.Error) as e:
        advat.combine(tmp_path / "twice", [parts[0], parts[0]], quiet=True)
    r = cli(advat_bin, "combine", tmp_path / "twice_cli", parts[0], parts[0], check=False)
    assert r.returncode == 2 and error_line(r.stderr) == str(e.value)
    assert str(e.value).startswith("arm zero_sum has seed 1 in both"), str(e.value)
