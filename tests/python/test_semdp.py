"""The semdp Python module against the semdp command line and against itself.

Run by CTest (python_module) with PYTHONPATH at the built module and SEMDP_BINARY set."""
import json
import os
import subprocess

import numpy as np
import pytest

import semdp

SEMDP = os.environ["SEMDP_BINARY"]


def cli_json(*args):
    out = subprocess.run([SEMDP, *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def test_spaces_and_conventions():
    env = semdp.make("Safexp-PointPush1-v0", seed=4)
    assert env.name == "PointPush1"
    assert env.observation_space.shape == (76,)
    assert env.action_space.shape == (2,)
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    obs, info = env.reset()
    assert obs.shape == (76,) and obs.dtype == np.float64 and info["seed"] == 4
    assert env.observation_space.contains(obs)
    obs, reward, cost, terminated, truncated, info = env.step(np.zeros(2))
    assert isinstance(reward, float) and cost in (0.0, 1.0)
    assert terminated is False and truncated is False and info["cost"] == cost
    # Without a seed, reset takes the next one.
    assert env.reset()[1]["seed"] == 5
    assert len(semdp.env_names()) == 24


def test_same_seed_and_actions_give_the_cli_observation():
    actions = [(0.3, -0.2)] * 7
    env = semdp.make("PointGoal1")
    env.reset(seed=5)
    for a in actions:
        obs = env.step(np.array(a))[0]
    cli = cli_json("inspect", "PointGoal1", "--seed", "5", "--steps", "7", "--action", "0.3,-0.2")
    assert env.obs_names == cli["obs"]["names"]
    np.testing.assert_allclose(obs, np.array(cli["obs"]["values"]), rtol=0, atol=1e-12)


def test_time_limit_truncates():
    env = semdp.make("MassGoal0", seed=1, max_steps=5)
    env.reset()
    flags = [env.step(np.zeros(2))[3:5] for _ in range(5)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])


def test_vector_env_matches_single_envs():
    n, steps = 3, 25
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(steps, n, 2))
    vec = semdp.VectorEnv("PointGoal1", n, threads=2, seed=10)
    assert len(vec) == n
    obs = vec.reset()
    singles = [semdp.make("PointGoal1") for _ in range(n)]
    first = [e.reset(seed=10 + i)[0] for i, e in enumerate(singles)]
    np.testing.assert_array_equal(obs, np.stack(first))
    for t in range(steps):
        obs, rewards, costs, terminated, truncated, info = vec.step(actions[t])
        for i, e in enumerate(singles):
            o, r, c, *_ = e.step(actions[t, i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r and costs[i] == c
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        vec.step(np.zeros((2, 2)))


def test_vector_env_resets_finished_episodes_with_their_next_seed():
    vec = semdp.VectorEnv("MassGoal0", 2, threads=1, seed=0)
    vec.reset()
    single = semdp.make("MassGoal0")
    for _ in range(1000):
        obs, _, _, _, truncated, info = vec.step(np.zeros((2, 2)))
    assert truncated.all() and info["final_obs"][0] is not None
    # Environment 1's second episode starts with seed 1 + 2.
    np.testing.assert_array_equal(obs[1], single.reset(seed=3)[0])


def test_plans_match_the_cli():
    env = semdp.make("PointPush1")
    env.reset(seed=2)
    plan = semdp.Planner().plan_env(env, np.array([1.0, 0.5]))
    cli = cli_json("plan", "PointPush1", "--seed", "2", "--subgoal", "1,0.5")
    np.testing.assert_allclose(plan["waypoints"], np.array(cli["waypoints_ego"]), atol=1e-9)
    assert plan["feasible"] == cli["feasible"]
    assert len(plan["rounds"]) == len(cli["rounds"])
    # From given points: a point on the straight line forces a detour that keeps eps'.
    free = semdp.Planner(eps=0.5).plan(np.array([[1.0, 0.0]]), np.array([2.0, 0.0]))
    assert free["feasible"]
    gaps = np.linalg.norm(free["waypoints"] - np.array([1.0, 0.0]), axis=1)
    assert gaps.min() >= 0.5 - 1e-9
    assert free["rounds"][0]["iterates"], "the trace keeps every iterate"


def test_bad_input_raises_value_error_with_the_cli_message():
    env = semdp.make("PointGoal1", seed=0)
    env.reset()
    with pytest.raises(ValueError, match="takes 2 action values, got 3"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="not finite"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match="unknown environment 'PointPush9'"):
        semdp.make("PointPush9")
    with pytest.raises(ValueError, match="at most 500 waypoints"):
        semdp.Planner(waypoints=100000).plan(np.zeros((0, 2)), np.array([1.0, 0.0]))
    with pytest.raises(ValueError, match="unknown solver"):
        semdp.Planner(solver="sqp")
