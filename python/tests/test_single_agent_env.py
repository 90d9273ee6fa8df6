"""SingleAgentEnv: the Gymnasium reset/step 5-tuple for one learner against its scenario
opponent."""

import numpy as np
import pytest

import advat
from conftest import GRID_RAM, ROOT


def test_gymnasium_api_tracker():
    env = advat.single_agent_env(GRID_RAM, "tracker", ["episode.max_steps=50"])
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs) and "distance" in info
    n, done = 0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
        assert isinstance(reward, float) and -1.0 <= reward <= 1.0
        done = terminated or truncated
        n += 1
    assert n <= 50 and (n == 50) == truncated


def test_learning_target_sees_the_trackers_coming_action():
    env = advat.single_agent_env(GRID_RAM, "target", ["tracker.policy=oracle"])
    obs, info = env.reset(seed=1)
    assert env.action_space.contains(info["tracker_action"])
    assert info["tracker_observation"].shape == env.spec_dict["tracker"]["observation_shape"]
    for _ in range(5):
        coming = info["tracker_action"]
        obs, reward, terminated, truncated, info = env.step(0)
        assert info["actions"]["tracker"] == coming
    assert isinstance(reward, float)


def test_same_seed_same_episode():
    def run():
        env = advat.single_agent_env(GRID_RAM)
        rng = np.random.default_rng(5)
        obs, _ = env.reset(seed=9)
        out = [obs.tobytes()]
        done = False
        while not done:
            obs, r, terminated, truncated, _ = env.step(int(rng.integers(4)))
            out.append((obs.tobytes(), r))
            done = terminated or truncated
        return out
    assert run() == run()


def test_training_scenario_without_checkpoint():
    # The learner's scenario policy (a3c, no checkpoint yet) is not needed from Python.
    train = str(ROOT / "scenarios" / "grid_block_train_ram.yaml")
    env = advat.single_agent_env(train, "tracker")
    assert "policy: a3c" in env.resolved_yaml
    env.reset(seed=1)
    _, _, _, _, info = env.step(0)
    assert info["actions"]["tracker"] == 0
    with pytest.raises(ValueError, match="played from Python"):
        env._env.act("tracker")
    both = advat.parallel_env(str(ROOT / "scenarios" / "grid_block_advat.yaml"))
    both.reset(seed=1)
    both.step({"tracker": 1, "target": 2})
    vec = advat.vector_env(train, 2, role="tracker")
    vec.reset(seed=1)
    vec.step(np.zeros(2, np.int64))
    with pytest.raises(advat.Error, match="no checkpoint"):
        advat.single_agent_env(train, "target")  # the a3c tracker would have to play
