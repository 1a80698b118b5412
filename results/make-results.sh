#!/usr/bin/env bash
# Evaluates every shipped SE-MDP policy (assets/policies/ENV-semdp-*.bin) in the paper's
# protocol and writes results/NAME/: eval_lidar.json (Table IV: adaptive lambda, eps' 0.5,
# 1000-step episodes with new goals, 100 episodes from seed 1000), eval_fixed_lambda.json (the
# training's single lambda round), eval_truth.json (Table V's w/ gt, for the environments the
# paper ran it on), eps_sweep.json/csv/png (Fig. 7); then results/table4.csv, one row per policy
# and one per environment and follower over its seeds (mean of the seeds' means, their spread),
# beside the paper's numbers in results/paper.csv.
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
python3 results/make-table4.py
