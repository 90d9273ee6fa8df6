"""SingleAgentEnv: the Gymnasium reset/step 5-tuple for one learner against its scenario
opponent."""

import numpy as np

import advat
from conftest import GRID_RAM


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
