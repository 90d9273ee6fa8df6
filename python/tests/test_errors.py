"""User errors surface as advat.Error with the CLI's one-line message (file:line:col for
YAML), and wrong calls from Python as ValueError."""

import os

import numpy as np
import pytest

import advat
from conftest import GRID, ROOT


def test_error_is_an_exception_class():
    assert issubclass(advat.Error, Exception)


def test_unknown_key_names_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("world:\n  name: gridworld\n  mapp: block\nreward:\n  name: pzr\n"
                   "tracker:\n  policy: oracle\ntarget:\n  policy: ram\n")
    with pytest.raises(advat.Error) as e:
        advat.parallel_env(str(bad))
    msg = str(e.value)
    assert msg.startswith(f"{bad}:3:3: ")
    assert "mapp" in msg and "map" in msg


def test_bad_yaml_and_missing_file(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("world: [gridworld\n")
    with pytest.raises(advat.Error, match=str(broken)):
        advat.single_agent_env(str(broken))
    with pytest.raises(advat.Error, match="nope.yaml"):
        advat.parallel_env(str(tmp_path / "nope.yaml"))


def test_bad_override_names_the_command_line():
    with pytest.raises(advat.Error, match="command line 'episode.max_steps=-3'"):
        advat.parallel_env(GRID, ["episode.max_steps=-3"])


def test_load_plugin_missing_file(tmp_path):
    with pytest.raises(advat.Error, match="missing.so"):
        advat.load_plugin(str(tmp_path / "missing.so"))


def test_bad_actions_and_agents():
    env = advat.parallel_env(GRID)
    with pytest.raises(advat.Error, match="reset"):
        env.step({"tracker": 0, "target": 0})
    env.reset(seed=1)
    with pytest.raises(ValueError, match="tracker action 9"):
        env.step({"tracker": 9, "target": 0})
    with pytest.raises(ValueError, match="missing"):
        env.step({"tracker": 0})
    with pytest.raises(ValueError):
        advat.single_agent_env(GRID, role="referee")
    with pytest.raises(ValueError, match="agents are"):
        env._env.observation("referee")


def test_vector_env_bad_arguments():
    with pytest.raises(advat.Error, match="num_envs"):
        advat.vector_env(GRID, 0)
    v = advat.vector_env(GRID, 2, 1)
    v.reset(seed=1)
    with pytest.raises(advat.Error, match="env 1's target action 4"):
        v.step(np.array([[0, 0], [0, 4]]))
    with pytest.raises(ValueError, match="expected 4 actions"):
        v.step(np.zeros(3, np.int64))


def test_load_plugin_makes_its_names_usable(tmp_path):
    # tests/plugin's sample plugin links nothing of advat: it needs the core's symbols from
    # the process, as in the CLI.
    plugin = os.environ.get("ADVAT_SAMPLE_PLUGIN") or str(
        ROOT / "build" / "tests" / "plugin" / "plugins" / "libadvat_sample_plugin.so")
    advat.load_plugin(plugin)
    advat.load_plugin(plugin)  # a second load is a no-op
    env = advat.single_agent_env(GRID, "tracker", ["reward.name=sample_constant",
                                                   "reward.value=-0.25"])
    env.reset(seed=1)
    _, reward, *_ = env.step(0)
    assert reward == -0.25
