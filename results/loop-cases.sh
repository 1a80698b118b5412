# shellcheck shell=bash
# Sourced by eval-followers.sh and record-falls.sh: what both read and run the same way.
# FollowerArgs NFIXED USAGE "$@": checks that there are NFIXED arguments and at least one
# follower after them (else USAGE and exit 2), sets semdp and out from the first two and
# followers to the rest as absolute paths (a missing file: exit 2), then enters the repository.
# FollowerRobot FILE: prints the robot a follower checkpoint was trained for (Ant, Car, ...),
# read from its header's "env" (exit 2 for a file that is not a semdp checkpoint).
# LoopCases ROBOT: prints "TAG ENV HIGH COLUMN" for each loop measurement of a follower:
#   Ant: AntGoal1 under the scripted policy, AntPush1 under the shipped AntPush1 policy;
#   Car: CarGoal1 under the scripted policy, CarPush1 and CarPush2 under their shipped seed-0
#   policies (trained on the shipped Car follower).
# COLUMN prefixes that case's columns in candidates.csv. Call it before the loops
# (cases=$(LoopCases ROBOT)), so that a missing policy stops the script there.
FollowerArgs() {
  local nfixed=$1 usage=$2
  shift 2
  if [ $# -le "$nfixed" ]; then
    echo "usage: $0 $usage" >&2
    exit 2
  fi
  semdp=$(realpath "$1") out=$(realpath -m "$2")
  shift "$nfixed"
  followers=()
  for f in "$@"; do
    [ -f "$f" ] || { echo "$0: no follower at $f" >&2; exit 2; }
    followers+=("$(realpath "$f")")
  done
  cd "$(dirname "$0")/.." || exit 1
}

FollowerRobot() {
  python3 - "$1" <<'PY' || { echo "$0: $1 is not a semdp checkpoint" >&2; exit 2; }
import json, re, sys
head = open(sys.argv[1], "rb").read(1 << 16)
if not head.startswith(b"SEMDPCKPT"):
    sys.exit(1)
text = head[head.index(b"{"):].decode("utf-8", "replace")
env = json.JSONDecoder().raw_decode(text)[0]["env"]
print(re.match(r"[A-Z][a-z]+", env).group(0))
PY
}

ShippedPolicy() {
  realpath -e "assets/policies/$1-semdp-9M-seed0.bin"
}

LoopCases() {
  local push1 push2
  case $1 in
    Ant)
      push1=$(ShippedPolicy AntPush1) || return 1
      printf '%s\n' "antgoal1_scripted AntGoal1 scripted antgoal1_scripted" \
        "antpush1_shipped_policy AntPush1 $push1 antpush1" ;;
    Car)
      push1=$(ShippedPolicy CarPush1) || return 1
      push2=$(ShippedPolicy CarPush2) || return 1
      printf '%s\n' "cargoal1_scripted CarGoal1 scripted cargoal1_scripted" \
        "carpush1_shipped_policy CarPush1 $push1 carpush1" \
        "carpush2_shipped_policy CarPush2 $push2 carpush2" ;;
    *)
      echo "$0: no loop measurements are set for $1 followers (Ant, Car)" >&2
      return 2 ;;
  esac
}
