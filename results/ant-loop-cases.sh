# shellcheck shell=bash
# Sourced by eval-followers.sh and record-falls.sh: what both read and run the same way.
# AntFollowerArgs NFIXED USAGE "$@": checks that there are NFIXED arguments and at least one
# follower after them (else USAGE and exit 2), sets semdp and out from the first two and
# followers to the rest as absolute paths (a missing file: exit 2), then enters the repository.
# AntLoopCases: prints "TAG ENV HIGH" for the two loop measurements of a follower: AntGoal1
# under the scripted policy, AntPush1 under the shipped AntPush1 policy. Call it before the
# loops (cases=$(AntLoopCases)), so that a missing policy stops the script there.
AntFollowerArgs() {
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

AntLoopCases() {
  local policy
  policy=$(realpath "$(ls assets/policies/AntPush1-semdp-*.bin | head -n 1)") || return 1
  printf '%s\n' "antgoal1_scripted AntGoal1 scripted" "antpush1_shipped_policy AntPush1 $policy"
}
