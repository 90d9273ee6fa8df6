#!/usr/bin/python3
"""Turns an advat run directory (train / eval / trace / experiment / population) into a PNG
plot and a Jupyter notebook.

usage: /usr/bin/python3 notebooks_export/export.py RUN_DIR [--png OUT.png] [--notebook OUT.ipynb]

By default writes RUN_DIR/<plot>.png and RUN_DIR/<plot>.ipynb, where <plot> is
learning_curve (train), summary (eval), trace (trace), learning_curves (experiment) or
population (population), and prints the paths written. An experiment also gets
evaluation.png (Table 1 / figure 4 as bars), next to the first PNG.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import advat_results as ar  # noqa: E402

_SOURCES = {
    "command.yaml": "the command that started the run (`command.yaml`)",
}


def _provenance_markdown(run):
    lines = [f"# advat {run.kind} run: `{run.name}`", "",
             f"Data: the CSV files in `{run.path}`:"]
    for name, t in run.tables.items():
        fname = {"metrics": "metrics.csv", "eval": "eval.csv", "summary": "summary.csv",
                 "steps": "steps.csv", "test_eval": "test/eval.csv",
                 "test_summary": "test/summary.csv", "trials": "trials.csv", "arms": "arms.csv",
                 "paired": "paired.csv", "evaluation": "evaluation.csv", "payoff": "payoff.csv",
                 "nash_over_time": "nash_over_time.csv", "cycling": "cycling.csv"}[name]
        lines.append(f"- `{fname}`: {ar.n_rows(t)} rows")
    if "summary" in run.tables and not os.path.isfile(os.path.join(run.path, "summary.csv")):
        lines.append("- (`summary.csv` is missing: the summary is recomputed from `eval.csv`)")
    produced_by = {"train": "`advat train`", "eval": "`advat eval`", "trace": "`advat trace`",
                   "experiment": "`advat experiment`", "population": "`advat population`"}
    lines += ["", f"Produced by {produced_by[run.kind]}."]
    rerun = ar.rerun_command(run)
    if rerun:
        lines += ["", "To rerun (seed and episode count taken from `eval.csv` / `summary.csv`; "
                  "scenario names then come from the resolved files' names):", "",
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


def build_notebook(run):
    """An unexecuted nbformat v4 notebook that loads `run` and draws its plots."""
    import nbformat
    from nbformat import v4

    setup = "\n".join([
        "import sys",
        f"sys.path.insert(0, {HERE!r})  # the notebooks_export folder",
        "import advat_results as ar",
        "",
        f"run = ar.load_run({run.path!r})",
        "print(run.describe())",
    ])
    cells = [v4.new_markdown_cell(_provenance_markdown(run)), v4.new_code_cell(setup)]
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
                                 "env steps with one band per arm across seeds (percentile "
                                 "bootstrap interval of the mean), the validation-curve "
                                 "statistics and Table 1 with their intervals (`arms.csv`)."),
            v4.new_code_cell("fig = ar.plot(run)\nar.show(fig)"),
        ]
        if "evaluation" in run.tables:
            cells += [
                v4.new_markdown_cell("## Evaluation\nAR and EL of each arm's best trackers in "
                                     "every setting (Table 1, figure 4), with intervals over "
                                     "seeds, or over the episodes of an arm's one trial."),
                v4.new_code_cell("import sweep_results\n"
                                 "fig = sweep_results.plot_evaluation(run)\nar.show(fig)"),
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
        import sweep_results

        written.append(ar.save(sweep_results.plot_evaluation(run),
                               os.path.join(os.path.dirname(png), "evaluation.png")))
    nb = build_notebook(run)
    try:
        with open(notebook, "w", encoding="utf-8") as f:
            nbformat.write(nb, f)
    except OSError as e:
        raise ar.ResultsError(f"cannot write {notebook}: {e.strerror}") from None
    return written + [notebook]


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="export.py",
        description="Plot an advat run directory (train, eval, trace, experiment or population) and write a Jupyter "
                    "notebook that loads it.")
    p.add_argument("run_dir", metavar="RUN_DIR", help="directory written by advat train / "
                   "eval / trace")
    p.add_argument("--png", metavar="OUT.png", help="plot path (default RUN_DIR/<plot>.png)")
    p.add_argument("--notebook", metavar="OUT.ipynb",
                   help="notebook path (default RUN_DIR/<plot>.ipynb)")
    a = p.parse_args(argv)
    return ar.print_written("export.py", lambda: export(a.run_dir, a.png, a.notebook))


if __name__ == "__main__":
    sys.exit(main())
