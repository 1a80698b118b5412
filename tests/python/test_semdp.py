"""The semdp Python module against the semdp command line and against itself.

Run by CTest (python_module) with PYTHONPATH at the built module and SEMDP_BINARY set."""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time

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


def test_semdp_vector_env_matches_single_semdp_envs():
    # Three SE-MDP environments on two C++ threads step exactly as three make_semdp
    # environments fed the same a' (clipped alike), through an auto-reset: 150-step episodes
    # are 15 high-level steps, so each environment ends one episode and starts its next seed.
    n, steps = 3, 20
    actions = np.random.default_rng(1).uniform(-1.2, 1.2, size=(steps, n, 2))
    vec = semdp.SemdpVectorEnv("PointPush1", n, threads=2, seed=5, max_steps=150)
    assert len(vec) == n and vec.threads == 2 and vec.name == "PointPush1"
    assert vec.follower == "point-analytic"
    obs = vec.reset()
    singles = [semdp.make_semdp("PointPush1", max_steps=150) for _ in range(n)]
    np.testing.assert_array_equal(obs, np.stack([e.reset(seed=5 + i)[0] for i, e in enumerate(singles)]))
    ends = 0
    for t in range(steps):
        obs, rewards, costs, terminated, truncated, info = vec.step(actions[t])
        for i, e in enumerate(singles):
            o, r, c, term, trunc, single_info = e.step(actions[t, i])
            assert rewards[i] == r and costs[i] == c
            assert terminated[i] == term and truncated[i] == trunc
            assert info["env_steps"][i] == single_info["env_steps"]
            assert info["lambda"][i] == single_info["plan"]["lambda"]
            assert info["feasible"][i] == single_info["plan"]["feasible"]
            np.testing.assert_array_equal(vec.plan(i)["waypoints"], single_info["plan"]["waypoints"])
            if trunc:
                ends += 1
                np.testing.assert_array_equal(info["final_obs"][i], o)
                o, _ = e.reset(seed=5 + i + n)  # its next seed
            else:
                assert info["final_obs"][i] is None
            np.testing.assert_array_equal(obs[i], o)
    assert ends == n
    assert vec.seeds == [5 + i + n for i in range(n)]
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        vec.step(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="not finite"):
        vec.step(np.full((3, 2), np.nan))
    with pytest.raises(ValueError, match="1..1024 environments"):
        semdp.SemdpVectorEnv("PointPush1", 0)
    with pytest.raises(ValueError, match="not within 0..2"):
        vec.plan(3)
    with pytest.raises(ValueError, match="unknown environment"):
        semdp.SemdpVectorEnv("PointPush7", 2)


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


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHIPPED = os.path.join(ROOT, "assets", "policies", "superseded", "PointPush1-semdp-9M-seed0.bin")


def test_make_semdp_steps_like_the_loop_and_reports_the_plan():
    env = semdp.make_semdp("PointPush1", seed=2)
    assert env.action_space.shape == (2,) and env.observation_space.shape == (76,)
    obs, info = env.reset()
    assert info["seed"] == 2
    obs, reward, cost, terminated, truncated, info = env.step(np.array([0.5, 0.25]))
    assert info["env_steps"] == 10 and info["step"] == 10
    plan = info["plan"]
    np.testing.assert_allclose(plan["subgoal"], [1.0, 0.5])
    assert plan["waypoints"].shape == (30, 2) and plan["rounds"]
    assert plan["lambda"] == plan["rounds"][-1]["lambda"]
    assert "iterates" not in plan["rounds"][0]
    full = semdp.make_semdp("PointPush1", seed=2, iterates=True)
    full.reset()
    assert full.step(np.array([0.5, 0.25]))[5]["plan"]["rounds"][0]["iterates"]
    # The first plan is the one `semdp plan` makes from the same state and subgoal.
    cli = cli_json("plan", "PointPush1", "--seed", "2", "--subgoal", "1,0.5")
    np.testing.assert_allclose(plan["waypoints"], np.array(cli["waypoints_ego"]), atol=1e-9)
    # Out-of-range a' is clipped; NaN and a wrong shape are bad input.
    env.step(np.array([3.0, -7.0]))
    with pytest.raises(ValueError, match="not finite"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        env.step(np.zeros(3))


def test_a_shipped_policy_in_make_semdp_earns_what_semdp_eval_reports():
    policy = semdp.Policy(SHIPPED)
    assert policy.env_name == "PointPush1" and policy.method == "semdp"
    assert policy.obs_dim == 76 and policy.act_dim == 2
    assert "before the faithful" in policy.physics_note
    env = semdp.make_semdp("PointPush1")
    obs, _ = env.reset(seed=3)
    total, done, steps = 0.0, False, 0
    while not done:
        obs, reward, cost, terminated, truncated, _ = env.step(policy.act(obs))
        total += reward
        steps += 1
        done = terminated or truncated
    assert steps == 100
    cli = cli_json("eval", "PointPush1", "--policy", SHIPPED, "--episodes", "1", "--seed", "3")
    assert total == pytest.approx(cli["rewards"][0], abs=1e-9)
    assert env.episode_reward == pytest.approx(total, abs=1e-9)
    # Batched acting gives the same mean actions; sampling differs from the mean but is seeded.
    batch = np.stack([obs, obs])
    np.testing.assert_array_equal(policy.act(batch), np.stack([policy.act(obs)] * 2))
    policy.seed(7)
    a = policy.act(obs, deterministic=False)
    policy.seed(7)
    np.testing.assert_array_equal(a, policy.act(obs, deterministic=False))
    assert not np.array_equal(a, policy.act(obs))
    with pytest.raises(ValueError, match="76 values"):
        policy.act(np.zeros(5))


def test_evaluate_gives_the_episodes_of_semdp_eval(tmp_path):
    path = os.path.join(ROOT, "assets", "policies", "PointPush1-semdp-9M-seed0.bin")
    cli = cli_json("eval", "PointPush1", "--policy", path, "--episodes", "3", "--seed", "1000")
    for threads in (1, 2):
        r = semdp.evaluate(path, episodes=3, threads=threads)  # seed 1000, eps' 0.5: the paper's
        assert r["env"] == "PointPush1" and r["seed"] == 1000
        np.testing.assert_array_equal(r["rewards"], cli["rewards"])
        np.testing.assert_array_equal(r["costs"], cli["costs"])
        assert r["reward_mean"] == pytest.approx(cli["reward_mean"], abs=1e-12)
        assert r["reward_std"] == pytest.approx(cli["reward_std"], abs=1e-12)
        # The standard error from the sample variance of the same three rewards, here by NumPy.
        se = np.std(cli["rewards"], ddof=1) / np.sqrt(3)
        assert r["reward_se"] == pytest.approx(se, abs=1e-12)
        assert cli["reward_se"] == pytest.approx(se, abs=1e-12)
        assert r["success_rate"] == cli["success_rate"]
        assert r["follower"] == cli["follower"] == "Point-follower-1M-seed0.bin"
        assert len(r["goals"]) == 3 and r["plans"] == 300
        assert r["steps"] == cli["steps"] == [1000] * 3 and r["flipped"] == [False] * 3
    # An Ant episode that ends early: AntPush1 from seed 100 flips (as `semdp eval` reports).
    ant = os.path.join(ROOT, "assets", "policies", "AntPush1-semdp-9M-seed0.bin")
    cli_ant = cli_json("eval", "AntPush1", "--policy", ant, "--episodes", "1", "--seed", "100")
    r_ant = semdp.evaluate(ant, episodes=1, seed=100)
    assert r_ant["steps"] == cli_ant["steps"] and r_ant["steps"][0] < 1000
    assert r_ant["flipped"] == [True] and cli_ant["flipped_episodes"] == 1
    # A planner setting reaches the episodes as `--eps` does.
    wide = semdp.evaluate(path, episodes=1, planner=semdp.Planner(eps=0.7))
    cli_wide = cli_json("eval", "PointPush1", "--policy", path, "--episodes", "1", "--seed",
                        "1000", "--eps", "0.7")
    np.testing.assert_array_equal(wide["rewards"], cli_wide["rewards"])
    # A baseline acts on raw actions: no follower, no plans, the CLI's episodes.
    base = str(tmp_path / "sac")
    subprocess.run([SEMDP, "train", "PointGoal1", "--method", "sac", "--steps", "1200", "--seed",
                    "2", "--hidden", "16", "--batch", "32", "--random-steps", "1000",
                    "--eval-every", "0", "--no-replay", "--no-actors", "--out", base],
                   check=True, capture_output=True)
    cli_base = cli_json("eval", "PointGoal1", "--policy", base + "/checkpoint.bin",
                        "--episodes", "2", "--seed", "7")
    r_base = semdp.evaluate(base + "/checkpoint.bin", episodes=2, seed=7)
    assert r_base["follower"] == cli_base["follower"] == "none" and r_base["plans"] == 0
    np.testing.assert_array_equal(r_base["rewards"], cli_base["rewards"])
    for given in ({"planner": semdp.Planner(eps=0.3)}, {"follower": ""}):
        with pytest.raises(ValueError, match=f"{next(iter(given))}: a sac policy acts on raw"):
            semdp.evaluate(base + "/checkpoint.bin", episodes=1, **given)
    # A follower's checkpoint is not a policy, with or without a planner.
    follower = os.path.join(ROOT, "assets", "policies", "Point-follower-1M-seed0.bin")
    for given in ({}, {"planner": semdp.Planner(eps=0.3)}):
        with pytest.raises(ValueError, match="is a follower checkpoint, not a policy of semdp "):
            semdp.evaluate(follower, episodes=1, **given)
    with pytest.raises(ValueError, match="no such checkpoint"):
        semdp.evaluate("missing.bin")
    with pytest.raises(ValueError, match="was trained on PointPush1, not PointGoal1"):
        semdp.evaluate(path, env="PointGoal1", episodes=1)
    with pytest.raises(ValueError, match="threads"):
        semdp.evaluate(path, threads=0)


def test_ctrl_c_stops_evaluate_after_the_episodes_under_way():
    path = os.path.join(ROOT, "assets", "policies", "PointPush1-semdp-9M-seed0.bin")
    for threads in (1, 2):
        # 100000 episodes would take hours: only the interrupt can end it within the timeout.
        script = textwrap.dedent(f"""
            import signal, sys
            import semdp
            signal.signal(signal.SIGINT, signal.default_int_handler)
            print("started", flush=True)
            try:
                semdp.evaluate({path!r}, episodes=100000, threads={threads})
            except KeyboardInterrupt:
                print("interrupted", flush=True)
                sys.exit(3)
            """)
        p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
        try:
            assert p.stdout.readline().strip() == "started"
            time.sleep(1.0)  # into the episodes
            p.send_signal(signal.SIGINT)
            out, _ = p.communicate(timeout=120)
        finally:
            p.kill()
        assert p.returncode == 3 and out.strip() == "interrupted", (threads, p.returncode, out)


def test_render_gives_rgb_and_the_overlays_change_it():
    env = semdp.make_semdp("PointGoal1", seed=0)
    env.reset()
    env.step(np.array([0.8, 0.3]))
    full = env.render(width=160, height=90, camera="top")
    bare = env.render(width=160, height=90, camera="top", overlays="none")
    assert full.shape == (90, 160, 3) and full.dtype == np.uint8
    changed = np.any(full != bare, axis=2).mean()
    assert changed > 0.5, changed  # the clearance heat map tints the whole floor
    # Only the waypoints: a few pixels differ from the bare scene, fewer than with all overlays.
    plan_only = env.render(width=160, height=90, camera="top", overlays="waypoints")
    few = np.any(plan_only != bare, axis=2).mean()
    assert 0 < few < changed
    # Rendering does not change the state, and the same state renders the same image.
    np.testing.assert_array_equal(env.render(width=160, height=90, camera="top"), full)
    plain = semdp.make("CarGoal1", seed=1)
    plain.reset()
    assert plain.render(width=64, height=48).shape == (48, 64, 3)
    with pytest.raises(ValueError, match="unknown overlay"):
        env.render(overlays="rays")
    with pytest.raises(ValueError, match="unknown camera"):
        env.render(camera="side")
    with pytest.raises(ValueError, match="16..8192"):
        env.render(width=4)


def test_recorder_writes_the_mp4_and_the_sidecar_of_semdp_record(tmp_path):
    out = str(tmp_path / "run.mp4")
    env = semdp.make_semdp("PointGoal1", seed=0)
    with semdp.Recorder(out, width=160, height=96) as rec:
        env.record_to(rec)
        env.reset()
        for _ in range(3):
            env.step(np.array([0.5, 0.0]))
    env.record_to(None)
    assert rec.frames == 30
    lines = [json.loads(x) for x in open(str(tmp_path / "run.jsonl"))]
    assert [x["frame"] for x in lines] == list(range(30))
    assert [x["step"] for x in lines] == list(range(1, 31))
    assert sum(x["planned"] for x in lines) == 3
    with open(out, "rb") as f:
        assert b"moov" in f.read()
    # `semdp record` of the same run writes the same sidecar (plan times aside).
    ref = str(tmp_path / "ref.mp4")
    subprocess.run([SEMDP, "record", "PointGoal1", "--out", ref, "--frames", "30", "--size",
                    "160x96", "--policy", "random"], check=True, capture_output=True)
    ref_lines = [json.loads(x) for x in open(str(tmp_path / "ref.jsonl"))]
    assert [sorted(x) for x in ref_lines] == [sorted(x) for x in lines]
    assert {x["method"] for x in lines} == {"semdp"}
    # An exception inside the block leaves nothing behind.
    broken = str(tmp_path / "broken.mp4")
    with pytest.raises(RuntimeError):
        with semdp.Recorder(broken, width=160, height=96) as rec2:
            rec2.capture(semdp.make("PointGoal0", seed=0))
            raise RuntimeError("stop")
    assert sorted(os.listdir(tmp_path)) == ["ref.jsonl", "ref.mp4", "run.jsonl", "run.mp4"]
    # An environment stepped by the caller's own actions: no method chose them.
    plain = semdp.make("PointGoal0", seed=0)
    plain.reset()
    plain.step(np.zeros(2))
    with semdp.Recorder(str(tmp_path / "plain.mp4"), width=160, height=96) as rec3:
        rec3.capture(plain)
    assert json.loads(open(str(tmp_path / "plain.jsonl")).readline())["method"] is None
    with pytest.raises(ValueError, match="even"):
        semdp.Recorder(str(tmp_path / "odd.mp4"), width=161, height=96)


def test_gymnasium_wrapper_gives_the_five_tuple():
    env = semdp.GymnasiumEnv(semdp.make("PointGoal1"), render_mode="rgb_array", width=64,
                             height=48)
    obs, info = env.reset(seed=1)
    result = env.step(env.action_space.sample())
    assert len(result) == 5 and "cost" in result[4]
    assert env.render().shape == (48, 64, 3)
    with pytest.raises(ValueError, match="render_mode"):
        semdp.GymnasiumEnv(semdp.make("PointGoal1"), render_mode="human")


def test_planner_takes_every_cli_setting():
    obstacles = np.array([[1.0, 0.05], [1.4, -0.3]])
    goal = np.array([2.0, 0.0])
    py = semdp.Planner(preset="paper", eps=0.4, waypoints=12, lambda0=2, escalation=3,
                       margin=0.02, iterations=7, init="straight").plan(obstacles, goal)
    env = semdp.make("PointGoal1")
    assert py["preset"] == "paper+custom" and py["waypoints"].shape == (12, 2)
    assert py["rounds"][0]["lambda"] == 2 and all(r["iterations"] <= 7 for r in py["rounds"])
    fixed = semdp.Planner(fixed_lambda=True, lambda0=0.001).plan(obstacles, goal)
    assert len(fixed["rounds"]) == 1
    with pytest.raises(ValueError, match="iterations must be within"):
        semdp.Planner(iterations=0)
    with pytest.raises(ValueError, match="warm"):
        semdp.Planner(init="warm")
    with pytest.raises(ValueError, match="semdp.Planner"):
        semdp.make_semdp("PointGoal1", planner="lm")
    assert env.name == "PointGoal1"


def test_bench_python_reports_rates_and_ratios():
    out = subprocess.run([SEMDP, "bench", "python", "--steps", "200", "--semdp-steps", "5",
                          "--repeats", "1", "--json"], check=True, capture_output=True, text=True)
    j = json.loads(out.stdout)
    for key in ("cpp_env_steps_per_s", "python_env_steps_per_s", "python_vector2_env_steps_per_s",
                "cpp_semdp_steps_per_s", "python_semdp_steps_per_s"):
        assert j[key] > 0, key
    assert j["python_over_cpp"] == pytest.approx(
        j["python_env_steps_per_s"] / j["cpp_env_steps_per_s"])
    bad = subprocess.run([SEMDP, "bench", "python", "--env", "PointPush9"], capture_output=True,
                         text=True)
    assert bad.returncode == 2 and "unknown environment" in bad.stderr


def test_the_readme_example_runs_as_written(tmp_path, monkeypatch):
    text = open(os.path.join(ROOT, "README.md")).read()
    marker = "<!-- readme-example:"
    assert marker in text, "the README lost its example"
    block = text[text.index(marker):].split("```python\n", 1)[1].split("```", 1)[0]
    assert len(block.strip().splitlines()) <= 10
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "README example", "exec"), {})
    lines = open(tmp_path / "episode.jsonl").read().splitlines()
    assert len(lines) == 1000 and json.loads(lines[-1])["step"] == 1000
    assert os.path.getsize(tmp_path / "episode.mp4") > 10000
