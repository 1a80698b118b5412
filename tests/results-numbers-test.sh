#!/bin/sh
# results/check-readme-numbers.py on the repository (every hand-written evaluation number must
# be its JSON's, rounded) and on copies with one number changed, in the text or in a JSON: each
# such change must fail, naming the file and line. Then results/make-table4.py --check: the
# committed results/table4.csv must be what the JSON gives, and a changed JSON must fail it.
# Usage: results-numbers-test.sh SOURCE_DIR
set -u
src=$1
check="$src/results/check-readme-numbers.py"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail=0
if ! python3 "$check" "$src" > "$t/repo.log" 2>&1; then
  echo "FAIL: the repository's READMEs do not match their results:"; cat "$t/repo.log"; fail=1
fi

# A fresh copy of what the checker reads.
copy() {
  rm -rf "$t/r"
  mkdir -p "$t/r/assets/policies"
  cp "$src/README.md" "$t/r/"
  cp "$src/assets/policies/README.md" "$t/r/assets/policies/"
  cp -r "$src/results" "$t/r/"
}
# expect_mismatch WHAT PATTERN: the checker exits 1 and its output contains PATTERN.
expect_mismatch() {
  python3 "$check" "$t/r" > "$t/out.log" 2>&1
  rc=$?
  if [ $rc != 1 ]; then
    echo "FAIL: $1: exit $rc, not 1"; cat "$t/out.log"; fail=1
  elif ! grep -q -- "$2" "$t/out.log"; then
    echo "FAIL: $1: no line with '$2':"; cat "$t/out.log"; fail=1
  fi
}

copy
sed -i 's/-seedK.bin`) | reward 4.47 +- 4.40/-seedK.bin`) | reward 4.48 +- 4.40/' "$t/r/README.md"
expect_mismatch "Table IV seed 0 reward" "^README.md:[0-9]*: MassPush1-semdp-9M-seed0 reward is 4.48"

copy
sed -i 's/mean of seeds 0-3: 4.21,/mean of seeds 0-3: 4.22,/' "$t/r/README.md"
expect_mismatch "Table IV mean over seeds" "^README.md:[0-9]*: mean of seeds 0-3 (eval_lidar.json) is 4.22"

copy
sed -i 's/single lambda round 6.80 \/ 0.09/single lambda round 6.80 \/ 0.19/' "$t/r/assets/policies/README.md"
expect_mismatch "policy row single lambda round" \
  "^assets/policies/README.md:[0-9]*: CarPush1-semdp-9M-seed0 cost is 0.19"

copy
sed -i 's/| the paper.s Table IV SEMDP | 4.22 | 0.29 |/| the paper'"'"'s Table IV SEMDP | 4.22 | 0.30 |/' \
  "$t/r/results/CarPush2-semdp-push-9M-seed1/README.md"
expect_mismatch "results README paper row" \
  "^results/CarPush2-semdp-push-9M-seed1/README.md:[0-9]*: the paper's CarPush2 cost is 0.30, but"

# A policy whose name has a longer variant (push-flipnotterm-): its row is read as its own.
copy
sed -i 's/flipnotterm-9M-seedK.bin`) | reward 6.46 +- 3.83/flipnotterm-9M-seedK.bin`) | reward 6.47 +- 3.83/' \
  "$t/r/README.md"
expect_mismatch "Table IV row of a variant" \
  "^README.md:[0-9]*: AntPush1-semdp-push-flipnotterm-9M-seed0 reward is 6.47"
# Each row's label names its policies; a wrong or missing name fails.
copy
sed -i 's/(`AntPush1-semdp-push-flipnotterm-9M-seedK.bin`)/(`AntPush1-semdp-push-9M-seedK.bin`)/' \
  "$t/r/README.md"
expect_mismatch "Table IV row naming other policies" \
  "^README.md:[0-9]*: numbers of AntPush1-semdp-push-9M-seed0 given, but results/AntPush1-semdp-push-9M-seed0/eval_lidar.json does not exist"
copy
sed -i 's/| CarPush1 (`CarPush1-semdp-9M-seedK.bin`) |/| CarPush1 |/' "$t/r/README.md"
expect_mismatch "Table IV row naming no policies" \
  "^README.md:[0-9]*: the label 'CarPush1' names no CarPush1 policies"
copy
sed -i 's/| shipped seed 0 (Ant follower), 500 episodes (a goal in 70%) | 5.05/| shipped seed 0 (Ant follower), 500 episodes (a goal in 70%) | 5.06/' \
  "$t/r/results/AntPush1-semdp-push-flipnotterm-9M-seed0/README.md"
expect_mismatch "results README row of the shipped Ant policy" \
  "^results/AntPush1-semdp-push-flipnotterm-9M-seed0/README.md:[0-9]*: AntPush1-semdp-9M-seed0 reward is 5.06"

copy
sed -i 's/| `actor_0000900660` | 15.21 +- 1.53, 20 |/| `actor_0000900660` | 15.21 +- 1.53, 21 |/' \
  "$t/r/results/Ant-follower-push-1M-seed0/README.md"
expect_mismatch "a follower table's flips" \
  "^results/Ant-follower-push-1M-seed0/README.md:[0-9]*: Ant-follower-push-1M-seed0 flipped episodes is 21"

# The paired rows of two runs' checkpoint sweeps: a difference, and a mean in "(B against A)".
copy
sed -i 's/-1.43 +- 0.22 at 2.5M (0.08 against 1.51)/-1.42 +- 0.22 at 2.5M (0.08 against 1.51)/' \
  "$t/r/results/AntPush1-push-terminal-run-seed0/README.md"
expect_mismatch "a paired checkpoint difference" \
  "^results/AntPush1-push-terminal-run-seed0/README.md:[0-9]*: paired reward difference at 2.5M is -1.42"
copy
sed -i 's/at 2.5M (0.08 against 1.51)/at 2.5M (0.08 against 1.52)/' \
  "$t/r/results/AntPush1-push-terminal-run-seed0/README.md"
expect_mismatch "a paired checkpoint row's mean" \
  "^results/AntPush1-push-terminal-run-seed0/README.md:[0-9]*: A's reward at 2.5M is 1.52"
# The costs and flips after a row's means, "(B against A; cost C against C; N flips against M)",
# changed across the text's line breaks (the paragraph is rewrapped as rows are added).
resub() {  # resub FILE PATTERN REPLACEMENT: python's re.sub, at least once, with \s+ for a space
  python3 -c 'import re, sys
p, pat, rep = sys.argv[1:]
s = open(p).read()
s2 = re.sub(pat.replace(" ", r"\s+"), rep, s)
open(p, "w").write(s2)
sys.exit(s2 == s)' "$@" || { echo "FAIL: resub found no '$2' in $1"; fail=1; }
}
copy
resub "$t/r/results/AntPush1-flipnotterm-run-seed1/README.md" "at 1M \(-0.19 against -0.12; cost 0.08" \
  "at 1M (-0.19 against -0.12; cost 0.09"
expect_mismatch "a paired checkpoint row's cost" \
  "^results/AntPush1-flipnotterm-run-seed1/README.md:[0-9]*: B's cost at 1M is 0.09"
copy
resub "$t/r/results/AntPush1-flipnotterm-run-seed1/README.md" "29 flips against 34\)" \
  "29 flips against 33)"
expect_mismatch "a paired checkpoint row's flips" \
  "^results/AntPush1-flipnotterm-run-seed1/README.md:[0-9]*: A's flipped episodes at 1M is 33"
copy
rm "$t/r/results/AntPush1-push-terminal-run-seed0/compare_flipnotterm_checkpoints.json"
expect_mismatch "a missing checkpoint comparison" \
  "paired checkpoint rows given, but results/AntPush1-push-terminal-run-seed0/compare_flipnotterm_checkpoints.json does not exist"

# A source changed, not the text: the 500-episode evaluation of CarPush1.
copy
python3 - "$t/r/results/CarPush1-semdp-9M-seed0/eval_lidar_500.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["reward_mean"] += 0.01
json.dump(d, open(sys.argv[1], "w"))
EOF
expect_mismatch "a changed JSON" "^README.md:[0-9]*: CarPush1-semdp-9M-seed0 reward is 6.58, but"

# A number whose source was removed.
copy
rm "$t/r/results/PointPush2-semdp-9M-seed0/eval_lidar_500.json"
expect_mismatch "a missing JSON" "PointPush2-semdp-9M-seed0.*eval_lidar_500.json does not exist"

# A number in Table IV that no pattern reads (here after a typo in its label) is an error.
copy
sed -i 's/; seed 1: 4.60/; seeds 1: 4.60/' "$t/r/README.md"
expect_mismatch "an unread number" "^README.md:[0-9]*: 4.60 in '.*' is not checked"

# A table whose format changed must not pass by checking nothing.
copy
sed -i 's/reward \([0-9.]*\) +- \([0-9.]*\), cost \([0-9.]*\) +- /reward \1 (sd \2), cost \3 +- /' \
  "$t/r/assets/policies/README.md"
expect_mismatch "a changed format" "no 'reward A +- B, cost C +- D, a goal in N%'"

# Bad input: exit 2 with one line.
python3 "$check" "$t/nothing-here" > "$t/bad.log" 2>&1
rc=$?
if [ $rc != 2 ] || [ "$(wc -l < "$t/bad.log")" != 1 ]; then
  echo "FAIL: a missing root gave exit $rc and:"; cat "$t/bad.log"; fail=1
fi

# results/table4.csv: current in the repository, stale after a JSON changes, written again.
table="$src/results/make-table4.py"
if ! python3 "$table" --check "$src" > "$t/table.log" 2>&1; then
  echo "FAIL: results/table4.csv is not what the JSON gives:"; cat "$t/table.log"; fail=1
fi
copy
python3 - "$t/r/results/MassPush1-semdp-9M-seed2/eval_lidar.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["cost_mean"] = 0.25
json.dump(d, open(sys.argv[1], "w"))
EOF
python3 "$table" --check "$t/r" > "$t/stale.log" 2>&1
rc=$?
if [ $rc != 1 ] || ! grep -q "^results/table4.csv:[0-9]* is" "$t/stale.log"; then
  echo "FAIL: a stale table4.csv gave exit $rc and:"; cat "$t/stale.log"; fail=1
fi
if ! python3 "$table" "$t/r" > /dev/null || ! python3 "$table" --check "$t/r" > /dev/null ||
   ! grep -q "^MassPush1,MassPush1-semdp-9M-seed2,analytic,1,[0-9.]*,[0-9.]*,[0-9.]*,0.2500," \
     "$t/r/results/table4.csv"; then
  echo "FAIL: make-table4.py did not write the changed cost"; fail=1
fi
echo '{' > "$t/r/results/MassPush1-semdp-9M-seed2/eval_lidar.json"
python3 "$table" --check "$t/r" > "$t/corrupt.log" 2>&1
rc=$?
if [ $rc != 2 ] || [ "$(wc -l < "$t/corrupt.log")" != 1 ]; then
  echo "FAIL: a corrupt JSON gave exit $rc and:"; cat "$t/corrupt.log"; fail=1
fi
# A FIFO where a JSON should be: one line and exit 2 from both, not a hang.
copy
rm "$t/r/results/CarPush1-semdp-9M-seed0/eval_truth.json"
mkfifo "$t/r/results/CarPush1-semdp-9M-seed0/eval_truth.json"
for which in readme table; do
  if [ $which = readme ]; then set -- "$check"; else set -- "$table" --check; fi
  timeout 20 python3 "$@" "$t/r" > "$t/fifo.log" 2>&1
  rc=$?
  if [ $rc != 2 ] || ! grep -q "is not a regular file" "$t/fifo.log"; then
    echo "FAIL: $* on a FIFO gave exit $rc and:"; cat "$t/fifo.log"; fail=1
  fi
done

[ $fail = 0 ] && echo "results numbers: READMEs and table4.csv match their JSON; every planted mismatch found; bad input exit 2"
exit $fail
