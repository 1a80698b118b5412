#!/usr/bin/env bash
# Measures followers of one robot in the loop, as results/*-follower-*/candidates.csv do: for
# each follower (an exported actor or checkpoint), 100 episodes from seed 1000 of each of the
# robot's cases in loop-cases.sh (Ant: AntGoal1 scripted, AntPush1 under the shipped policy;
# Car: CarGoal1 scripted, CarPush1 and CarPush2 under the shipped policies; the shipped
# policies were trained on the shipped follower, so these are checks only), written to
# OUT/loop_TAG_NAME.json, then one row per follower in OUT/candidates.csv (per case: reward,
# its standard error, cost and, for the Ant, flips of 100). A JSON already in OUT is reused,
# so a stopped measurement continues where it was. The robot is read from the first
# follower's checkpoint; all must be of that robot.
# Usage: results/eval-followers.sh SEMDP OUT THREADS FOLLOWER...
set -euo pipefail
source "$(dirname "$0")/loop-cases.sh"
FollowerArgs 3 "SEMDP OUT THREADS FOLLOWER..." "$@"
robot=$(FollowerRobot "${followers[0]}")
for follower in "${followers[@]}"; do
  r=$(FollowerRobot "$follower")
  [ "$r" = "$robot" ] || { echo "$0: $follower is for the $r, the first follower for the $robot" >&2; exit 2; }
done
cases=$(LoopCases "$robot")
threads=$3
mkdir -p "$out"
for follower in "${followers[@]}"; do
  name=$(basename "$follower" .bin)
  while read -r tag env high _; do
    json=$out/loop_${tag}_$name.json
    [ -s "$json" ] && continue
    echo "== $name: $env --policy $high" >&2
    trap 'rm -f "$json.tmp"' EXIT  # a failed or stopped eval leaves no partial file
    "$semdp" eval "$env" --policy "$high" --follower "$follower" --episodes 100 --seed 1000 \
      --threads "$threads" --json > "$json.tmp"
    mv "$json.tmp" "$json"
  done <<< "$cases"
done
python3 - "$out" "$robot" "$cases" <<'PY'
import csv, glob, json, os, sys
out, robot, cases = sys.argv[1], sys.argv[2], [c.split() for c in sys.argv[3].splitlines()]
flips = robot == "Ant"  # only the Ant ends an episode early
header = ["follower"]
for _, _, _, col in cases:
    header += [f"{col}_reward", f"{col}_reward_se", f"{col}_cost"]
    header += [f"{col}_flipped_of_100"] if flips else []
rows = []
first = cases[0][0]
for path in sorted(glob.glob(os.path.join(out, f"loop_{first}_*.json"))):
    name = os.path.basename(path)[len(f"loop_{first}_"):-len(".json")]
    files = [os.path.join(out, f"loop_{tag}_{name}.json") for tag, _, _, _ in cases]
    if not all(os.path.exists(f) for f in files):
        continue
    row = [name]
    for f in files:
        j = json.load(open(f))
        row += [f"{j['reward_mean']:.3f}", f"{j['reward_se']:.3f}", f"{j['cost_mean']:.2f}"]
        row += [j["flipped_episodes"]] if flips else []
    rows.append(row)
path = os.path.join(out, "candidates.csv")
with open(path + ".tmp", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(header)
    w.writerows(rows)
os.replace(path + ".tmp", path)
print(f"wrote {path} ({len(rows)} followers)")
PY
