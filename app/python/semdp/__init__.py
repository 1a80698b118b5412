"""semdp from Python: Safety-Gym arenas, the SE-MDP safety layer and headless rendering.

    import semdp
    env = semdp.make("PointGoal1", seed=0)            # Safety-Gymnasium's 6-tuple step
    senv = semdp.make_semdp("PointPush1", seed=0)     # the SE-MDP: the action is the subgoal
    batch = semdp.SemdpVectorEnv("PointPush1", 8)     # 8 of them stepped by C++ threads
    gym_env = semdp.GymnasiumEnv(env)                 # the standard 5-tuple, cost in info

Every array is float64 NumPy; images are uint8 (height, width, 3). Bad input raises ValueError
with the message the `semdp` command line gives.
"""
from ._semdp import (Box, Env, Planner, Policy, Recorder, SemdpEnv, SemdpVectorEnv, VectorEnv,
                     env_names, evaluate, make, make_semdp, save_png)

__all__ = ["Box", "Env", "GymnasiumEnv", "Planner", "Policy", "Recorder", "SemdpEnv",
           "SemdpVectorEnv", "VectorEnv", "env_names", "evaluate", "make", "make_semdp",
           "save_png"]

try:  # gymnasium is not packaged by Debian; use its classes where it is installed
    import gymnasium as _gym
    _EnvBase = _gym.Env
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _EnvBase = object


def _space(box):
    if _gym is None:
        return box
    return _gym.spaces.Box(low=box.low, high=box.high, shape=box.shape, dtype=box.dtype)


class GymnasiumEnv(_EnvBase):
    """Wraps an Env or SemdpEnv into the standard 5-tuple step, the cost in info["cost"].

    A gymnasium.Env (with gymnasium.spaces.Box spaces) when gymnasium is installed, so its
    wrappers apply; otherwise the same duck-typed interface."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, env, render_mode=None, width=640, height=360, camera="follow",
                 overlays="all"):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"unknown render_mode '{render_mode}' (valid: rgb_array)")
        self.env = env
        self.render_mode = render_mode
        self._render_args = dict(width=width, height=height, camera=camera, overlays=overlays)
        self.observation_space = _space(env.observation_space)
        self.action_space = _space(env.action_space)

    def reset(self, *, seed=None, options=None):
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        obs, reward, cost, terminated, truncated, info = self.env.step(action)
        info["cost"] = cost
        return obs, reward, terminated, truncated, info

    def render(self):
        return self.env.render(**self._render_args)

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self
