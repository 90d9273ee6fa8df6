"""ParallelEnv conformance, after PettingZoo's parallel_api_test: agents, spaces containing
the observations, dict keys, termination semantics, seeding determinism."""

import numpy as np
import pytest

import advat
from conftest import GRID, GRID_RAM


def random_episode(env, seed, action_seed, max_steps=None):
    rng = np.random.default_rng(action_seed)
    obs, infos = env.reset(seed=seed)
    steps = [(obs, infos)]
    while env.agents:
        actions = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
        steps.append(env.step(actions))
    return steps


def test_agents_spaces_and_keys():
    env = advat.parallel_env(GRID)
    assert env.possible_agents == ["tracker", "target"]
    assert env.agents == []
    assert env.max_num_agents == 2
    assert env.observation_space("tracker") is env.observation_space("tracker")
    assert env.action_space("target") is env.action_space("target")
    assert env.metadata["render_modes"] == ["rgb_array"]
    assert env.unwrapped is env
    obs, infos = env.reset(seed=3)
    assert env.agents == env.possible_agents and env.num_agents == 2
    assert set(obs) == set(env.agents) == set(infos)
    for a in env.agents:
        space = env.observation_space(a)
        assert obs[a].dtype == np.float32 and obs[a].shape == space.shape
        assert space.contains(obs[a])
        assert env.action_space(a).n == 4  # the grid world's four moves
    for key in ("distance", "angle", "visible", "lost_steps"):
        assert key in infos["tracker"]
    for _ in range(20):
        if not env.agents:
            break
        actions = {a: env.action_space(a).sample() for a in env.agents}
        assert all(env.action_space(a).contains(actions[a]) for a in actions)
        obs, rewards, terms, truncs, infos = env.step(actions)
        for d in (obs, rewards, terms, truncs, infos):
            assert set(d) == {"tracker", "target"}
        for a in obs:
            assert env.observation_space(a).contains(obs[a])
            assert isinstance(rewards[a], float)
            assert isinstance(terms[a], bool) and isinstance(truncs[a], bool)


def test_termination_semantics():
    # Ram walks away from a tracker that stands still: the target is lost and the episode
    # terminates; with a short max_steps and the target standing still it truncates.
    env = advat.parallel_env(GRID_RAM, ["episode.max_steps=300"])
    for seed in range(1, 6):
        steps = random_episode(env, seed, seed)
        *_, (obs, rewards, terms, truncs, infos) = steps
        n = len(steps) - 1
        assert env.agents == []
        assert terms["tracker"] == terms["target"] and truncs["tracker"] == truncs["target"]
        assert terms["tracker"] != truncs["tracker"]  # exactly one kind of end
        if truncs["tracker"]:
            assert n == 300
        else:
            assert n < 300 and infos["tracker"]["lost_steps"] == 10
        for _, _, t, u, _ in steps[1:-1]:
            assert not t["tracker"] and not u["tracker"]
        with pytest.raises(advat.Error, match="reset"):
            env.step({"tracker": 0, "target": 0})

    short = advat.parallel_env(GRID, ["episode.max_steps=7", "episode.lost_steps=1000"])
    steps = random_episode(short, 1, 1)
    assert len(steps) - 1 == 7 and steps[-1][3]["tracker"] and not steps[-1][2]["tracker"]


def flatten(steps):
    out = []
    for s in steps:
        for d in s:
            for a in sorted(d):
                v = d[a]
                out.append(v.tobytes() if isinstance(v, np.ndarray) else repr(v))
    return out


def test_seeding_determinism():
    a = advat.parallel_env(GRID)
    b = advat.parallel_env(GRID)
    assert flatten(random_episode(a, 42, 7)) == flatten(random_episode(b, 42, 7))
    # Another seed: another map and start (the tracker's view of it differs).
    assert not np.array_equal(a.reset(seed=42)[0]["tracker"], b.reset(seed=43)[0]["tracker"])


def test_reset_without_seed_continues_the_series():
    a = advat.parallel_env(GRID)
    b = advat.parallel_env(GRID)
    a.reset(seed=5)
    obs_a, info_a = a.reset()
    obs_b, info_b = b.reset(seed=5, options={"episode": 1})
    assert info_a["tracker"] == info_b["tracker"]
    assert np.array_equal(obs_a["tracker"], obs_b["tracker"])
    assert info_a["tracker"]["episode"] == 1


def test_spaces_sample_and_contains():
    env = advat.parallel_env(GRID)
    env.reset(seed=1)
    box, disc = env.observation_space("tracker"), env.action_space("tracker")
    assert box.contains(box.sample())
    assert not box.contains(np.zeros((1, 2, 3), np.float32))
    assert disc.contains(3) and not disc.contains(4) and not disc.contains(-1)
    assert not disc.contains(1.5)
