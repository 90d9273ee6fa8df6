"""The environment classes: ParallelEnv (PettingZoo parallel API, both agents from Python),
SingleAgentEnv (Gymnasium API, the other agent played by its scenario policy), VectorEnv
(num_envs matches stepped in C++ threads into preallocated numpy arrays) and GymVectorEnv
(one role of a VectorEnv as a Gymnasium vector environment). When gymnasium is importable
SingleAgentEnv is a gymnasium.Env and GymVectorEnv a gymnasium.vector.VectorEnv; when
pettingzoo is, ParallelEnv is a pettingzoo.ParallelEnv. Without them the classes behave the
same on their own.

Seeding follows the CLI: reset(seed=S, options={"episode": N}) starts episode N of
`advat eval --seed S` (so it replays `advat trace --seed S --episode N`); a reset without a
seed starts the next episode of the same series. The first series is seed 1, the CLI's
default."""

import numpy as np

from . import _advat
from .spaces import Box, Discrete, MultiDiscrete

try:  # pragma: no cover - depends on the machine
    import gymnasium
    from gymnasium.vector import AutoresetMode

    _EnvBase, _VectorEnvBase = gymnasium.Env, gymnasium.vector.VectorEnv
    _SAME_STEP = AutoresetMode.SAME_STEP
except ImportError:
    _EnvBase = _VectorEnvBase = object
    _SAME_STEP = "same-step"
try:  # pragma: no cover - depends on the machine
    import pettingzoo

    _ParallelEnvBase = pettingzoo.ParallelEnv
    HAVE_PETTINGZOO = True
except ImportError:
    _ParallelEnvBase = object
    HAVE_PETTINGZOO = False

_advat.Error.__module__ = "advat"  # shown as advat.Error in tracebacks

AGENTS = ("tracker", "target")
_METADATA = {"name": "advat_v0", "render_modes": ["rgb_array"], "render_fps": 10,
             "is_parallelizable": True}


def _observation_space(role_spec, batch=()):
    # The world's declared value range (WorldSpec::observation_range); +-inf if it has none.
    return Box(role_spec["observation_low"], role_spec["observation_high"],
               tuple(batch) + tuple(role_spec["observation_shape"]), np.float32)


def _spaces(spec):
    obs = {a: _observation_space(spec[a]) for a in AGENTS}
    act = {a: Discrete(spec[a]["num_actions"]) for a in AGENTS}
    return obs, act


def _check_action(space, agent, action):
    if not space.contains(action):
        raise ValueError(f"{agent} action {action!r} is not in {space}")
    return int(action)


class _CallerRandom:
    """The numpy Generator Gymnasium gives an env for the caller's own randomness
    (gymnasium.Env.np_random, VectorEnv.np_random): seeded by reset(seed=S), else drawn
    from fresh entropy on first use; and `unwrapped`, the env itself. The subclass sets
    self._np_random, self._np_random_seed = None, None in __init__ and both in reset(seed)."""

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    @property
    def np_random_seed(self):
        return -1 if self._np_random_seed is None else self._np_random_seed

    @property
    def unwrapped(self):
        return self


class _MatchEnv(_CallerRandom):
    """What ParallelEnv and SingleAgentEnv share: the scenario, seeding, infos, pictures."""

    metadata = _METADATA

    def __init__(self, scenario, overrides, render_mode, python_roles):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: advat renders 'rgb_array' only")
        self._env = _advat._Env(str(scenario), [str(o) for o in overrides], list(python_roles))
        self.spec_dict = self._env.spec
        self._observation_spaces, self._action_spaces = _spaces(self.spec_dict)
        self.render_mode = render_mode
        self.max_steps = self._env.max_steps
        self.seed_base, self.episode = 1, -1
        self._np_random, self._np_random_seed = None, None

    @property
    def resolved_yaml(self):
        """The scenario with every parameter resolved, as `advat` writes resolved.yaml."""
        return self._env.resolved_yaml

    def _start_episode(self, seed, options):
        episode = (options or {}).get("episode")
        if seed is not None:
            self.seed_base, self.episode = int(seed), -1
            # What gymnasium.Env.reset(seed) does (the episodes do not use it).
            self._np_random, self._np_random_seed = np.random.default_rng(int(seed)), int(seed)
            for i, a in enumerate(AGENTS):
                self._action_spaces[a].seed(_advat.derive_seed(self.seed_base, 1000 + i))
        self.episode = int(episode) if episode is not None else self.episode + 1
        self._env.reset(_advat.derive_seed(self.seed_base, self.episode))

    def _info(self):
        rho, theta, visible, lost = self._env.relation()
        return {"distance": rho, "angle": theta, "visible": visible, "lost_steps": lost,
                "episode": self.episode}

    def render(self, view=None):
        """An RGB uint8 array (height, width, 3). view: "top_down" (the map with the tracker
        blue and the target red), "tracker" or "target" (what that agent sees, in worlds that
        draw it: odeworld's camera, gridworld's window); default: the tracker's view in 3D
        worlds that have one, else the map."""
        if self.render_mode is None:
            return None
        if view is None:
            first_person = self._env.has_view and self.spec_dict["family"] == "physics3d"
            view = "tracker" if first_person else "top_down"
        if view == "top_down":
            return self._env.top_down()
        return self._env.view(view)

    def close(self):
        pass


class ParallelEnv(_MatchEnv, _ParallelEnvBase):
    """Both agents act every step (PettingZoo ParallelEnv). The episode ends for both agents
    at once: terminated when the target was lost for lost_steps steps, truncated at
    max_steps; afterwards `agents` is empty until the next reset()."""

    possible_agents = list(AGENTS)

    def __init__(self, scenario, overrides=(), render_mode="rgb_array"):
        super().__init__(scenario, overrides, render_mode, AGENTS)
        self.agents = []
        self.observation_spaces, self.action_spaces = self._observation_spaces, self._action_spaces

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def observation_space(self, agent):
        return self._observation_spaces[agent]

    def action_space(self, agent):
        return self._action_spaces[agent]

    def _observations(self):
        return {a: self._env.observation(a) for a in AGENTS}

    def reset(self, seed=None, options=None):
        self._start_episode(seed, options)
        self.agents = list(AGENTS)
        info = self._info()
        return self._observations(), {a: dict(info) for a in AGENTS}

    def step(self, actions):
        if not self.agents:
            raise _advat.Error("the episode is over (or not started): call reset() first")
        missing = [a for a in AGENTS if a not in actions]
        if missing:
            raise ValueError(f"step() needs an action for every agent; missing: {missing}")
        a = [_check_action(self._action_spaces[ag], ag, actions[ag]) for ag in AGENTS]
        _, r_tracker, r_target, _, _, _, _, terminated, truncated = self._env.step(a[0], a[1])
        observations = self._observations()
        info = self._info()
        rewards = {"tracker": r_tracker, "target": r_target}
        terminations = {ag: terminated for ag in AGENTS}
        truncations = {ag: truncated for ag in AGENTS}
        infos = {ag: dict(info) for ag in AGENTS}
        if terminated or truncated:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def state(self):
        raise NotImplementedError("advat worlds expose no global state array; use render()")


class SingleAgentEnv(_MatchEnv, _EnvBase):
    """One learning agent (Gymnasium Env); the other plays its scenario policy (Ram, Nav,
    oracle or a checkpoint). A learning target is tracker-aware: info["tracker_action"] and
    info["tracker_observation"] are what the tracker does and sees in the coming step."""

    spec = None  # gymnasium.make sets its EnvSpec here

    def __init__(self, scenario, role="tracker", overrides=(), render_mode="rgb_array"):
        if role not in AGENTS:
            raise ValueError(f"role {role!r}: the roles are 'tracker' and 'target'")
        super().__init__(scenario, overrides, render_mode, [role])
        self.role = role
        self.observation_space = self._observation_spaces[role]
        self.action_space = self._action_spaces[role]
        self._tracker_action = None

    def _step_info(self):
        info = self._info()
        if self.role == "target" and not self._env.done:
            # The tracker acts first; its choice for the coming step is fixed now.
            self._tracker_action = self._env.act("tracker")
            info["tracker_action"] = self._tracker_action
            info["tracker_observation"] = self._env.observation("tracker")
        return info

    def reset(self, seed=None, options=None):
        self._start_episode(seed, options)
        return self._env.observation(self.role), self._step_info()

    def step(self, action):
        action = _check_action(self.action_space, self.role, action)
        if self.role == "tracker":
            tracker, target = action, self._env.act("target", action)
        else:
            tracker, target = self._tracker_action, action
        _, r_tracker, r_target, _, _, _, _, terminated, truncated = self._env.step(tracker, target)
        info = self._step_info()
        info["actions"] = {"tracker": tracker, "target": target}
        reward = r_tracker if self.role == "tracker" else r_target
        return self._env.observation(self.role), reward, terminated, truncated, info


class VectorEnv:
    """num_envs matches of one scenario, stepped in `threads` C++ threads (None: one per 128
    envs, at most one per core) with the GIL released; Python threads sharing one VectorEnv
    take turns in step() and reset(). Env i plays episodes i, i + num_envs, ... of `advat eval --seed S` and resets
    itself when an episode ends: at such a step the flags and reward are the ended episode's
    and the observation is the new episode's first (infos["episode_return"] and
    ["episode_length"] hold the ended episode's totals there, infos["final_obs"] its last
    observation: a dict by agent when role is None; rows are valid where the bool array
    infos["_final_obs"] is True, the others hold stale values).

    Every array returned by reset() and step() is a view of a buffer that the next step
    overwrites; copy what you keep."""

    metadata = _METADATA

    def __init__(self, scenario, num_envs, threads=None, overrides=(), role=None):
        if role not in (None,) + AGENTS:
            raise ValueError(f"role {role!r}: None (both agents), 'tracker' or 'target'")
        threads = 0 if threads is None else int(threads)
        if threads < 1 and threads != 0:
            raise ValueError(f"threads {threads}: at least 1, or None to choose by num_envs")
        self._v = _advat._VectorEnv(str(scenario), int(num_envs), threads,
                                    [str(o) for o in overrides], role or "both")
        self.num_envs, self.threads, self.role = self._v.num_envs, self._v.threads, role
        self.spec_dict = self._v.spec
        self._observation_spaces, self._action_spaces = _spaces(self.spec_dict)
        b = self._v.buffers()
        self._buffers = b
        self._infos = {k: b[k] for k in ("distance", "angle", "visible", "lost_steps", "t",
                                         "episode_return", "episode_length")}
        # Same-step auto-reset keeps each ended episode's last observation apart, under
        # Gymnasium's names: "final_obs", valid where the mask "_final_obs" is True.
        self._ended = np.zeros(self.num_envs, dtype=bool)
        self._infos["_final_obs"] = self._ended
        if role is None:
            self._obs = {a: b[a] for a in AGENTS}
            self._rewards = {"tracker": b["reward"][:, 0], "target": b["reward"][:, 1]}
            self._infos["final_obs"] = {a: b["final_" + a] for a in AGENTS}
        else:
            self._obs = b[role]
            self._infos["final_obs"] = b["final_" + role]
            self._rewards = b["reward"][:, AGENTS.index(role)]
            if role == "target":
                self._infos["tracker_action"] = b["tracker_action"]
                self._infos["tracker_observation"] = b["tracker"]
        self._seed = 1

    def observation_space(self, agent):
        return self._observation_spaces[agent]

    def action_space(self, agent):
        return self._action_spaces[agent]

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._seed = int(seed)
        self._v.reset(self._seed)
        self._ended.fill(False)
        return self._obs, self._infos

    def step(self, actions):
        """actions: role=None: an int array (num_envs, 2) of (tracker, target) or a dict
        {"tracker": array, "target": array}; else an int array (num_envs,)."""
        if isinstance(actions, dict):
            actions = np.stack([np.asarray(actions[a]) for a in AGENTS], axis=1)
        self._v.step(actions)
        b = self._buffers
        np.logical_or(b["terminated"], b["truncated"], out=self._ended)
        return self._obs, self._rewards, b["terminated"], b["truncated"], self._infos

    def gymnasium(self):
        """This vector env's learning role as a Gymnasium vector environment (GymVectorEnv),
        sharing its buffers."""
        return GymVectorEnv(self)

    def close(self):
        pass


class GymVectorEnv(_CallerRandom, _VectorEnvBase):
    """The learning role of a VectorEnv (role "tracker" or "target") with the
    gymnasium.vector.VectorEnv API: batched observation_space and action_space, the
    single_* spaces of one env, reset(seed=, options=) and step(actions) with the same
    arrays as VectorEnv (views the next step overwrites). Auto-reset is "same step"
    (metadata["autoreset_mode"]): where an episode ends the flags and reward are the ended
    episode's and the observation is the next one's first; the ended episode's last
    observation is infos["final_obs"] (num_envs rows, valid where the mask
    infos["_final_obs"] is True, as Gymnasium names them; rows outside the mask hold stale
    values where Gymnasium's own vector envs hold zeros)."""

    metadata = {"render_modes": [], "autoreset_mode": _SAME_STEP}
    render_mode = None
    spec = None

    def __init__(self, vector_env):
        if vector_env.role is None:
            raise ValueError("a Gymnasium vector env has one learning role: make the "
                             "vector_env with role='tracker' or role='target'")
        self.vector_env = vector_env
        role, n = vector_env.role, vector_env.num_envs
        self.num_envs = n
        self.single_observation_space = vector_env.observation_space(role)
        self.single_action_space = vector_env.action_space(role)
        self.observation_space = _observation_space(vector_env.spec_dict[role], batch=(n,))
        self.action_space = MultiDiscrete([self.single_action_space.n] * n)
        self.closed = False
        self._np_random, self._np_random_seed = None, None

    def reset(self, *, seed=None, options=None):
        """seed: an int, env i then plays episodes i, i + num_envs, ... of that seed's
        series (advat eval --seed); None: the last seed's series again (seed 1 at first)."""
        if seed is not None:
            if not isinstance(seed, (int, np.integer)):
                raise ValueError(f"seed {seed!r}: one int seeds every env (env i plays "
                                 "episode i of its series)")
            self._np_random, self._np_random_seed = np.random.default_rng(int(seed)), int(seed)
        obs, infos = self.vector_env.reset(seed=seed, options=options)
        return obs, dict(infos)

    def step(self, actions):
        obs, rewards, terminations, truncations, infos = self.vector_env.step(
            np.asarray(actions))
        return obs, rewards, terminations, truncations, dict(infos)

    def render(self):
        return None

    def close(self, **kwargs):
        self.closed = True

    def close_extras(self, **kwargs):
        pass

    def __repr__(self):
        return f"GymVectorEnv({self.num_envs} envs, role={self.vector_env.role!r})"
