#!/usr/bin/env python3
"""results/table4.csv from the evaluations in results/*-semdp-*/ and the paper's results/paper.csv.

Usage: results/make-table4.py [--check] [REPO_ROOT]

One row per policy (results/NAME/eval_lidar.json, Table IV's protocol; eval_truth.json for
Table V's w/ gt where it exists) and one per environment and follower over its seeds (the mean
of the seeds' means and their spread), each beside the paper's numbers. make-results.sh runs
it after its evaluations. With --check it writes nothing and exits 1 when the committed
table4.csv is not what the JSON gives (a table left behind by an evaluation that changed).
Exit 2 on bad input (a missing, unreadable or corrupt file).
"""
import csv
import glob
import io
import json
import os
import statistics
import sys

sys.dont_write_bytecode = True  # no __pycache__ in results/
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_io import die, read_text  # noqa: E402

NAN = float("nan")


def read_json(path):
    try:
        data = json.loads(read_text(path))
    except ValueError as e:
        die(f"cannot read {path}: {e}")
    if not isinstance(data, dict):
        die(f"{path} is not a JSON object")
    for key in ("env", "follower", "reward_mean", "reward_std", "cost_mean", "success_rate",
                "rewards"):
        if key not in data:
            die(f"{path} has no {key}")
    return data


def read_paper(path):
    """Table IV's SEMDP column and Table V's SEMDP and w/ gt columns, by environment."""
    num = lambda v: float(v) if v else NAN
    try:
        return {r["env"]: {k: num(v) for k, v in r.items() if k != "env"}
                for r in csv.DictReader(io.StringIO(read_text(path)))}
    except (KeyError, TypeError, ValueError) as e:
        die(f"cannot read {path}: {e}")


def table(root):
    paper = read_paper(os.path.join(root, "results", "paper.csv"))
    mean_of = lambda js, key: statistics.mean(j[key] for j in js) if js else NAN
    rows, by_group = [], {}
    for path in sorted(glob.glob(os.path.join(root, "results", "*-semdp-*", "eval_lidar.json"))):
        lidar = read_json(path)
        name = os.path.basename(os.path.dirname(path))
        truth_path = os.path.join(os.path.dirname(path), "eval_truth.json")
        truth = read_json(truth_path) if os.path.exists(truth_path) else None
        rows.append((lidar["env"], name, [lidar], [truth] if truth else []))
        # Seeds are pooled only when they share the follower: another follower is another method.
        by_group.setdefault((lidar["env"], lidar["follower"]), []).append((lidar, truth))
    if not rows:
        die(f"no results/*-semdp-*/eval_lidar.json under {root}")
    out = io.StringIO()
    out.write("env,policy,follower,seeds,reward_mean,reward_std,reward_se,cost_mean,success_rate,"
              "paper_reward,paper_cost,reward_minus_paper,cost_minus_paper,gt_reward_mean,"
              "gt_cost_mean,paper_gt_reward,paper_gt_cost\n")

    # spread: over the episodes (one policy) or the seeds' means; reward_se: the standard error
    # of the row's mean (sample standard deviation over sqrt(n) of the same values).
    def line(env, policy, lidars, truths, spread, reward_se):
        p = paper.get(env, {})
        pr, pc = p.get("semdp_reward", NAN), p.get("semdp_cost", NAN)
        r, c = mean_of(lidars, "reward_mean"), mean_of(lidars, "cost_mean")
        out.write(f"{env},{policy},{lidars[0]['follower']},{len(lidars)},{r:.4f},{spread:.4f},"
                  f"{reward_se:.4f},{c:.4f},"
                  f"{mean_of(lidars, 'success_rate'):.3f},{pr},{pc},{r - pr:.4f},{c - pc:.4f},"
                  f"{mean_of(truths, 'reward_mean'):.4f},{mean_of(truths, 'cost_mean'):.4f},"
                  f"{p.get('tableV_gt_reward', NAN)},{p.get('tableV_gt_cost', NAN)}\n")

    standard_error = lambda v: statistics.stdev(v) / len(v) ** 0.5 if len(v) > 1 else 0.0
    for env, name, lidars, truths in rows:  # the spread over episodes
        line(env, name, lidars, truths, lidars[0]["reward_std"],
             standard_error(lidars[0]["rewards"]))
    for (env, _), pairs in sorted(by_group.items()):
        if len(pairs) < 2:
            continue
        lidars = [l for l, _ in pairs]
        truths = [t for _, t in pairs if t]
        means = [l["reward_mean"] for l in lidars]  # the spread over seeds
        line(env, "mean over seeds", lidars, truths, statistics.pstdev(means),
             standard_error(means))
    return out.getvalue()


def main(argv):
    args = argv[1:]
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    if len(args) > 1 or any(a.startswith("-") for a in args):
        print("usage: results/make-table4.py [--check] [REPO_ROOT]", file=sys.stderr)
        return 2
    root = args[0] if args else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if not os.path.isdir(os.path.join(root, "results")):
        die(f"{os.path.join(root, 'results')} is not a folder")
    text = table(root)
    target = os.path.join(root, "results", "table4.csv")
    if check:
        old = read_text(target)
        if old == text:
            print(f"results/table4.csv is what the JSON gives ({text.count(chr(10)) - 1} rows)")
            return 0
        old_lines, new_lines = old.splitlines(), text.splitlines()
        for n, (a, b) in enumerate(zip(old_lines, new_lines), start=1):
            if a != b:
                print(f"results/table4.csv:{n} is\n  {a}\nbut the JSON gives\n  {b}")
                break
        else:
            print(f"results/table4.csv has {len(old_lines)} lines, the JSON gives "
                  f"{len(new_lines)}")
        print("run results/make-table4.py (make-results.sh does) to write it again")
        return 1
    with open(target + ".partial", "w") as f:
        f.write(text)
    os.replace(target + ".partial", target)  # atomic: never a half-written table
    print("wrote results/table4.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
