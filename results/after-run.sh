#!/usr/bin/env bash
# What follows a finished SE-MDP training run, in one command: ship its actor as
# assets/policies/NAME.bin with its curves, summarize its log per million env steps, evaluate it
# over 500 episodes from seed 1000 (the first 100 are Table IV's), run make-results.sh for it
# (Table IV's 100 episodes, the single lambda round, w/ gt where the paper ran it, the eps' sweep,
# table4.csv), and compare it episode by episode with each baseline evaluation given.
# Usage: results/after-run.sh [--wait] SEMDP RUN_DIR NAME [BASELINE.json ...]
#   SEMDP     the semdp binary
#   RUN_DIR   the run's --out folder (its checkpoint.bin, curves.png, log.csv)
#   NAME      ENV-semdp-TAG-seedN, for instance CarPush2-semdp-push-9M-seed3
#   BASELINE  `semdp eval --json` results of 100 or 500 episodes from seed 1000; each is
#             compared with the new evaluation of the same count (written to
#             results/NAME/compare_<baseline folder>_<count>.json)
#   --wait    first wait until no `semdp train` process writes RUN_DIR
# Bad arguments exit 2; a failed step exits 1 and leaves the files of the steps before it.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: results/after-run.sh [--wait] SEMDP RUN_DIR NAME [BASELINE.json ...]" >&2; }
fail() { echo "after-run.sh: $1" >&2; exit 2; }
wait_run=0
if [[ ${1:-} == --wait ]]; then wait_run=1; shift; fi
[[ $# -ge 3 ]] || { usage; exit 2; }
semdp=$1 run=${2%/} name=$3
shift 3
[[ -x $semdp && -f $semdp ]] || fail "not an executable: $semdp"
[[ -d $run ]] || fail "no run folder: $run"
[[ $name =~ ^([A-Za-z]+[0-9])-semdp-[A-Za-z0-9.-]+-seed([0-9]+)$ ]] ||
  fail "NAME must be ENV-semdp-TAG-seedN (for instance CarPush2-semdp-push-9M-seed3): $name"
env=${BASH_REMATCH[1]} seed=${BASH_REMATCH[2]}
envs=$("$semdp" envs) || { echo "after-run.sh: $semdp envs failed" >&2; exit 1; }
grep -qw -- "$env" <<< "$envs" || fail "unknown environment in NAME: $env"
bases=("$@") counts=()  # each baseline's episode count, read once
for base in "${bases[@]}"; do
  [[ -f $base ]] || fail "no baseline evaluation: $base"
  count=$(python3 -c 'import json,sys; n=json.load(open(sys.argv[1]))["episodes"]
assert n in (100, 500); print(n)' "$base" 2> /dev/null) ||
    fail "not a 100- or 500-episode semdp eval --json result: $base"
  counts+=("$count")
done

if ((wait_run)); then
  # pgrep -f matches the whole command line; the folder is matched as the --out argument.
  while pgrep -f -- "train .*--out [^ ]*${run##*/}( |$)" > /dev/null; do sleep 30; done
fi
checkpoint=$run/checkpoint.bin
[[ -f $checkpoint ]] || { echo "after-run.sh: no checkpoint: $checkpoint" >&2; exit 1; }
header=$(head -c 2000 "$checkpoint" | tr -c '[:print:]' '\n')
# Before anything is written: the run must be the one NAME says.
grep -q "\"env\":\"$env\"" <<< "$header" || fail "$checkpoint is not a $env checkpoint (NAME: $name)"
grep -q "\"seed\":$seed," <<< "$header" || fail "$checkpoint was not trained with seed $seed (NAME: $name)"
steps=$(grep -o '"env_steps":[0-9]*' <<< "$header" | head -1 | cut -d: -f2)
echo "== $name from $checkpoint (${steps:-?} env steps), $(date '+%F %T')"

out=results/$name
mkdir -p "$out"
"$semdp" export-policy "$checkpoint" --out "assets/policies/$name.bin"
cp "$run/curves.png" "assets/policies/$name-curves.png"
cp "$run/curves.png" "$out/curves.png"
"$semdp" summarize-log "$run/log.csv" --every 1000000 --out "$out/training_windows.csv"
start=$(date +%s)
"$semdp" eval "$env" --policy "assets/policies/$name.bin" --episodes 500 --seed 1000 --threads 2 \
  --json > "$out/eval_lidar_500.json.partial"
mv "$out/eval_lidar_500.json.partial" "$out/eval_lidar_500.json"
echo "== 500 episodes: $(($(date +%s) - start)) s"
start=$(date +%s)
results/make-results.sh "$semdp" "$name"
echo "== make-results.sh: $(($(date +%s) - start)) s"
# The same seed gives the same episodes: Table IV's 100 must be the first 100 of the 500.
python3 - "$out/eval_lidar.json" "$out/eval_lidar_500.json" <<'PY' || exit 1
import json, sys
first, all500 = (json.load(open(p)) for p in sys.argv[1:])
same = all500["rewards"][:100] == first["rewards"] and all500["costs"][:100] == first["costs"]
print("== the 100 episodes are the first 100 of the 500" if same else
      "after-run.sh: the 100 episodes differ from the first 100 of the 500", file=sys.stderr)
sys.exit(0 if same else 1)
PY
for i in "${!counts[@]}"; do
  base=${bases[i]} count=${counts[i]}
  new=$out/eval_lidar.json
  [[ $count == 500 ]] && new=$out/eval_lidar_500.json
  tag=$(basename "$(dirname "$base")")
  echo "== $tag ($count episodes) -> $name"
  "$semdp" compare-evals "$base" "$new" --out "$out/compare_${tag}_$count.json"
done
echo "== done $(date '+%F %T'): write results/$name/README.md and the README's numbers by hand, then check them with results/check-readme-numbers.py"
