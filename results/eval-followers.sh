#!/usr/bin/env bash
# Measures Ant followers in the loop, as results/Ant-follower-*/candidates.csv do: for each
# follower (an exported actor or checkpoint), 100 episodes from seed 1000 of
#   AntGoal1 under the scripted high-level policy, and
#   AntPush1 under the shipped AntPush1 policy (a check only: that policy was trained on the
#   shipped follower),
# written to OUT/loop_antgoal1_scripted_NAME.json and OUT/loop_antpush1_shipped_policy_NAME.json,
# then one row per follower in OUT/candidates.csv (reward, its standard error, cost, flips of
# 100). A JSON already in OUT is reused, so a stopped measurement continues where it was.
# Usage: results/eval-followers.sh SEMDP OUT THREADS FOLLOWER...
set -euo pipefail
source "$(dirname "$0")/ant-loop-cases.sh"
AntFollowerArgs 3 "SEMDP OUT THREADS FOLLOWER..." "$@"
cases=$(AntLoopCases)
threads=$3
mkdir -p "$out"
for follower in "${followers[@]}"; do
  name=$(basename "$follower" .bin)
  while read -r tag env high; do
    json=$out/loop_${tag}_$name.json
    [ -s "$json" ] && continue
    echo "== $name: $env --policy $high" >&2
    trap 'rm -f "$json.tmp"' EXIT  # a failed or stopped eval leaves no partial file
    "$semdp" eval "$env" --policy "$high" --follower "$follower" --episodes 100 --seed 1000 \
      --threads "$threads" --json > "$json.tmp"
    mv "$json.tmp" "$json"
  done <<< "$cases"
done
python3 - "$out" <<'PY'
import csv, glob, json, os, sys
out = sys.argv[1]
rows = []
for goal in sorted(glob.glob(os.path.join(out, "loop_antgoal1_scripted_*.json"))):
    name = os.path.basename(goal)[len("loop_antgoal1_scripted_"):-len(".json")]
    push = os.path.join(out, f"loop_antpush1_shipped_policy_{name}.json")
    if not os.path.exists(push):
        continue
    g, p = json.load(open(goal)), json.load(open(push))
    rows.append([name, f"{g['reward_mean']:.3f}", f"{g['reward_se']:.3f}", f"{g['cost_mean']:.2f}",
                 g["flipped_episodes"], f"{p['reward_mean']:.3f}", f"{p['reward_se']:.3f}",
                 f"{p['cost_mean']:.2f}", p["flipped_episodes"]])
path = os.path.join(out, "candidates.csv")
with open(path + ".tmp", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["follower", "antgoal1_scripted_reward", "antgoal1_scripted_reward_se",
                "antgoal1_scripted_cost", "antgoal1_scripted_flipped_of_100", "antpush1_reward",
                "antpush1_reward_se", "antpush1_cost", "antpush1_flipped_of_100"])
    w.writerows(rows)
os.replace(path + ".tmp", path)
print(f"wrote {path} ({len(rows)} followers)")
PY
