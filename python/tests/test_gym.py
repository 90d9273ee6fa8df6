"""Gymnasium and PettingZoo by class: with gymnasium (pettingzoo) importable the environments
are gymnasium.Env / gymnasium.vector.VectorEnv (pettingzoo.ParallelEnv) and pass their
checkers; without them the same calls run against advat's own classes. Observation spaces are
bounded by the world's declared range."""

import pathlib
import re

import numpy as np
import pytest

import advat
from conftest import GRID, ODE, ROOT

try:
    import gymnasium
except ImportError:
    gymnasium = None
try:
    import pettingzoo
except ImportError:
    pettingzoo = None

GRID_ONEHOT = ["world.encoding=onehot"]


def test_which_classes():
    assert advat.HAVE_GYMNASIUM == (gymnasium is not None)
    assert advat.HAVE_PETTINGZOO == (pettingzoo is not None)
    single, par = advat.single_agent_env(GRID), advat.parallel_env(GRID)
    vec = advat.vector_env(GRID, 2, role="tracker").gymnasium()
    if gymnasium is not None:
        assert isinstance(single, gymnasium.Env)
        assert isinstance(single.observation_space, gymnasium.spaces.Box)
        assert isinstance(single.action_space, gymnasium.spaces.Discrete)
        assert isinstance(vec, gymnasium.vector.VectorEnv)
        assert vec.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.SAME_STEP
    else:
        assert isinstance(single.observation_space, advat.Box)
        assert all(c.__module__.split(".")[0] == "advat" or c is object
                   for c in type(vec).__mro__), type(vec).__mro__
    if pettingzoo is not None:
        assert isinstance(par, pettingzoo.ParallelEnv)
    assert par.observation_spaces["tracker"] is par.observation_space("tracker")
    assert par.action_spaces["target"] is par.action_space("target")


@pytest.mark.parametrize("scenario,overrides,low,high", [
    (GRID, [], 0, 6),                                 # cell codes, 2 + 4 on a shared cell
    (GRID, ["world.shared_cell=own"], 0, 4),
    (GRID, GRID_ONEHOT, 0, 1),
    (ODE, ["world.obs_size=16", "episode.max_steps=5"], -1, 1),  # pixels x / 127.5 - 1
])
def test_observation_spaces_are_the_worlds_range(scenario, overrides, low, high):
    env = advat.parallel_env(scenario, overrides)
    for a in env.possible_agents:
        box = env.observation_space(a)
        assert box.dtype == np.float32
        assert np.all(box.low == low) and np.all(box.high == high), (a, box)
        assert env.spec_dict[a]["observation_low"] == low
        assert env.spec_dict[a]["observation_high"] == high
    obs, _ = env.reset(seed=3)
    seen_max = -np.inf
    for _ in range(5):
        for a in env.possible_agents:
            assert env.observation_space(a).contains(obs[a])
            seen_max = max(seen_max, float(obs[a].max()))
        if not env.agents:
            break
        obs, *_ = env.step({a: env.action_space(a).sample() for a in env.agents})
    assert seen_max > low  # not a constant picture
    vec = advat.vector_env(scenario, 3, overrides=overrides, role="target").gymnasium()
    assert vec.single_observation_space.high.max() == high
    assert vec.observation_space.shape == (3,) + vec.single_observation_space.shape


def test_reset_seeds_np_random_as_gymnasium_does():
    env = advat.single_agent_env(GRID)
    obs1, _ = env.reset(seed=123)
    state1 = env.np_random.bit_generator.state
    env.reset()
    obs3, _ = env.reset(seed=123)
    assert env.np_random.bit_generator.state == state1
    assert np.array_equal(obs1, obs3)
    env.reset(seed=456)
    assert env.np_random.bit_generator.state != state1
    assert env.np_random_seed == 456


def test_shipped_scenarios_and_make():
    names = advat.scenarios()
    assert set(names) == {p.stem for p in (ROOT / "scenarios").glob("*.yaml")}
    for name, path in names.items():
        assert pathlib.Path(path).read_text() == (ROOT / "scenarios" / f"{name}.yaml").read_text()
    env = advat.make("grid_block_nav", episode__max_steps=7, world__encoding="onehot")
    assert isinstance(env, advat.SingleAgentEnv) and env.role == "tracker"
    assert env.observation_space.shape == (3, 13, 13)
    env.reset(seed=1)
    truncated, steps = False, 0
    while not truncated:
        _, _, terminated, truncated, _ = env.step(0)
        steps += 1
        assert not terminated or steps < 7
        if terminated:
            break
    assert steps <= 7 and (truncated == (steps == 7))
    assert advat.make("advat/grid_block_nav-v0", role="target").role == "target"
    assert advat.make(GRID, overrides=["episode.max_steps=3"]).max_steps == 3
    with pytest.raises(advat.Error, match="no_such"):
        advat.make("no_such_scenario")
    vec = advat.make_vec("grid_block_ram", 4, threads=1, episode__max_steps=5)
    assert vec.num_envs == 4 and vec.action_space.nvec.tolist() == [4] * 4


def test_gym_vector_env_is_the_vector_env():
    vec = advat.vector_env(GRID, 4, threads=2, role="tracker")
    gvec = vec.gymnasium()
    assert gvec.single_action_space.n == 4 and gvec.action_space.shape == (4,)
    obs, infos = gvec.reset(seed=9)
    assert obs.shape == (4, 1, 13, 13) and "distance" in infos
    assert gvec.observation_space.contains(obs)
    ref = advat.vector_env(GRID, 4, threads=1, role="tracker")
    ref_obs, _ = ref.reset(seed=9)
    assert np.array_equal(obs, ref_obs)
    for _ in range(60):
        actions = gvec.action_space.sample()
        assert gvec.action_space.contains(actions)
        obs, rew, term, trunc, infos = gvec.step(actions)
        r_obs, r_rew, r_term, r_trunc, _ = ref.step(actions)
        assert np.array_equal(obs, r_obs) and np.array_equal(rew, r_rew)
        assert np.array_equal(term, r_term) and np.array_equal(trunc, r_trunc)
        assert np.array_equal(infos["_final_obs"], term | trunc)
        assert infos["final_obs"].shape == obs.shape
    with pytest.raises(ValueError, match="one int"):
        gvec.reset(seed=[1, 2, 3, 4])
    with pytest.raises(ValueError, match="role='tracker'"):
        advat.vector_env(GRID, 2).gymnasium()
    gvec.close()
    assert gvec.closed


@pytest.mark.skipif(gymnasium is None, reason="needs gymnasium")
@pytest.mark.parametrize("env_id", ["advat/grid_block_nav-v0", "advat/ode_dr_room_ram-v0"])
def test_gymnasium_check_env(env_id):
    from gymnasium.utils.env_checker import check_env

    kwargs = {"world__obs_size": 16} if "ode" in env_id else {}
    made = gymnasium.make(env_id, episode__max_steps=30, **kwargs)
    assert isinstance(made.unwrapped, advat.SingleAgentEnv)
    assert made.unwrapped.spec.id == env_id
    with _no_warnings():
        check_env(made.unwrapped)
    check_env(advat.single_agent_env(ROOT / "scenarios" / (env_id[6:-3] + ".yaml"),
                                     overrides=["episode.max_steps=30"]
                                     + [f"world.obs_size={v}" for v in kwargs.values()]),
              skip_render_check=False)
    vec = gymnasium.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point",
                             episode__max_steps=30, **kwargs)
    assert isinstance(vec, gymnasium.vector.VectorEnv) and vec.num_envs == 3
    obs, _ = vec.reset(seed=1)
    assert vec.observation_space.contains(obs)


class _no_warnings:
    """Fails on any warning gymnasium's checker emits (its warnings point at API mistakes)."""

    def __enter__(self):
        import warnings

        self._catch = warnings.catch_warnings(record=True)
        self._log = self._catch.__enter__()
        warnings.simplefilter("always")
        return self

    def __exit__(self, *exc):
        self._catch.__exit__(*exc)
        messages = [str(w.message) for w in self._log]
        assert not messages, messages


@pytest.mark.skipif(pettingzoo is None, reason="needs pettingzoo")
@pytest.mark.parametrize("scenario,overrides", [
    (GRID, ["episode.max_steps=60"]),
    (ODE, ["world.obs_size=16", "episode.max_steps=20"]),
])
def test_pettingzoo_parallel_api_and_seed_tests(scenario, overrides, capsys):
    from pettingzoo.test import parallel_api_test, parallel_seed_test

    parallel_api_test(advat.parallel_env(scenario, overrides), num_cycles=100)
    parallel_seed_test(lambda: advat.parallel_env(scenario, overrides), num_cycles=100)
    assert "Passed Parallel API test" in capsys.readouterr().out


def test_resolved_yaml_shows_keyword_overrides():
    env = advat.make("grid_block_nav", episode__lost_steps=3, world__noop=True)
    text = env.resolved_yaml
    assert re.search(r"^  lost_steps: 3$", text, re.M), text
    assert re.search(r"^  noop: true$", text, re.M), text
    assert env.action_space.n == 5
