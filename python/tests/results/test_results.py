"""Tests of advat.results and its exporter on small hand-written run directories, with the
source tree's pure-Python package alone (no compiled extension: plots must not need it).

Run: /usr/bin/python3 -m unittest discover -v -s python/tests/results   (or ctest -R results)
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE_DIR = os.path.normpath(os.path.join(HERE, "..", ".."))  # python/: holds advat/
ROOT = os.path.dirname(PACKAGE_DIR)
sys.path.insert(0, PACKAGE_DIR)

import matplotlib.image  # noqa: E402
import nbformat  # noqa: E402
import numpy as np  # noqa: E402

import advat.results as ar  # noqa: E402
from advat.results import export  # noqa: E402
from advat.results import population as pr  # noqa: E402
from advat.results import psro as psr  # noqa: E402
from advat.results import sweep as sr  # noqa: E402

PYTHON = "/usr/bin/python3"
EXPORT = ["-m", "advat.results.export"]
# What the exporter and the notebooks see: the package, nothing of this test's sys.path.
PACKAGE_ENV = dict(os.environ, PYTHONPATH=PACKAGE_DIR, MPLBACKEND="Agg")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

METRICS_HEADER = ("global_updates,env_steps,wall_seconds,train_tracker_return,"
                  "train_target_return,train_episodes,val_ar_mean,val_ar_std,val_el_mean,"
                  "val_el_std,val_success_rate,target_trp_loss,best")
# Three validations; the second is the best. No TRP loss: the target does not learn.
METRICS_NO_TRP = METRICS_HEADER + """
200,3300,3.1,-15.9,-1.8,91,-1.5,14.4,28.3,20.5,0,,1
400,6657,6.7,-10.2,-2.8,60,40.25,12.9,90.5,20.2,0.1,,1
600,9909,9.8,20.5,-20.6,66,12.0,1.8,40.0,3.0,0,nan,0
"""
METRICS_TRP = METRICS_HEADER + """
200,3300,3.1,-15.9,-1.8,91,-1.5,14.4,28.3,20.5,0,0.47,1
400,6657,6.7,-16.7,-1.8,60,-2.8,12.9,28.4,20.2,0,0.29,0
"""
# As advat writes it now: per-learner entropy and value loss; the target is scripted, and
# the first row came from an older advat (resumed run), so its new columns are nan.
METRICS_DIAG = (METRICS_HEADER.replace(",best", "") + ",tracker_entropy,tracker_value_loss,"
                "target_entropy,target_value_loss,best" + """
200,3300,3.1,-15.9,-1.8,91,-1.5,14.4,28.3,20.5,0,nan,nan,nan,nan,nan,1
400,6657,6.7,-16.7,-1.8,60,-2.8,12.9,28.4,20.2,0,nan,1.9,0.6,nan,nan,0
600,9909,9.8,20.5,-20.6,66,12.0,1.8,40.0,3.0,0,nan,1.7,0.4,nan,nan,1
""")
SUMMARY = """\
scenario,world,map_kind,tracker,target,episodes,ar_mean,ar_std,el_mean,el_std,success_rate
grid_block_nav,gridworld,block,oracle,navigator,2,272.5,67.5,500,0,1
grid_maze_ram,gridworld,maze,oracle,rambler,2,-3.25,11.5,16.5,4.5,0
grid_block_nav,gridworld,block,random,navigator,2,-9.5,0.5,12,2,0
"""
EVAL = """scenario,world,map_kind,tracker,target,seed,episode,ar,el,terminated,truncated,success
grid_block_nav,gridworld,block,oracle,navigator,1,0,340,500,0,1,1
grid_block_nav,gridworld,block,oracle,navigator,1,1,205,500,0,1,1
grid_maze_ram,gridworld,maze,oracle,rambler,1,0,8.25,21,1,0,0
grid_maze_ram,gridworld,maze,oracle,rambler,1,1,-14.75,12,1,0,0
grid_block_nav,gridworld,block,random,navigator,1,0,-9,14,1,0,0
grid_block_nav,gridworld,block,random,navigator,1,1,-10,10,1,0,0
"""
STEPS_HEADER = ("t,tracker_x,tracker_y,target_x,target_y,tracker_action,target_action,rho,theta,"
                "in_view,r_tracker,r_target,lost_steps,terminated,truncated")
STEPS = STEPS_HEADER + """
0,5,5,5,4,0,0,1,-90,1,0.6666666666666667,-0.6666666666666667,0,0,0
1,5,4,6,4,0,3,1,0,1,0.6666666666666667,-0.6666666666666667,0,0,0
2,5,4,7,4,2,3,2,0,1,0.3333333333333333,-0.3333333333333333,0,0,0
3,4,4,8,4,2,3,4,0,1,-0.3333333333333333,0.3333333333333333,0,0,0
4,3,4,9,3,2,0,6.08,-9.46,0,-1,-1,1,1,0
"""
RESOLVED_TRACE = """# Fully resolved scenario (from scenarios/x.yaml); every parameter, defaults.
world:
  name: gridworld
  map: block
  size: 10
reward:
  name: pzr
  rho_max: 6
tracker:
  policy: oracle
  label: ""
episode:
  max_steps: 500
plugins: []
"""
RESOLVED_TRAIN = """scenario:
  world:
    name: gridworld
    size: 80
  episode:
    max_steps: 500
  plugins:
    - a.so
    - b.so
learner:
  name: a3c
  workers: 2
validation:
  episodes: 10
"""
COMMAND = """config: configs/advat_2d.yaml
overrides:
  - validation.every=200
"""


def write(dir_, name, text):
    path = os.path.join(dir_, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def make_train(dir_, metrics=METRICS_NO_TRP, test=True):
    write(dir_, "metrics.csv", metrics)
    write(dir_, "command.yaml", COMMAND)
    write(dir_, "resolved.yaml", RESOLVED_TRAIN)
    if test:
        write(dir_, "test/summary.csv", SUMMARY)
        write(dir_, "test/eval.csv", EVAL)
    return dir_


def make_eval(dir_, summary=True):
    write(dir_, "eval.csv", EVAL)
    if summary:
        write(dir_, "summary.csv", SUMMARY)
    write(dir_, "resolved-grid_block_nav.yaml", RESOLVED_TRACE)
    return dir_


def make_trace(dir_):
    write(dir_, "steps.csv", STEPS)
    write(dir_, "resolved.yaml", RESOLVED_TRACE)
    return dir_


# An experiment with seeds (`advat experiment`): arms A and B, two seeds each.
TRIALS = """\
trial,arm,run,seed,validations,global_updates,env_steps,wall_seconds,best_val_ar,best_val_el,final_val_ar,final_val_el,auc_val_ar,steps_to_250,seconds_to_250,ar[Block/Nav],el[Block/Nav]
A/seed1,A,A,1,2,400,6600,6.7,40,90,40,90,19.25,nan,nan,30,80
A/seed2,A,A,2,2,400,6400,6.1,50,95,50,95,24,nan,nan,36,85
B/seed1,B,B,1,2,400,6500,6.5,10,30,10,30,4.25,nan,nan,-5,20
B/seed2,B,B,2,2,400,6300,6.2,12,33,12,33,5,nan,nan,-3,22
"""
ARMS = "arm,metric,n,mean,ci_lo,ci_hi,level,bootstrap_samples,bootstrap_seed\n" + "".join(
    f"{a},{m},2,{v},{lo},{hi},0.95,1000,7\n" for a, m, v, lo, hi in [
        ("A", "auc_val_ar", 21.6, 19.25, 24), ("A", "best_val_ar", 45, 40, 50),
        ("A", "final_val_ar", 45, 40, 50), ("A", "ar[Block/Nav]", 33, 30, 36),
        ("B", "auc_val_ar", 4.6, 4.25, 5), ("B", "best_val_ar", 11, 10, 12),
        ("B", "final_val_ar", 11, 10, 12), ("B", "ar[Block/Nav]", -4, -5, -3),
        ("A", "el[Block/Nav]", 82.5, 80, 85), ("B", "el[Block/Nav]", 21, 20, 22)])
PAIRED = """\
arm_a,arm_b,metric,n,mean_diff,ci_lo,ci_hi,resolved,level,bootstrap_samples,bootstrap_seed
A,B,auc_val_ar,2,17,15,19,1,0.95,1000,7
A,B,best_val_ar,2,34,30,38,1,0.95,1000,7
A,B,final_val_ar,2,34,-30,38,0,0.95,1000,7
A,B,ar[Block/Nav],2,37,35,39,1,0.95,1000,7
"""

EVALUATION_HEADER = ("map,target,arm,metric,n,mean,ci_lo,ci_hi,over,level,bootstrap_samples,"
                     "bootstrap_seed\n")
EVALUATION = EVALUATION_HEADER + "".join(
    f"Block,Nav,{a},{m},2,{v},{lo},{hi},seeds,0.95,1000,7\n" for a, m, v, lo, hi in [
        ("A", "ar", 33, 30, 36), ("A", "el", 82.5, 80, 85),
        ("B", "ar", -4, -5, -3), ("B", "el", 21, 20, 22)])


# The learning-curve bands as advat experiment writes them; the intervals are not ones a
# resampling of the fixture's two seeds could give (11.75, 13.25), so a plot that draws them
# read them. B's rows are out of order.
CURVES = """\
arm,global_updates,env_steps,n,val_ar_mean,ci_lo,ci_hi,level,bootstrap_samples,bootstrap_seed
A,200,3305,2,14,13.5,14.5,0.9,2000,11
A,400,6550,2,40.5,40,41,0.9,2000,11
B,400,6350,2,12.5,11.75,13.25,0.9,2000,11
B,200,3325,2,1,0.5,1.5,0.9,2000,11
"""


def make_experiment(dir_):
    write(dir_, "trials.csv", TRIALS)
    write(dir_, "curves.csv", CURVES)
    write(dir_, "arms.csv", ARMS)
    write(dir_, "evaluation.csv", EVALUATION)
    write(dir_, "paired.csv", PAIRED)
    write(dir_, "summary.csv", SUMMARY)
    for i, trial in enumerate(["A/seed1", "A/seed2", "B/seed1", "B/seed2"]):
        lift = 30 if trial.startswith("A") else 0
        write(dir_, f"{trial}/metrics.csv", METRICS_HEADER + f"""
200,{3300 + 10 * i},3.1,-15.9,-1.8,91,{-1.5 + lift / 2 + i},14.4,28.3,20.5,0,,1
400,{6600 - 100 * i},6.7,-10.2,-2.8,60,{10 + lift + i},12.9,90.5,20.2,0.1,,1
""")
    return dir_


# An experiment without seeds: arms A and B, one trial each, intervals over episodes.
def make_single_trial_experiment(dir_):
    lines = TRIALS.splitlines()
    write(dir_, "trials.csv", "\n".join([lines[0], lines[1].replace("A/seed1,A,A,1", "A,A,A,1"),
                                         lines[3].replace("B/seed1,B,B,1", "B,B,B,1")]) + "\n")
    write(dir_, "arms.csv", "arm,metric,n,mean,ci_lo,ci_hi,level,bootstrap_samples,"
          "bootstrap_seed\n" + "".join(f"{a},{m},1,{v},nan,nan,0.95,1000,7\n" for a, m, v in [
              ("A", "ar[Block/Nav]", 20), ("A", "el[Block/Nav]", 300),
              ("B", "ar[Block/Nav]", -5), ("B", "el[Block/Nav]", 20)]))
    write(dir_, "evaluation.csv", EVALUATION_HEADER + "".join(
        f"Block,Nav,{a},{m},100,{v},{lo},{hi},episodes,0.95,1000,7\n" for a, m, v, lo, hi in [
            ("A", "ar", 20, 12, 27), ("A", "el", 300, 250, 350),
            ("B", "ar", -5, -5, -5), ("B", "el", 20, 20, 20)]))
    for trial in ("A", "B"):
        write(dir_, f"{trial}/metrics.csv", METRICS_HEADER + "\n200,3300,3.1,-15.9,-1.8,91,1,"
              "14.4,28.3,20.5,0,,1\n")
    return dir_


class TempDirCase(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="advat_nb_test_")
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def sub(self, name):
        path = os.path.join(self.tmp, name)
        os.makedirs(path, exist_ok=True)
        return path


class PackageTest(unittest.TestCase):
    def test_results_import_without_the_compiled_extension(self):
        code = ("import sys, advat.results\n"
                "assert 'advat._advat' not in sys.modules, 'loaded the extension'\n"
                "import advat\n"
                "try:\n"
                "    advat.parallel_env\n"
                "    advat.Error\n"
                "except ImportError:\n"
                "    print('no extension here')\n")
        p = subprocess.run([PYTHON, "-c", code], capture_output=True, text=True, env=PACKAGE_ENV)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout, "no extension here\n")  # the source tree has no _advat


class ReadTest(TempDirCase):
    def test_numbers_converted_and_missing_values_are_nan(self):
        m = ar.read_known(write(self.tmp, "metrics.csv", METRICS_NO_TRP))
        self.assertEqual(m["global_updates"], [200, 400, 600])
        self.assertIsInstance(m["env_steps"][0], int)
        self.assertEqual(m["val_ar_mean"][1], 40.25)
        self.assertEqual(len(m["target_trp_loss"]), 3)
        # '' and 'nan' both read as float nan
        self.assertTrue(all(isinstance(v, float) and math.isnan(v) for v in m["target_trp_loss"]))
        self.assertEqual(m["best"], [1, 1, 0])

    def test_text_columns_stay_text_and_quoted_fields_are_parsed(self):
        text = EVAL.replace("grid_maze_ram,", '"maze, ram",', 1)
        e = ar.read_known(write(self.tmp, "eval.csv", text))
        self.assertEqual(e["scenario"][2], "maze, ram")
        self.assertEqual(e["tracker"][:2], ["oracle", "oracle"])
        self.assertEqual(e["ar"][2], 8.25)
        self.assertEqual(ar.n_rows(e), 6)

    def test_header_only_file_gives_empty_columns(self):
        m = ar.read_known(write(self.tmp, "metrics.csv", METRICS_HEADER + "\n"))
        self.assertEqual(ar.n_rows(m), 0)
        self.assertEqual(m["val_ar_mean"], [])

    def test_kinds_are_detected_from_the_files_present(self):
        self.assertEqual(ar.detect_kind(make_train(self.sub("t"))), "train")
        self.assertEqual(ar.detect_kind(make_eval(self.sub("e"))), "eval")
        self.assertEqual(ar.detect_kind(make_eval(self.sub("e2"), summary=False)), "eval")
        self.assertEqual(ar.detect_kind(make_trace(self.sub("s"))), "trace")
        # a train run's test/ folder is an eval directory of its own
        self.assertEqual(ar.detect_kind(os.path.join(self.tmp, "t", "test")), "eval")

    def test_train_run_loads_metrics_test_results_and_configs(self):
        run = ar.load_run(make_train(self.sub("run1")))
        self.assertEqual(run.kind, "train")
        self.assertEqual(set(run.tables), {"metrics", "test_eval", "test_summary"})
        self.assertEqual(list(run.configs), ["command.yaml", "resolved.yaml"])
        self.assertEqual(run.config_value("world.name"), "gridworld")  # under scenario:
        self.assertEqual(run.config_value("learner.workers"), 2)
        self.assertEqual(ar.Run(os.path.join(self.tmp, "run1", "test"), "eval", {}, {}).name,
                         "run1/test")

    def test_summary_recomputed_from_eval_when_summary_csv_is_missing(self):
        run = ar.load_run(make_eval(self.sub("e"), summary=False))
        s = {(r["scenario"], r["tracker"]): r for r in ar.rows(run.tables["summary"])}
        r = s[("grid_maze_ram", "oracle")]
        self.assertEqual(r["episodes"], 2)
        self.assertAlmostEqual(r["ar_mean"], -3.25)
        self.assertAlmostEqual(r["ar_std"], 11.5)  # population std, as advat's RunningStat
        self.assertAlmostEqual(r["el_mean"], 16.5)
        self.assertAlmostEqual(r["el_std"], 4.5)
        self.assertEqual(s[("grid_block_nav", "oracle")]["success_rate"], 1.0)

    def test_yaml_value_reads_nested_scalars_only(self):
        self.assertEqual(ar.yaml_value(RESOLVED_TRACE, "reward.rho_max"), 6)
        self.assertEqual(ar.yaml_value(RESOLVED_TRACE, "world.map"), "block")
        self.assertEqual(ar.yaml_value(RESOLVED_TRACE, "tracker.label"), "")
        self.assertIsNone(ar.yaml_value(RESOLVED_TRACE, "rho_max"))  # not at the top level
        self.assertIsNone(ar.yaml_value(RESOLVED_TRAIN, "scenario.plugins"))
        self.assertEqual(ar.yaml_value(RESOLVED_TRAIN, "learner.name"), "a3c")

    def test_rerun_command_of_an_eval_run(self):
        d = make_eval(self.sub("e"))
        cmd = ar.rerun_command(ar.load_run(d))
        self.assertIn("--episodes 2 --seed 1", cmd)
        self.assertIn(os.path.join(d, "resolved-grid_block_nav.yaml"), cmd)


class ErrorTest(TempDirCase):
    def assert_error(self, run_dir, *fragments):
        with self.assertRaises(ar.ResultsError) as cm:
            ar.load_run(run_dir)
        msg = str(cm.exception)
        self.assertNotIn("\n", msg)
        for f in fragments:
            self.assertIn(f, msg)
        # the CLI: one line on stderr, exit status 2 (a user error, as the program's),
        # nothing written to stdout
        p = subprocess.run([PYTHON, *EXPORT, run_dir], capture_output=True, text=True,
                           env=PACKAGE_ENV)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertEqual(p.stdout, "")
        self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
        self.assertTrue(p.stderr.startswith("advat.results.export: error: "), p.stderr)
        for f in fragments:
            self.assertIn(f, p.stderr)
        return msg

    def test_missing_directory(self):
        self.assert_error(os.path.join(self.tmp, "nope"), "nope", "does not exist")

    def test_a_file_is_not_a_run_directory(self):
        self.assert_error(write(self.tmp, "file.txt", "x"), "is not a directory")

    def test_unknown_kind_of_directory(self):
        d = self.sub("other")
        write(d, "notes.txt", "hello")
        self.assert_error(d, "not an advat run directory", "metrics.csv", "steps.csv",
                          "notes.txt")

    def test_wrong_number_of_fields_names_file_and_line(self):
        d = self.sub("t")
        bad = METRICS_NO_TRP.replace("400,6657,6.7,", "400,6657,", 1)
        write(d, "metrics.csv", bad)
        self.assert_error(d, os.path.join(d, "metrics.csv"), "line 3", "expected 13 fields, "
                          "got 12")

    def test_text_in_a_number_column_names_file_line_and_column(self):
        d = self.sub("e")
        write(d, "eval.csv", EVAL.replace(",8.25,", ",abc,"))
        self.assert_error(d, os.path.join(d, "eval.csv"), "line 4", "'ar'", "'abc'")

    def test_missing_column(self):
        d = self.sub("s")
        write(d, "steps.csv", STEPS.replace(",rho,", ",distance,"))
        self.assert_error(d, "steps.csv line 1", "missing column(s) rho")

    def test_empty_file(self):
        d = self.sub("s")
        write(d, "steps.csv", "")
        self.assert_error(d, "steps.csv line 1", "empty file")

    def test_malformed_csv_in_a_train_runs_test_folder(self):
        d = make_train(self.sub("t"))
        write(d, "test/summary.csv", SUMMARY + "grid_x,gridworld,block\n")
        self.assert_error(d, os.path.join(d, "test", "summary.csv"), "line 5")

    def test_plot_of_a_run_without_rows_says_so(self):
        d = self.sub("t")
        write(d, "metrics.csv", METRICS_HEADER + "\n")
        with self.assertRaises(ar.ResultsError) as cm:
            ar.plot_learning_curve(ar.load_run(d))
        self.assertIn("no data rows", str(cm.exception))

    def test_unwritable_output(self):
        d = make_trace(self.sub("s"))
        p = subprocess.run([PYTHON, *EXPORT, d, "--png", os.path.join(self.tmp, "no", "x.png")],
                           capture_output=True, text=True, env=PACKAGE_ENV)
        self.assertEqual(p.returncode, 2)  # a user error: the --png given
        self.assertIn("cannot write", p.stderr)
        self.assertEqual(p.stderr.count("\n"), 1, p.stderr)


class PlotTest(TempDirCase):
    def assert_png(self, fig, name):
        path = ar.save(fig, os.path.join(self.tmp, name))
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE)
        img = matplotlib.image.imread(path)
        self.assertGreater(img.shape[0], 300)
        self.assertGreater(img.shape[1], 300)
        colours = np.unique(img.reshape(-1, img.shape[-1]), axis=0)
        self.assertGreater(len(colours), 1, "a blank image")
        return img

    def legend_texts(self, ax):
        leg = ax.get_legend()
        return [t.get_text() for t in leg.get_texts()] if leg else []

    def test_learning_curve_without_trp_has_three_panels_and_marks_the_last_best(self):
        run = ar.load_run(make_train(self.sub("t")))
        fig = ar.plot_learning_curve(run)
        axes = [a for a in fig.axes if a.get_ylabel() and not a.get_ylabel().startswith("succ")]
        self.assertEqual(len(axes), 3)
        self.assertEqual(axes[-1].get_xlabel(), "env steps")
        texts = self.legend_texts(axes[0])
        self.assertIn("best (tested): AR 40.2 at 6,657 steps", texts)  # row 2, the last best
        self.assertIn("earlier best", texts)
        self.assert_png(fig, "lc.png")

    def test_learning_curve_with_trp_has_a_fourth_panel(self):
        run = ar.load_run(make_train(self.sub("t"), METRICS_TRP, test=False))
        fig = ar.plot_learning_curve(run)
        self.assertTrue(any("TRP" in a.get_ylabel() for a in fig.axes))
        self.assert_png(fig, "lc_trp.png")

    def test_learning_curve_with_entropy_columns_has_a_learner_panel(self):
        run = ar.load_run(make_train(self.sub("t"), METRICS_DIAG, test=False))
        fig = ar.plot_learning_curve(run)
        panel = [a for a in fig.axes if "entropy" in a.get_ylabel()]
        self.assertEqual(len(panel), 1)
        lines = {l.get_label(): l for l in panel[0].get_lines()}
        self.assertEqual(list(lines["tracker entropy"].get_ydata()), [1.9, 1.7])
        self.assertNotIn("target entropy", lines, "a scripted target has no entropy")
        self.assertEqual(panel[0].get_xlabel(), "env steps")
        self.assert_png(fig, "lc_diag.png")

    def test_summary_bars_per_setting_and_tracker_with_std_error_bars(self):
        run = ar.load_run(make_eval(self.sub("e")))
        fig = ar.plot_summary(run)
        ar_ax = fig.axes[0]
        heights = sorted(round(p.get_height(), 3) for p in ar_ax.patches
                         if hasattr(p, "get_height"))
        # 3 summary rows + one pooled 'average' bar per tracker (oracle: 4 episodes, random: 2)
        oracle_avg = (340 + 205 + 8.25 - 14.75) / 4
        self.assertEqual(heights, sorted([272.5, -3.25, -9.5, round(oracle_avg, 3), -9.5]))
        ticks = [t.get_text() for t in fig.axes[1].get_xticklabels()]
        self.assertEqual(len(ticks), 3)
        self.assertTrue(ticks[0].startswith("grid_block_nav"))
        self.assertTrue(ticks[-1].startswith("average"))
        self.assertEqual(self.legend_texts(ar_ax), ["tracker: oracle", "tracker: random"])
        self.assert_png(fig, "summary.png")

    def test_summary_of_a_train_runs_test(self):
        run = ar.load_run(make_train(self.sub("t")))
        fig = ar.plot_summary(run, "test_summary")
        self.assertIn("test of the best tracker", fig._suptitle.get_text())
        self.assert_png(fig, "test_summary.png")

    def test_trace_has_row_zero_at_the_top_and_both_trajectories(self):
        run = ar.load_run(make_trace(self.sub("s")))
        fig = ar.plot_trace(run)
        xy = fig.axes[0]
        self.assertTrue(xy.yaxis_inverted())
        self.assertEqual(xy.get_xlabel(), "x (cells)")
        lines = {l.get_label(): l for l in xy.get_lines()}
        self.assertEqual(list(lines["tracker"].get_xdata()), [5, 5, 5, 4, 3])
        self.assertEqual(list(lines["target"].get_ydata()), [4, 4, 4, 4, 3])
        self.assertEqual(fig.axes[2].get_xlabel(), "t (steps)")
        self.assertIn("terminated (target lost)", fig._suptitle.get_text())
        self.assert_png(fig, "trace.png")

    def test_trace_summary_text(self):
        text = ar.summary_text(ar.load_run(make_trace(self.sub("s"))))
        self.assertIn("5 steps, terminated (target lost); AR 0.3, target return -2.3", text)
        self.assertIn("target in view 80%", text)


class ExperimentTest(TempDirCase):
    def test_experiment_directory_is_detected_and_loads_every_trial_curve(self):
        d = make_experiment(self.sub("exp"))
        self.assertEqual(ar.detect_kind(d), "experiment")
        run = ar.load_run(d)
        self.assertEqual(sorted(run.curves), ["A/seed1", "A/seed2", "B/seed1", "B/seed2"])
        self.assertEqual(run.tables["trials"]["auc_val_ar"][1], 24)
        self.assertTrue(ar.isnan(run.tables["trials"]["steps_to_250"][0]))

    def test_arm_curve_is_read_from_curves_csv(self):
        run = ar.load_run(make_experiment(self.sub("exp")))
        self.assertEqual(sr.arm_curve(run, "B"), ([3325, 6350], [1, 12.5], [0.5, 11.75],
                                                  [1.5, 13.25]))  # sorted by global updates
        self.assertEqual([list(y) for _, y in sr.trial_curves(run, "A")],
                         [[13.5, 40], [14.5, 41]])  # each trial's own metrics.csv

    def test_bands_are_curves_csv_intervals(self):
        fig = ar.plot(ar.load_run(make_experiment(self.sub("exp"))))
        band_b = fig.axes[0].collections[1]
        ys = sorted({round(float(y), 6) for y in band_b.get_paths()[0].vertices[:, 1]})
        self.assertEqual(ys, [0.5, 1.5, 11.75, 13.25])
        self.assertIn("90% percentile bootstrap interval over seeds (curves.csv: B = 2000, "
                      "seed 11)", fig.axes[0].get_title())

    def test_arm_without_an_interval_has_no_band(self):
        d = make_experiment(self.sub("exp"))
        write(d, "curves.csv", "\n".join(
            l.replace(",2,", ",1,").replace("13.5,14.5", "nan,nan").replace("40,41", "nan,nan")
            if l.startswith("A,") else l for l in CURVES.splitlines()) + "\n")
        fig = ar.plot(ar.load_run(d))
        self.assertEqual(len(fig.axes[0].collections), 1)  # B's band only

    def test_experiment_from_before_curves_csv_has_mean_lines_and_says_there_are_no_bands(self):
        d = make_experiment(self.sub("old"))
        os.remove(os.path.join(d, "curves.csv"))
        run = ar.load_run(d)
        x, mean, lo, hi = sr.arm_curve(run, "A")
        self.assertEqual((x, mean, lo, hi), ([3305.0, 6550.0], [14.0, 40.5], None, None))
        fig = ar.plot(run)
        self.assertEqual(len(fig.axes[0].collections), 0)
        self.assertIn("no bands (no curves.csv: an experiment from before it)",
                      fig.axes[0].get_title())
        lines = {l.get_label(): l for l in fig.axes[0].get_lines()}
        self.assertEqual(list(lines["A (2 seeds)"].get_ydata()), [14.0, 40.5])
        PlotTest.assert_png(self, fig, "old.png")

    def test_curves_csv_columns_are_checked(self):
        d = make_experiment(self.sub("exp"))
        write(d, "curves.csv", CURVES.replace("ci_lo,", "lo,"))
        with self.assertRaisesRegex(ar.ResultsError, "curves.csv line 1: missing column"):
            ar.load_run(d)

    def test_plot_has_one_band_per_arm_and_the_interval_panels(self):
        run = ar.load_run(make_experiment(self.sub("exp")))
        fig = ar.plot(run)
        curves = fig.axes[0]
        self.assertEqual(len(curves.collections), 2)  # one fill_between band per arm
        self.assertEqual(PlotTest.legend_texts(self, curves), ["A (2 seeds)", "B (2 seeds)"])
        self.assertIn("Table 1", fig.axes[2].get_title())
        self.assertEqual([t.get_text() for t in fig.axes[2].get_xticklabels()],
                         ["Block\nNav"])
        PlotTest.assert_png(self, fig, "exp.png")

    @staticmethod
    def error_bars(ax):
        """(lower, upper) ends of each error bar of the axis, in bar order."""
        from matplotlib.container import ErrorbarContainer
        return [(float(s[0][1]), float(s[1][1])) for c in ax.containers
                if isinstance(c, ErrorbarContainer) for s in c.lines[2][0].get_segments()]

    def test_evaluation_bars_carry_the_interval_over_seeds(self):
        run = ar.load_run(make_experiment(self.sub("exp")))
        self.assertEqual(sr.evaluation_row(run, "A", "Block", "Nav", "el")["ci_hi"], 85)
        fig = sr.plot_evaluation(run)
        ar_axis, el_axis = fig.axes[:2]
        self.assertEqual([b.get_height() for b in ar_axis.patches], [33, -4])
        self.assertEqual([b.get_height() for b in el_axis.patches], [82.5, 21])
        self.assertEqual(self.error_bars(el_axis), [(80, 85), (20, 22)])
        self.assertEqual([t.get_text() for t in el_axis.get_xticklabels()], ["Block\nNav"])
        self.assertIn("95% percentile bootstrap interval over seeds (B = 1000, seed 7)",
                      fig._suptitle.get_text())
        PlotTest.assert_png(self, fig, "evaluation.png")

    def test_evaluation_of_one_trial_per_arm_has_the_interval_over_its_episodes(self):
        fig = sr.plot_evaluation(ar.load_run(make_single_trial_experiment(self.sub("one"))))
        self.assertEqual([b.get_height() for b in fig.axes[0].patches], [20, -5])
        self.assertEqual(self.error_bars(fig.axes[0]), [(12, 27), (-5, -5)])
        self.assertIn("over an arm's one trial's episodes", fig._suptitle.get_text())
        self.assertNotIn("seeds", fig._suptitle.get_text())

    def test_table1_panel_of_one_trial_per_arm_has_the_interval_over_its_episodes(self):
        # arms.csv has no interval for a one-trial arm; the panel takes evaluation.csv's.
        fig = ar.plot(ar.load_run(make_single_trial_experiment(self.sub("one"))))
        self.assertEqual(self.error_bars(fig.axes[2]), [(12, 27), (-5, -5)])
        self.assertEqual(PlotTest.legend_texts(self, fig.axes[0]), ["A (1 seed)", "B (1 seed)"])

    def test_evaluation_plot_needs_evaluation_csv(self):
        d = make_experiment(self.sub("exp"))
        os.remove(os.path.join(d, "evaluation.csv"))
        with self.assertRaisesRegex(ar.ResultsError, "has no evaluation.csv"):
            sr.plot_evaluation(ar.load_run(d))

    def test_summary_text_says_which_differences_are_resolved(self):
        text = ar.summary_text(ar.load_run(make_experiment(self.sub("exp"))))
        self.assertIn("B = 1000, seed 7", text)
        self.assertIn("21.6 [19.2, 24.0]", text)
        resolved, unresolved = text.split("not resolved:")
        self.assertIn("A - B  auc_val_ar: +17.0 [+15.0, +19.0], 2 seeds", resolved)
        self.assertIn("A - B  final_val_ar", unresolved)
        self.assertNotIn("final_val_ar: +34", resolved)

    def test_missing_trial_curve_is_an_error(self):
        d = make_experiment(self.sub("exp"))
        os.remove(os.path.join(d, "B/seed2/metrics.csv"))
        with self.assertRaisesRegex(ar.ResultsError, "B/seed2/metrics.csv: missing"):
            ar.load_run(d)


class NotebookTest(TempDirCase):
    def run_cells(self, nb_path):
        """Runs the code cells in order in one fresh interpreter, as a kernel would: in the
        notebook's folder, with the advat package importable and nothing else of this test."""
        nb = nbformat.read(nb_path, as_version=4)
        sources = [c.source for c in nb.cells if c.cell_type == "code"]
        driver = ("import json, sys\n"
                  "ns = {}\n"
                  "for i, src in enumerate(json.loads(sys.stdin.read())):\n"
                  "    print(f'--- cell {i}', flush=True)\n"
                  "    exec(compile(src, f'<cell {i}>', 'exec'), ns)\n")
        p = subprocess.run([PYTHON, "-c", driver], input=json.dumps(sources), capture_output=True,
                           text=True, cwd=os.path.dirname(nb_path), env=PACKAGE_ENV, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:] + p.stderr[-3000:])
        return nb, p.stdout

    def export_cli(self, *args):
        p = subprocess.run([PYTHON, *EXPORT, *args], capture_output=True, text=True, timeout=300,
                           env=PACKAGE_ENV, cwd=self.tmp)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p.stdout.splitlines()

    def assert_portable(self, nb):
        """No absolute path in the notebook: neither the run's nor the source tree's."""
        text = nbformat.writes(nb)
        for path in (self.tmp, os.path.realpath(self.tmp), PACKAGE_DIR, ROOT):
            self.assertNotIn(path, text)
        code = [c.source for c in nb.cells if c.cell_type == "code"]
        self.assertIn("import advat.results as ar", code[0])

    def check(self, run_dir, stem, expected_output, extra_plots=()):
        written = self.export_cli(run_dir)
        png, ipynb = os.path.join(run_dir, stem + ".png"), os.path.join(run_dir, stem + ".ipynb")
        self.assertEqual(written, [png] + [os.path.join(run_dir, e + ".png") for e in extra_plots]
                         + [ipynb])
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE)
        nb = nbformat.read(ipynb, as_version=4)
        nbformat.validate(nb)
        self.assertEqual(nb.nbformat, 4)
        self.assertEqual(nb.cells[0].cell_type, "markdown")
        self.assert_portable(nb)
        code = [c.source for c in nb.cells if c.cell_type == "code"]
        self.assertIn("ar.load_run('.')", code[0])
        self.assertTrue(any("summary_text" in c for c in code))
        self.assertTrue(all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"))
        # Moved with its run directory, the notebook still runs.
        moved = os.path.join(self.tmp, "moved", os.path.basename(run_dir))
        os.renames(run_dir, moved)
        _, out = self.run_cells(os.path.join(moved, stem + ".ipynb"))
        os.renames(moved, run_dir)
        for e in expected_output:
            self.assertIn(e, out)
        return nb

    def test_notebook_elsewhere_reads_the_run_by_its_relative_path(self):
        d = make_experiment(self.sub("exp"))
        ipynb = os.path.join(self.tmp, "notes", "exp.ipynb")
        os.makedirs(os.path.dirname(ipynb))
        self.export_cli(d, "--notebook", ipynb)
        nb = nbformat.read(ipynb, as_version=4)
        self.assert_portable(nb)
        self.assertIn("ar.load_run('../exp')", nb.cells[1].source)
        self.assertIn("`../exp` (from this notebook)", nb.cells[0].source)
        _, out = self.run_cells(ipynb)
        self.assertIn("experiment run", out)

    @unittest.skipUnless(shutil.which("jupyter"), "jupyter (Debian jupyter-nbconvert) is absent")
    def test_nbconvert_executes_the_notebook(self):
        d = make_train(self.sub("run1"))
        self.export_cli(d)
        p = subprocess.run(["jupyter", "nbconvert", "--to", "notebook", "--execute",
                            "--output", "executed.ipynb", "learning_curve.ipynb"],
                           capture_output=True, text=True, timeout=300, cwd=d,
                           env=dict(PACKAGE_ENV, HOME=self.tmp))
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        nb = nbformat.read(os.path.join(d, "executed.ipynb"), as_version=4)
        outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
        self.assertTrue(any(o.get("output_type") == "display_data" and "image/png" in o["data"]
                            for o in outputs), "no plot in the executed notebook")
        self.assertFalse([o for o in outputs if o.get("output_type") == "error"])

    def test_train_notebook(self):
        d = make_train(self.sub("run1"))
        nb = self.check(d, "learning_curve", ["train run", "best validation (the tested model): "
                        "AR 40 ± 13", "test of the best tracker:", "grid_maze_ram"])
        md = nb.cells[0].source
        self.assertIn("validation.every=200", md)  # command.yaml quoted
        self.assertIn("workers: 2", md)            # resolved.yaml quoted
        self.assertTrue(any("plot_summary(run, 'test_summary')" in c.source for c in nb.cells))

    def test_eval_notebook(self):
        d = make_eval(self.sub("ev"))
        nb = self.check(d, "summary", ["eval run", "272 ± 68", "-3.2 ± 11.5"])
        self.assertIn("--episodes 2 --seed 1", nb.cells[0].source)

    def test_trace_notebook(self):
        self.check(make_trace(self.sub("tr")), "trace", ["trace run", "target in view 80%"])

    def test_custom_output_paths(self):
        d = make_trace(self.sub("tr"))
        png, ipynb = os.path.join(self.tmp, "a.png"), os.path.join(self.tmp, "b.ipynb")
        self.assertEqual(self.export_cli(d, "--png", png, "--notebook", ipynb), [png, ipynb])
        self.assertTrue(os.path.getsize(png) > 1000)
        nbformat.validate(nbformat.read(ipynb, as_version=4))
        self.assertFalse(os.path.exists(os.path.join(d, "trace.png")))

    def test_experiment_notebook(self):
        d = make_experiment(self.sub("exp"))
        nb = self.check(d, "learning_curves", ["experiment run", "paired differences, resolved"],
                        extra_plots=["evaluation"])
        self.assertTrue(any("plot_evaluation(run)" in c.source for c in nb.cells))

    def test_experiment_from_before_evaluation_csv_still_exports(self):
        d = make_experiment(self.sub("old"))
        os.remove(os.path.join(d, "evaluation.csv"))
        nb = self.check(d, "learning_curves", ["experiment run"])
        self.assertFalse(any("plot_evaluation" in c.source for c in nb.cells))
        self.assertIn("`trials.csv`: 4 rows", nb.cells[0].source)

    def test_videos_are_embedded_with_paths_relative_to_the_notebook(self):
        d = make_eval(self.sub("ev"))
        os.makedirs(os.path.join(d, "videos"))
        with open(os.path.join(d, "videos.csv"), "w") as f:
            f.write("scenario,map_kind,tracker,target,rank,seed,episode,episode_seed,ar,el,file\n"
                    "grid_block_nav,block,a3c,navigator,first,1,0,77,12.5,40,"
                    "videos/grid_block_nav_block_ep0.mp4\n"
                    "grid_block_nav,block,a3c,navigator,best1,1,3,78,300.25,500,"
                    "videos/grid_block_nav_block_ep3.gif\n")
        run = ar.load_run(d)
        here = export.build_notebook(run)
        elsewhere = export.build_notebook(run, os.path.join(self.tmp, "notes"))
        for nb, prefix in ((here, ""), (elsewhere, "../ev/")):
            cells = [c.source for c in nb.cells if "## Episode videos" in c.source]
            self.assertEqual(len(cells), 1)
            self.assertIn(f'<video src="{prefix}videos/grid_block_nav_block_ep0.mp4" controls',
                          cells[0])
            self.assertIn(f'<img src="{prefix}videos/grid_block_nav_block_ep3.gif"', cells[0])
            self.assertIn("best1: episode 3, AR 300.2, EL 500", cells[0])
            self.assertNotIn(self.tmp, cells[0])
        # Without videos.csv, no such section.
        os.remove(os.path.join(d, "videos.csv"))
        self.assertFalse(any("## Episode videos" in c.source
                             for c in export.build_notebook(ar.load_run(d)).cells))

    def test_build_notebook_in_process(self):
        nb = export.build_notebook(ar.load_run(make_eval(self.sub("ev"), summary=False)))
        self.assertIn("recomputed from `eval.csv`", nb.cells[0].source)



def documented_columns(file_name):
    """The column names docs/csv.md lists under '## <file_name>' or '### <file_name>' (the
    first table there)."""
    import re
    with open(os.path.join(ROOT, "docs", "csv.md")) as f:
        lines = f.read().split("\n")
    columns, in_section, in_table = [], False, False
    for i, line in enumerate(lines):
        if line.startswith("##"):  # "## <file>" or "### <file>", as tests/csv_docs.h
            if in_section:
                break
            in_section = line.lstrip("#").startswith(" " + file_name)
            continue
        if not in_section:
            continue
        if not line.startswith("|"):
            if in_table:
                break
            continue
        if not in_table:
            in_table = True
            continue
        first = line.split("|")[1]
        if set(first.strip()) <= set("-"):
            continue
        columns += re.findall(r"`([^`]+)`", first)
    return columns


class SchemaMatchesDocs(unittest.TestCase):
    """The exporter reads columns by name; every name it requires is one docs/csv.md
    documents, so the exporter and the writers cannot drift apart unnoticed."""

    def test_required_columns_are_documented(self):
        for file_name, (required, _) in {**ar.SCHEMAS, **sr.SCHEMAS}.items():
            documented = documented_columns(file_name)
            self.assertTrue(documented, f"docs/csv.md documents no columns of {file_name}")
            for column in required:
                self.assertIn(column, documented, f"{file_name}: '{column}'")

# A population directory (`advat population`): three snapshots a side; tracker u2 loses to
# target u0 by more than 2 se (one cycling pair of three).
POP_PAYOFF = "tracker,target,scenario,n,ar_mean,ar_sd,ar_se,target_return_mean,target_return_sd,target_return_se,el_mean,el_sd,el_se\n" + "".join(
    f"u000000000{i},u000000000{j},train,4,{v},1,0.5,{-v},1,0.5,100,10,5\n"
    for (i, j), v in {(0, 0): 10, (0, 1): 5, (0, 2): 1, (1, 0): 20, (1, 1): 12, (1, 2): 4,
                      (2, 0): 6, (2, 1): 30, (2, 2): 15}.items())
POP_NASH = "k,role,strategy,probability,value,gap\n" + "".join(
    f"{k},{role},u000000000{s},{p},{v},0\n" for k, v, probs in [
        (1, 10, {"tracker": [1], "target": [1]}),
        (2, 12, {"tracker": [0, 1], "target": [0, 1]}),
        (3, 9, {"tracker": [0, 0.6, 0.4], "target": [0.25, 0, 0.75]})]
    for role in ("tracker", "target") for s, p in enumerate(probs[role]))
POP_CYCLING = """tracker,target,tracker_ar,contemporary_ar,difference,se,cycles
u0000000001,u0000000000,20,10,10,1,0
u0000000002,u0000000000,6,10,-4,1,1
u0000000002,u0000000001,30,12,18,1,0
"""


def make_population(dir_):
    write(dir_, "payoff.csv", POP_PAYOFF)
    write(dir_, "nash_over_time.csv", POP_NASH)
    write(dir_, "cycling.csv", POP_CYCLING)
    write(dir_, "crossplay.csv", "tracker,target,scenario,episode,tracker_return,"
          "target_return,el,success\n")
    return dir_


def make_part(dir_, arm):
    """The part of make_experiment's experiment that trained and evaluated `arm` alone
    (advat experiment --only ARM), as advat combine reads it."""
    def only(text, column):
        lines = text.splitlines()
        c = lines[0].split(",").index(column)
        return "\n".join([lines[0]] + [l for l in lines[1:] if l.split(",")[c] == arm]) + "\n"

    make_experiment(dir_)
    trials = [t for t in ("A/seed1", "A/seed2", "B/seed1", "B/seed2") if t.startswith(arm)]
    for t in {"A": ("B/seed1", "B/seed2"), "B": ("A/seed1", "A/seed2")}[arm]:
        shutil.rmtree(os.path.join(dir_, t))
    for name, text, column in (("trials.csv", TRIALS, "arm"), ("arms.csv", ARMS, "arm"),
                               ("evaluation.csv", EVALUATION, "arm"),
                               ("curves.csv", CURVES, "arm")):
        write(dir_, name, only(text, column))
    write(dir_, "paired.csv", PAIRED.splitlines()[0] + "\n")
    write(dir_, "table.csv", f"map,target,ar_{arm},el_{arm}\nBlock,Nav,1,2\n")
    write(dir_, "summary.csv", SUMMARY.splitlines()[0] + "\n" + "".join(
        f"Block_Nav_{t},gridworld,block,{t},navigator,2,1,0,10,0,0\n" for t in trials))
    write(dir_, "eval.csv", EVAL.splitlines()[0] + ",target_return,penalty\n" + "".join(
        f"Block_Nav_{t},gridworld,block,{t},navigator,1,{e},1,10,0,1,0,-1,0\n"
        for t in trials for e in (0, 1)))
    return dir_


@unittest.skipUnless(os.environ.get("ADVAT_BIN"), "needs the advat program (ADVAT_BIN)")
class CombineTest(TempDirCase):
    """`advat combine` (C++) puts parts together; the plots read the curves it writes."""

    def combine(self, out, parts):
        subprocess.run([os.environ["ADVAT_BIN"], "combine", out, *parts], check=True,
                       stdout=subprocess.DEVNULL)

    def test_parts_with_curves_csv_combine_into_the_curves_of_the_whole(self):
        a, b = make_part(self.sub("a"), "A"), make_part(self.sub("b"), "B")
        out = os.path.join(self.tmp, "whole")
        self.combine(out, [a, b])
        # Computed again from the trials' metrics.csv: the fixture's means, A's rows then B's,
        # in update order, with the bootstrap options of its arms.csv.
        def rows(path):
            with open(path) as f:
                return [r.split(",") for r in f.read().splitlines()]

        combined, fixture = rows(os.path.join(out, "curves.csv")), [r.split(",") for r in CURVES.splitlines()]
        self.assertEqual([r[:5] for r in combined], sorted([r[:5] for r in fixture], key=lambda r: (
            r[0] != "arm", r[0], float(r[1]) if r[0] != "arm" else 0)))
        run = ar.load_run(out)
        self.assertEqual(sr.arm_curve(run, "B")[1], [1.0, 12.5])

    def test_curves_csv_even_when_a_part_has_none(self):
        a, b = make_part(self.sub("a"), "A"), make_part(self.sub("b"), "B")
        os.remove(os.path.join(b, "curves.csv"))
        out = os.path.join(self.tmp, "whole")
        self.combine(out, [a, b])
        self.assertTrue(os.path.exists(os.path.join(out, "curves.csv")))


class PopulationTest(TempDirCase):
    export_cli, run_cells, check = NotebookTest.export_cli, NotebookTest.run_cells, NotebookTest.check
    assert_portable = NotebookTest.assert_portable

    def test_population_directory_is_detected_and_read(self):
        d = make_population(self.sub("pop"))
        self.assertEqual(ar.detect_kind(d), "population")
        run = ar.load_run(d)
        trackers, targets, m = pr.payoff_matrix(run)
        self.assertEqual(trackers, ["u0000000000", "u0000000001", "u0000000002"])
        self.assertEqual(m[2][1], 30)
        ks, strategies, mass = pr.nash_mass(run, "target")
        self.assertEqual(ks, [1, 2, 3])
        self.assertEqual(mass[2][2], 0.75)
        self.assertTrue(ar.isnan(mass[2][0]))  # snapshot 2 is not in the game of k = 1
        self.assertEqual(pr.short_label("u0000000150"), "150")
        self.assertEqual(pr.verdict(run), "cycling: 1 of 3 pairs (a later tracker loses to an "
                         "earlier target)")

    def test_plot_has_the_heatmap_and_the_nash_mass_of_both_roles(self):
        run = ar.load_run(make_population(self.sub("pop")))
        fig = ar.plot(run)
        heat, tracker_mass, target_mass = fig.axes[:3]  # then their colour bars
        self.assertEqual([t.get_text() for t in heat.get_xticklabels()], ["0", "1", "2"])
        self.assertEqual(heat.get_images()[0].get_array()[2, 1], 30)
        boxes = [p for p in heat.patches if p.get_edgecolor()[:3] == (1.0, 0.0, 0.0)]
        self.assertEqual([(b.get_x(), b.get_y()) for b in boxes], [(-0.5, 1.5)])  # u2 vs u0
        self.assertEqual(target_mass.get_images()[0].get_array()[2, 2], 0.75)
        self.assertIn("tracker", tracker_mass.get_title())
        self.assertIn("cycling: 1 of 3", fig._suptitle.get_text())
        PlotTest.assert_png(self, fig, "pop.png")

    def test_population_notebook(self):
        d = make_population(self.sub("pop"))
        nb = self.check(d, "population",
                                ["population run", "k=3: value 9, gap 0; tracker 1 0.60, 2 0.40 "
                                 "| target 0 0.25, 2 0.75", "cycling: 1 of 3 pairs"])
        self.assertIn("`advat population`", nb.cells[0].source)

    def test_population_columns_are_documented(self):
        for file_name, (required, _) in pr.SCHEMAS.items():
            documented = documented_columns(file_name)
            for column in required:
                self.assertIn(column, documented, f"{file_name}: '{column}'")


# A psro directory (`advat psro`): two iterations from 1 tracker x 2 targets; the second
# iteration's NashConv interval has no lower end (nan), as with too few episodes.
PSRO_CSV = """iteration,trackers,targets,env_steps,wall_seconds,meta_value,meta_value_lo,meta_value_hi,br_tracker_value,br_target_value,nash_conv,nash_conv_lo,nash_conv_hi
1,1,2,1000,5,-10,-12,-8,20,-15,35,30,40
2,2,3,2500,11,4,2,6,9,1,8,nan,nan
"""
PSRO_META = """iteration,role,strategy,probability
1,tracker,Scratch,1
1,target,Ram,0.25
1,target,Nav,0.75
2,tracker,Scratch,0.1
2,tracker,BR1,0.9
2,target,Ram,0
2,target,Nav,0.5
2,target,BR1,0.5
"""


def make_psro(dir_):
    write(dir_, "psro.csv", PSRO_CSV)
    write(dir_, "meta_strategies.csv", PSRO_META)
    write(dir_, "resolved.yaml", "iterations: 2\n")
    return dir_


class PsroTest(TempDirCase):
    export_cli, run_cells, check = NotebookTest.export_cli, NotebookTest.run_cells, NotebookTest.check
    assert_portable = NotebookTest.assert_portable

    def test_psro_directory_is_detected_and_read(self):
        d = make_psro(self.sub("psro"))
        self.assertEqual(ar.detect_kind(d), "psro")
        its, strategies, mass = psr.meta_mass(ar.load_run(d), "tracker")
        self.assertEqual((its, strategies), ([1, 2], ["Scratch", "BR1"]))
        self.assertEqual(mass[1][1], 0.9)
        self.assertTrue(ar.isnan(mass[1][0]))  # BR1 joined after iteration 1

    def test_plot_draws_the_tables_intervals_and_the_meta_mass(self):
        fig = ar.plot(ar.load_run(make_psro(self.sub("psro"))))
        curves, trackers, targets = fig.axes[:3]
        lines = {l.get_label(): l for l in curves.get_lines()}
        self.assertEqual(list(lines["NashConv"].get_xdata()), [1000, 2500])
        self.assertEqual(list(lines["meta value"].get_ydata()), [-10, 4])
        # The bands are psro.csv's intervals: NashConv's only where it has both ends.
        bands = {c.get_label(): c for c in curves.collections}
        nash_band = bands["NashConv: interval"].get_paths()[0].vertices
        self.assertEqual(sorted({v[1] for v in nash_band}), [30, 40])
        # Stacked bars: iteration 2's BR1 bar sits on Scratch's 0.1 and is 0.9 high.
        br1 = [r for r in trackers.patches if r.get_x() < 2 < r.get_x() + r.get_width()]
        self.assertEqual(sorted((round(r.get_y(), 9), round(r.get_height(), 9)) for r in br1),
                         [(0.0, 0.1), (0.1, 0.9)])
        self.assertIn("target", targets.get_title())
        self.assertIn("last NashConv 8.00", fig._suptitle.get_text())
        PlotTest.assert_png(self, fig, "psro.png")

    def test_psro_notebook(self):
        nb = self.check(make_psro(self.sub("psro")), "psro",
                        ["psro run", "iteration 2: 2 x 3, meta value 4.00 [2.00, 6.00], NashConv "
                         "8.00 [nan, nan]"])
        self.assertIn("`advat psro`", nb.cells[0].source)

    def test_psro_columns_are_documented(self):
        for file_name, (required, _) in psr.SCHEMAS.items():
            documented = documented_columns(file_name)
            self.assertTrue(documented, file_name)
            for column in required:
                self.assertIn(column, documented, f"{file_name}: '{column}'")


if __name__ == "__main__":
    unittest.main()
