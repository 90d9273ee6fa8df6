"""`cmake --install --component python` gives a package that imports and runs on its own
(its libadvat.so beside the extension, found through the $ORIGIN RPATH)."""

import os
import subprocess
import sys

import pytest

from conftest import GRID, ROOT


def test_installed_package_imports_without_the_build_tree(tmp_path):
    build = os.environ.get("ADVAT_BUILD_DIR") or str(ROOT / "build")
    site = os.environ.get("ADVAT_PYTHON_INSTALL_DIR")
    if not site:
        pytest.fail("run from ctest, which sets ADVAT_PYTHON_INSTALL_DIR")
    subprocess.run(["cmake", "--install", build, "--component", "python"], check=True,
                   capture_output=True, env=dict(os.environ, DESTDIR=str(tmp_path)))
    installed = str(tmp_path) + site
    code = ("import advat, sys; assert advat.__file__.startswith(sys.argv[1]), advat.__file__; "
            "env = advat.parallel_env(sys.argv[2]); env.reset(seed=1); "
            "print(env.step({'tracker': 0, 'target': 0})[1]['tracker']); "
            "print(advat.nash(sys.argv[3])['value'])")  # the lab library and advat/lab.py too
    game = tmp_path / "game.csv"
    game.write_text("tracker,target,ar_mean\nA,X,1\nA,Y,3\nB,X,2\nB,Y,0\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = installed
    out = subprocess.run([sys.executable, "-c", code, installed, GRID, str(game)], check=True,
                         capture_output=True, text=True, env=env, cwd=tmp_path).stdout.split()
    assert -1.0 <= float(out[0]) <= 1.0
    assert abs(float(out[1]) - 1.5) < 1e-9  # [[1, 3], [2, 0]]: x = (1/2, 1/2), value 3/2
