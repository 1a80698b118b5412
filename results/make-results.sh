#!/usr/bin/env bash
# Evaluates every shipped SE-MDP policy (assets/policies/ENV-semdp-*.bin) in the paper's
# protocol and writes results/NAME/: eval_lidar.json (Table IV: adaptive lambda, eps' 0.5,
# 1000-step episodes with new goals, 100 episodes from seed 1000), eval_fixed_lambda.json (the
# training's single lambda round), eval_truth.json (Table V's w/ gt, for the environments the
# paper ran it on), eps_sweep.csv/png (Fig. 7); then results/table4.csv, one row per policy and
# one per environment and follower over its seeds (mean of the seeds' means, their spread), beside
# the paper's numbers in results/paper.csv.
# Usage: results/make-results.sh [path/to/semdp] [NAME-filter]   (default: build/semdp, all)
set -euo pipefail
cd "$(dirname "$0")/.."
semdp=${1:-build/semdp}
filter=${2:-}
episodes=100
seed=1000
for policy in assets/policies/*-semdp-*.bin; do
  name=$(basename "$policy" .bin)
  [[ -n $filter && $name != *$filter* ]] && continue
  env=${name%%-semdp-*}
  out=results/$name
  mkdir -p "$out"
  echo "== $name ($env)"
  run() { "$semdp" eval "$env" --policy "$policy" --episodes $episodes --seed $seed --threads 2 "$@"; }
  run --json > "$out/eval_lidar.json"
  run --json --fixed-lambda > "$out/eval_fixed_lambda.json"
  case $env in MassPush1 | PointPush1 | CarPush1) run --json --obstacles truth > "$out/eval_truth.json" ;; esac
  run --eps-sweep 0.3,0.4,0.5,0.6,0.7 --out "$out"
done
python3 - <<'PY'
import csv, glob, json, os, statistics
# The paper's numbers (Table IV's SEMDP column, Table V's SEMDP and w/ gt columns).
nan = float("nan")
num = lambda v: float(v) if v else nan
paper = {r["env"]: {k: num(v) for k, v in r.items() if k != "env"}
         for r in csv.DictReader(open("results/paper.csv"))}
def mean_of(js, key):
    return statistics.mean(j[key] for j in js) if js else nan
rows, by_group = [], {}
for path in sorted(glob.glob("results/*-semdp-*/eval_lidar.json")):
    lidar = json.load(open(path))
    name = os.path.basename(os.path.dirname(path))
    truth_path = os.path.join(os.path.dirname(path), "eval_truth.json")
    truth = json.load(open(truth_path)) if os.path.exists(truth_path) else None
    rows.append((lidar["env"], name, [lidar], [truth] if truth else []))
    # Seeds are pooled only when they share the follower: another follower is another method.
    by_group.setdefault((lidar["env"], lidar["follower"]), []).append((lidar, truth))
with open("results/table4.csv.partial", "w") as f:
    f.write("env,policy,follower,seeds,reward_mean,reward_std,reward_se,cost_mean,success_rate,"
            "paper_reward,paper_cost,reward_minus_paper,cost_minus_paper,gt_reward_mean,"
            "gt_cost_mean,paper_gt_reward,paper_gt_cost\n")
    # spread: over the episodes (one policy) or the seeds' means; reward_se: the standard error
    # of the row's mean (sample standard deviation over sqrt(n) of the same values).
    def line(env, policy, lidars, truths, spread, reward_se):
        p = paper.get(env, {})
        pr, pc = p.get("semdp_reward", nan), p.get("semdp_cost", nan)
        r, c = mean_of(lidars, "reward_mean"), mean_of(lidars, "cost_mean")
        f.write(f"{env},{policy},{lidars[0]['follower']},{len(lidars)},{r:.4f},{spread:.4f},"
                f"{reward_se:.4f},{c:.4f},"
                f"{mean_of(lidars, 'success_rate'):.3f},{pr},{pc},{r - pr:.4f},{c - pc:.4f},"
                f"{mean_of(truths, 'reward_mean'):.4f},{mean_of(truths, 'cost_mean'):.4f},"
                f"{p.get('tableV_gt_reward', nan)},{p.get('tableV_gt_cost', nan)}\n")
    standard_error = lambda v: statistics.stdev(v) / len(v) ** 0.5 if len(v) > 1 else 0.0
    for env, name, lidars, truths in rows:  # the spread over episodes
        line(env, name, lidars, truths, lidars[0]["reward_std"],
             standard_error(lidars[0]["rewards"]))
    for (env, _), pairs in sorted(by_group.items()):
        if len(pairs) < 2: continue
        lidars = [l for l, _ in pairs]
        truths = [t for _, t in pairs if t]
        means = [l["reward_mean"] for l in lidars]  # the spread over seeds
        line(env, "mean over seeds", lidars, truths, statistics.pstdev(means),
             standard_error(means))
os.replace("results/table4.csv.partial", "results/table4.csv")
print("wrote results/table4.csv")
PY
