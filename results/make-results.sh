#!/usr/bin/env bash
# Evaluates every shipped SE-MDP policy (assets/policies/ENV-semdp-*.bin) in the paper's
# protocol and writes results/NAME/: eval_lidar.json (Table IV: adaptive lambda, eps' 0.5,
# 1000-step episodes with new goals, 100 episodes from seed 1000), eval_fixed_lambda.json (the
# training's single lambda round), eval_truth.json (Table V's w/ gt, for the environments the
# paper ran it on), eps_sweep.csv/png (Fig. 7); then results/table4.csv, one row per policy and
# one per environment over its seeds (mean of the seeds' means, their spread).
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
  run() { "$semdp" eval "$env" --policy "$policy" --episodes $episodes --seed $seed "$@"; }
  run --json > "$out/eval_lidar.json"
  run --json --fixed-lambda > "$out/eval_fixed_lambda.json"
  case $env in MassPush1 | PointPush1 | CarPush1) run --json --obstacles truth > "$out/eval_truth.json" ;; esac
  run --eps-sweep 0.3,0.4,0.5,0.6,0.7 --out "$out"
done
python3 - <<'PY'
import glob, json, os, statistics
# The paper's Table IV, SEMDP column (reward, cost).
paper = {"MassPush1": (4.18, 0.00), "PointPush1": (5.29, 0.00), "CarPush1": (6.47, 0.03),
         "AntPush1": (6.55, 0.48), "PointPush2": (3.47, 0.08), "CarPush2": (4.22, 0.29)}
rows, by_env = [], {}
for path in sorted(glob.glob("results/*-semdp-*/eval_lidar.json")):
    j = json.load(open(path))
    name = os.path.basename(os.path.dirname(path))
    rows.append((j["env"], name, j["reward_mean"], j["reward_std"], j["cost_mean"], j["success_rate"]))
    by_env.setdefault(j["env"], []).append(j)
with open("results/table4.csv.partial", "w") as f:
    f.write("env,policy,seeds,reward_mean,reward_std,cost_mean,success_rate,paper_reward,paper_cost,"
            "reward_minus_paper,cost_minus_paper\n")
    def line(env, policy, seeds, r, rs, c, s):
        pr, pc = paper.get(env, (float("nan"), float("nan")))
        f.write(f"{env},{policy},{seeds},{r:.4f},{rs:.4f},{c:.4f},{s:.3f},{pr},{pc},{r - pr:.4f},{c - pc:.4f}\n")
    for env, name, r, rs, c, s in rows:  # rs: the spread over episodes
        line(env, name, 1, r, rs, c, s)
    for env, js in sorted(by_env.items()):
        if len(js) < 2: continue
        means = [j["reward_mean"] for j in js]  # rs: the spread over seeds
        line(env, "mean over seeds", len(js), statistics.mean(means), statistics.pstdev(means),
             statistics.mean(j["cost_mean"] for j in js), statistics.mean(j["success_rate"] for j in js))
os.replace("results/table4.csv.partial", "results/table4.csv")
print("wrote results/table4.csv")
PY
