#!/usr/bin/env bash
# How Ant followers fall in the loop: for each follower, records the same 100 episodes from seed
# 1000 as results/eval-followers.sh (AntGoal1 under the scripted policy, AntPush1 under the
# shipped AntPush1 policy) with `semdp record` (64x36, no overlays: only the sidecar matters),
# then `semdp summarize-falls` on each sidecar. Writes OUT/falls_TAG_NAME.csv (one row per
# episode) and OUT/falls_TAG_NAME.txt (the summary); the videos and sidecars (about 60 MB per
# 100 episodes) stay in OUT/work/. A summary already in OUT is reused.
# Usage: results/record-falls.sh SEMDP OUT FOLLOWER...
set -euo pipefail
source "$(dirname "$0")/loop-cases.sh"
FollowerArgs 2 "SEMDP OUT FOLLOWER..." "$@"
cases=$(LoopCases Ant)
mkdir -p "$out/work"
for follower in "${followers[@]}"; do
  name=$(basename "$follower" .bin)
  while read -r tag env high _; do
    txt=$out/falls_${tag}_$name.txt
    [ -s "$txt" ] && continue
    echo "== $name: $env --policy $high" >&2
    video=$out/work/${tag}_$name.mp4
    "$semdp" record "$env" --policy "$high" --follower "$follower" --episodes 100 --seed 1000 \
      --size 64x36 --overlays none --out "$video" >&2
    trap 'rm -f "$txt.tmp"' EXIT  # a failed or stopped run leaves no partial summary
    "$semdp" summarize-falls "${video%.mp4}.jsonl" --out "$out/falls_${tag}_$name.csv" \
      | grep -v '^wrote ' > "$txt.tmp"
    mv "$txt.tmp" "$txt"
  done <<< "$cases"
done
