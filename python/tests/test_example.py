"""The training example runs and reports its progress (a smoke run of a few seconds; that
the return rises over a minute is shown in docs/python.md, not asserted here)."""

import os
import subprocess
import sys

from conftest import ROOT


def test_pg_tracker_runs():
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "pg_tracker.py"),
                          "--seconds", "3", "--num-envs", "8"], check=True, capture_output=True,
                         text=True, env=dict(os.environ)).stdout.splitlines()
    assert out[0].split() == ["seconds", "updates", "reward/step", "episode", "return"]
    last = out[-1].split()
    assert float(last[0]) >= 3 and int(last[1]) > 0
    assert -1.0 <= float(last[2]) <= 1.0
