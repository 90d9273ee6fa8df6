"""advat from Python: the tracker/target worlds, rewards and scripted opponents of the advat
toolkit as a PettingZoo-style parallel environment, a Gymnasium-style single-agent
environment and a batched vector environment stepped in C++ threads; the experiment layer
(experiment, exploit, crossplay, nash, tune, psro, population, combine, report, load_results) as the
program runs it; advat.results reads and plots the CSV files of run directories. See
docs/python.md."""

import importlib
import importlib.util
import pathlib

# The environments need the compiled extension _advat; advat.results (plots) must not, so
# the names below are imported on first use: `import advat.results` works with the pure-
# Python half alone (the source tree's python/ folder, or <prefix>/lib/advat/python).
_LAZY = {"Error": "._advat", "derive_seed": "._advat", "load_plugin": "._advat",
         "write_video": "._advat",
         "ParallelEnv": ".envs", "SingleAgentEnv": ".envs", "VectorEnv": ".envs",
         "HAVE_GYMNASIUM": ".spaces", "Box": ".spaces", "Discrete": ".spaces",
         "TrainingStopped": "._advat", "experiment": ".lab", "exploit": ".lab",
         "crossplay": ".lab", "nash": ".lab", "tune": ".lab", "psro": ".lab", "population": ".lab",
         "combine": ".lab", "report": ".lab",
         "load_results": ".lab", "find_program": ".lab"}

__all__ = ["Error", "load_plugin", "derive_seed", "parallel_env", "single_agent_env",
           "vector_env", "ParallelEnv", "SingleAgentEnv", "VectorEnv", "Box", "Discrete",
           "HAVE_GYMNASIUM", "TrainingStopped", "experiment", "exploit", "crossplay", "nash",
           "tune", "psro", "population", "combine", "report", "load_results", "find_program",
           "write_video"]


def __getattr__(name):
    if name not in _LAZY:
        raise AttributeError(f"module 'advat' has no attribute '{name}'")
    value = getattr(importlib.import_module(_LAZY[name], __name__), name)
    if name in ("Error", "TrainingStopped"):
        value.__module__ = __name__  # shown as advat.Error in tracebacks (envs.py does too)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))


# The Gymnasium/PettingZoo face (envs.py, spaces.py) and the registered ids (below).
_LAZY.update({"GymVectorEnv": ".envs", "HAVE_PETTINGZOO": ".envs",
              "MultiDiscrete": ".spaces"})
__all__ += ["make", "make_vec", "scenarios", "GymVectorEnv", "MultiDiscrete",
            "HAVE_PETTINGZOO"]


def parallel_env(scenario, overrides=(), render_mode="rgb_array"):
    """Both agents driven from Python (PettingZoo ParallelEnv API)."""
    from .envs import ParallelEnv

    return ParallelEnv(scenario, overrides, render_mode=render_mode)


def single_agent_env(scenario, role="tracker", overrides=(), render_mode="rgb_array"):
    """One learning agent (Gymnasium Env API); the other is played by its scenario policy."""
    from .envs import SingleAgentEnv

    return SingleAgentEnv(scenario, role, overrides, render_mode=render_mode)


def vector_env(scenario, num_envs, threads=None, overrides=(), role=None):
    """num_envs matches stepped in `threads` C++ threads (None: one per 128 envs, at most
    one per core) with auto-reset; role=None: both agents' actions from Python, else only
    that agent's."""
    from .envs import VectorEnv

    return VectorEnv(scenario, num_envs, threads, overrides, role)


# The shipped scenarios, copied into the package (build tree and installations alike).
_SCENARIO_DIR = pathlib.Path(__file__).resolve().parent / "scenarios"


def scenarios():
    """{name: path} of the scenarios shipped with the package (scenarios/*.yaml of the
    source tree); gymnasium's id of `name` is advat/<name>-v0."""
    return {p.stem: str(p) for p in sorted(_SCENARIO_DIR.glob("*.yaml"))}


def _scenario_path(scenario):
    """A YAML path as given, or a shipped scenario by name or gymnasium id."""
    name = str(scenario)
    if name.startswith("advat/") and name.endswith("-v0"):
        name = name[len("advat/"):-len("-v0")]
    return scenarios().get(name, str(scenario))


def _keyword_overrides(params):
    # episode__max_steps=100 -> "episode.max_steps=100", as on the command line.
    def text(v):
        return ("true" if v else "false") if isinstance(v, bool) else str(v)

    return [f"{k.replace('__', '.')}={text(v)}" for k, v in params.items()]


def make(scenario, role="tracker", overrides=(), render_mode="rgb_array", **params):
    """A single_agent_env of a scenario: a YAML path, a shipped scenario's name
    ("grid_block_nav") or its gymnasium id ("advat/grid_block_nav-v0"). `params` are more
    overrides, "__" for the dot: make("grid_block_nav", episode__max_steps=100). The entry
    point of gymnasium.make("advat/NAME-v0", ...)."""
    return single_agent_env(_scenario_path(scenario), role,
                            list(overrides) + _keyword_overrides(params), render_mode)


def make_vec(scenario, num_envs, role="tracker", threads=None, overrides=(), render_mode=None,
             **params):
    """A GymVectorEnv: num_envs copies of make(scenario, role, ...) stepped in C++ threads;
    the vector entry point of gymnasium.make_vec("advat/NAME-v0", num_envs)."""
    if render_mode is not None:
        raise ValueError(f"render_mode {render_mode!r}: advat's vector envs do not render")
    return vector_env(_scenario_path(scenario), num_envs, threads,
                      list(overrides) + _keyword_overrides(params), role).gymnasium()


def _register_with_gymnasium():
    # Only when gymnasium is installed; its registry then knows advat/NAME-v0 after
    # `import advat`. Checked without importing it first: advat.results must not need it.
    if importlib.util.find_spec("gymnasium") is None:
        return
    import gymnasium

    for name, path in scenarios().items():
        env_id = f"advat/{name}-v0"
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point="advat:make", vector_entry_point="advat:make_vec",
                               kwargs={"scenario": path})


_register_with_gymnasium()
