"""Turns an advat run directory (train / eval / trace / experiment / population / psro) into a PNG
plot and a Jupyter notebook.

usage: advat export RUN_DIR [--png OUT.png] [--notebook OUT.ipynb]
   or: python3 -m advat.results.export RUN_DIR [--png OUT.png] [--notebook OUT.ipynb]

By default writes RUN_DIR/<plot>.png and RUN_DIR/<plot>.ipynb, where <plot> is
learning_curve (train), summary (eval), trace (trace), learning_curves (experiment),
population (population) or psro (psro), and prints the paths written. An experiment also gets
evaluation.png (Table 1 / figure 4 as bars), next to the first PNG.

The notebook imports advat.results and reads the run by its path relative to the
notebook's own folder (where Jupyter starts its kernel), so the two can be moved or shared
together.
"""

import argparse
import html
import os
import sys

from advat import results as ar

_SOURCES = {
    "command.yaml": "the command that started the run (`command.yaml`)",
}


def _provenance_markdown(run, notebook_dir):
    data_dir = os.path.relpath(run.path, notebook_dir)
    where = "this notebook's folder" if data_dir == "." else f"`{data_dir}` (from this notebook)"
    lines = [f"# advat {run.kind} run: `{run.name}`", "", f"Data: the CSV files in {where}:"]
    for name, t in run.tables.items():
        fname = {"metrics": "metrics.csv", "eval": "eval.csv", "summary": "summary.csv",
                 "steps": "steps.csv", "test_eval": "test/eval.csv",
                 "test_summary": "test/summary.csv", "trials": "trials.csv", "arms": "arms.csv",
                 "paired": "paired.csv", "evaluation": "evaluation.csv", "curves": "curves.csv",
                 "payoff": "payoff.csv",
                 "nash_over_time": "nash_over_time.csv", "cycling": "cycling.csv",
                 "psro": "psro.csv", "meta_strategies": "meta_strategies.csv"}[name]
        lines.append(f"- `{fname}`: {ar.n_rows(t)} rows")
    if "summary" in run.tables and not os.path.isfile(os.path.join(run.path, "summary.csv")):
        lines.append("- (`summary.csv` is missing: the summary is recomputed from `eval.csv`)")
    produced_by = {"train": "`advat train`", "eval": "`advat eval`", "trace": "`advat trace`",
                   "experiment": "`advat experiment`", "population": "`advat population`",
                   "psro": "`advat psro`"}
    lines += ["", f"Produced by {produced_by[run.kind]}."]
    rerun = ar.rerun_command(run, relative_to=notebook_dir)
    if rerun:
        lines += ["", "To rerun from this notebook's folder (seed and episode count taken from "
                  "`eval.csv` / `summary.csv`; scenario names then come from the resolved "
                  "files' names):", "",
                  "```sh", rerun, "```"]
    if run.kind == "trace":
        lines += ["", "Note: the episode seed is not recorded in a trace directory."]
    if not run.configs:
        lines += ["", "The run directory holds no `command.yaml` or `resolved*.yaml`."]
    for fname, text in run.configs.items():
        what = _SOURCES.get(fname, f"the fully resolved configuration (`{fname}`), every "
                                   "parameter, defaults included")
        fence = "````" if "```" in text else "```"
        lines += ["", f"From {what}:", "", fence + "yaml", text.rstrip("\n"), fence]
    return "\n".join(lines)


def _videos_markdown(run, notebook_dir):
    """The run's episode videos (`videos.csv` of `advat eval --videos K` or an experiment's
    `evaluate: {videos: K}`) as HTML5 <video> (MP4) or <img> (GIF) tags with paths relative to
    the notebook, so that they play where the notebook is opened and move with it; None
    without videos.csv."""
    path = os.path.join(run.path, "videos.csv")
    if not os.path.isfile(path):
        return None
    t = ar.read_csv(path, ["scenario", "map_kind", "rank", "episode", "ar", "el", "file"],
                    ["episode", "ar", "el"])
    if not ar.n_rows(t):
        return None
    lines = ["## Episode videos",
             "Each setting's first episode and its best and worst by AR (`videos.csv`; "
             "`advat render` with the episode's seed writes each again)."]
    for i in range(ar.n_rows(t)):
        src = os.path.relpath(os.path.join(run.path, t["file"][i]), notebook_dir)
        src = html.escape(src.replace(os.sep, "/"), quote=True)
        caption = html.escape(f"{t['scenario'][i]} {t['map_kind'][i]}, {t['rank'][i]}: episode "
                              f"{int(t['episode'][i])}, AR {t['ar'][i]:.1f}, EL {int(t['el'][i])}")
        tag = (f'<img src="{src}" width="480">' if src.lower().endswith(".gif") else
               f'<video src="{src}" controls width="480"></video>')
        lines += ["", f"**{caption}**", "", tag]
    return "\n".join(lines)


# The notebook's first code cell: no absolute path, so that the run directory and its
# notebook can be moved together.
_SETUP = """\
try:
    import advat.results as ar
except ImportError as e:
    raise ImportError("this notebook needs the Python package advat: `cmake --install build "
                      "--component python`, or PYTHONPATH=<prefix>/lib/advat/python") from e

run = ar.load_run({data_dir!r})  # relative to this notebook's folder
print(run.describe())"""


def build_notebook(run, notebook_dir=None):
    """An unexecuted nbformat v4 notebook that loads `run` and draws its plots, to be saved
    in notebook_dir (default: the run directory)."""
    import nbformat
    from nbformat import v4

    notebook_dir = os.path.abspath(notebook_dir or run.path)
    data_dir = os.path.relpath(run.path, notebook_dir)
    cells = [v4.new_markdown_cell(_provenance_markdown(run, notebook_dir)),
             v4.new_code_cell(_SETUP.format(data_dir=data_dir))]
    if run.kind == "train":
        cells += [
            v4.new_markdown_cell("## Learning curve\nValidation AR / EL / success rate, the "
                                 "training returns of both agents and the TRP loss, vs env "
                                 "steps. The star marks the best validation: the tested model."),
            v4.new_code_cell("fig = ar.plot_learning_curve(run)\nar.show(fig)"),
        ]
        if "test_summary" in run.tables:
            cells += [
                v4.new_markdown_cell("## Test of the best tracker\nAR and EL per setting "
                                     "(mean ± std), as in the paper's Table 1."),
                v4.new_code_cell("fig = ar.plot_summary(run, 'test_summary')\nar.show(fig)"),
            ]
    elif run.kind == "experiment":
        cells += [
            v4.new_markdown_cell("## Learning curves and statistics per arm\nValidation AR vs "
                                 "env steps with one band per arm across seeds (the percentile "
                                 "bootstrap interval of the mean, from `curves.csv`), the "
                                 "validation-curve statistics and Table 1 with their intervals "
                                 "(`arms.csv`, `evaluation.csv`)."),
            v4.new_code_cell("fig = ar.plot(run)\nar.show(fig)"),
        ]
        if "evaluation" in run.tables:
            cells += [
                v4.new_markdown_cell("## Evaluation\nAR and EL of each arm's best trackers in "
                                     "every setting (Table 1, figure 4), with intervals over "
                                     "seeds, or over the episodes of an arm's one trial."),
                v4.new_code_cell("from advat.results import sweep\n"
                                 "fig = sweep.plot_evaluation(run)\nar.show(fig)"),
            ]
    elif run.kind == "population":
        cells += [
            v4.new_markdown_cell("## Snapshots against each other\nLeft: mean AR of every "
                                 "tracker snapshot (rows) against every target snapshot "
                                 "(columns); red boxes mark the pairs of the cycling test that "
                                 "cycle. Middle and right: each snapshot's probability in the "
                                 "zero-sum meta-Nash of the first k snapshots of each side."),
            v4.new_code_cell("fig = ar.plot(run)\nar.show(fig)"),
        ]
    elif run.kind == "psro":
        cells += [
            v4.new_markdown_cell("## PSRO\nLeft: NashConv (what the iteration's two best "
                                 "responses gain over the meta-game, interval over episodes) "
                                 "and the meta value, against the best responses' env steps "
                                 "(`psro.csv`). Middle and right: each strategy's probability in "
                                 "every iteration's meta-strategies (`meta_strategies.csv`)."),
            v4.new_code_cell("fig = ar.plot(run)\nar.show(fig)"),
        ]
    elif run.kind == "eval":
        cells += [
            v4.new_markdown_cell("## Evaluation summary\nAR and EL per setting (mean ± std), "
                                 "as in the paper's Table 1."),
            v4.new_code_cell("fig = ar.plot_summary(run)\nar.show(fig)"),
        ]
    else:
        cells += [
            v4.new_markdown_cell("## Trace\nBoth trajectories (y down: row 0 at the top), the "
                                 "distance rho and both rewards over time."),
            v4.new_code_cell("fig = ar.plot_trace(run)\nar.show(fig)"),
        ]
    videos = _videos_markdown(run, notebook_dir)
    if videos:
        cells.append(v4.new_markdown_cell(videos))
    cells += [v4.new_markdown_cell("## Summary"), v4.new_code_cell("print(ar.summary_text(run))")]
    nb = v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    nbformat.validate(nb)
    return nb


def export(run_dir, png=None, notebook=None):
    """Writes the plot and the notebook of run_dir; returns the paths written."""
    import nbformat  # here, not at the top: error reports need no heavy imports

    run = ar.load_run(run_dir)
    stem = ar.PLOT_NAMES[run.kind]
    png = png or os.path.join(run_dir, stem + ".png")
    notebook = notebook or os.path.join(run_dir, stem + ".ipynb")
    ar.save(ar.plot(run), png)
    written = [png]
    if run.kind == "experiment" and "evaluation" in run.tables:  # older runs have none
        from . import sweep

        written.append(ar.save(sweep.plot_evaluation(run),
                               os.path.join(os.path.dirname(png), "evaluation.png")))
    nb = build_notebook(run, os.path.dirname(os.path.abspath(notebook)))
    try:
        with open(notebook, "w", encoding="utf-8") as f:
            nbformat.write(nb, f)
    except OSError as e:
        raise ar.ResultsError(f"cannot write {notebook}: {e.strerror}") from None
    return written + [notebook]


def main(argv=None, prog="advat.results.export"):
    """The command line; `advat export` calls it with prog="advat", so that its errors read
    "advat: error: ..." like the program's own."""
    p = argparse.ArgumentParser(
        prog=prog,
        description="Plot an advat run directory (train, eval, trace, experiment, population or psro) and write a Jupyter "
                    "notebook that loads it.")
    p.add_argument("run_dir", metavar="RUN_DIR", help="directory written by advat train / "
                   "eval / trace")
    p.add_argument("--png", metavar="OUT.png", help="plot path (default RUN_DIR/<plot>.png)")
    p.add_argument("--notebook", metavar="OUT.ipynb",
                   help="notebook path (default RUN_DIR/<plot>.ipynb)")
    a = p.parse_args(argv)
    return ar.print_written(prog, lambda: export(a.run_dir, a.png, a.notebook))


if __name__ == "__main__":
    sys.exit(main())
