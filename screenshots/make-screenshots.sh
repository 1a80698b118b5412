#!/usr/bin/env bash
# Regenerates every image in screenshots/ with `semdp screenshot` (headless, OSMesa).
# Usage: screenshots/make-screenshots.sh [path/to/semdp]   (default: build/semdp)
set -euo pipefail
cd "$(dirname "$0")/.."
semdp=${1:-build/semdp}
out=screenshots
shot() { local name=$1; shift; "$semdp" screenshot "$@" --out "$out/$name.png"; }

# The debugger: a PointPush2 plan that needed three lambda rounds (ghosts), with the panels.
shot pointpush2_debugger PointPush2 --seed 4 --steps 231 --ui
# Scripted subgoals pushing the box (Safety Gym's box with its corner blocks), with the panels.
shot pointpush1_pushing PointPush1 --seed 100 --steps 301 --ui
# The shipped PointPush1 agent (9e6 env steps on the Point follower) pushing the box.
shot pointpush1_trained PointPush1 --seed 1000 --steps 120 --ui \
  --policy assets/policies/PointPush1-semdp-9M-seed0.bin
# The shipped PointPush2 agent on the level-2 arena (hazards and vases).
shot pointpush2_trained PointPush2 --seed 1000 --steps 300 --ui \
  --policy assets/policies/PointPush2-semdp-9M-seed0.bin
# The shipped CarPush1 agent (9e6 env steps on the learned Car follower) between hazards,
# behind the box.
shot carpush1_trained CarPush1 --seed 1001 --steps 100 --ui \
  --policy assets/policies/CarPush1-semdp-9M-seed0.bin
# The shipped CarPush2 agent pushing the box between pillars and hazards: its plan at step 150
# needed three lambda rounds.
shot carpush2_trained CarPush2 --seed 1000 --steps 150 --ui \
  --policy assets/policies/CarPush2-semdp-9M-seed0.bin
# The shipped AntPush1 agent (9e6 env steps on the learned Ant follower) behind the box, among
# the hazards (an episode of seed 1006 that runs all 1000 steps without a flip).
shot antpush1_trained AntPush1 --seed 1006 --steps 150 --ui \
  --policy assets/policies/AntPush1-semdp-9M-seed0.bin
# AntPush1 on the Push-arena Ant follower (Table IV's second AntPush1 row) pushing the box to
# the goal; its plan at step 150 needed three lambda rounds (seed 1026 runs all 1000 steps).
shot antpush1_push_trained AntPush1 --seed 1026 --steps 150 --ui \
  --policy assets/policies/AntPush1-semdp-push-flipnotterm-9M-seed0.bin
# The SAC-Lagrangian baseline (PointPush1, its 2M actor) on raw actions, no safety layer: at
# step 300 of episode 1013 it stands in a hazard (cost 193 so far; 893 over the episode).
shot pointpush1_saclag PointPush1 --seed 1013 --steps 300 \
  --policy results/PointPush1-saclag-run-seed0/actor_0002000000.bin
# Each robot with every overlay.
shot massgoal1_top MassGoal1 --seed 0 --steps 51 --camera top --size 960x720
shot carpush2_follow CarPush2 --seed 1 --steps 11
shot pointgoal2_near PointGoal2 --seed 3 --steps 31 --camera fixednear
# The Ant at Safety Gym's start (every joint at 0: the legs flat, the ankles outside their
# limits) and its first plan; then 131 steps later, walking the plans with its shipped follower
# (this episode ends at step 162, when the Ant flips).
shot antgoal1_first_plan AntGoal1 --seed 100 --steps 0 --camera fixednear
shot antgoal1_walking AntGoal1 --seed 100 --steps 131 --camera fixednear
# The Car (driving along its body's -y axis) tracking scripted subgoals with its analytic follower.
shot cargoal1_tracking CarGoal1 --seed 100 --steps 120 --camera top
# Overlays one at a time: LiDAR rays and the obstacle points they give, then the margins and the
# clearance heat map on the same state.
shot pointpush1_lidar PointPush1 --seed 2 --steps 61 --overlays lidar,obstacles,hud
shot pointpush1_heatmap PointPush1 --seed 2 --steps 61 --overlays obstacles,margins,heatmap,waypoints,subgoal

# The viewer in a window (under xvfb-run when there is no display), in its docked layout.
viewer=$(dirname "$semdp")/semdp-view
script=$(mktemp)
# The X screen is larger than the window, so that Xvfb's pointer (at the screen's centre) rests
# on the scene, not on a panel where it would raise a tooltip.
view() {
  local screen=$1
  shift
  xvfb-run -a -s "-screen 0 ${screen}x24" "$viewer" "$@" --fresh --script "$script"
}
# Both columns hidden (Tab, Shift+Tab): a subgoal dragged on the floor from the top camera.
printf '0 key space\n1 key tab\n2 key shift+tab\n5 down 700 420\n7 move 760 360\n9 move 820 320\n10 up 820 320\n' > "$script"
view 1600x900 PointPush2 --seed 4 --camera top --size 1280x720 --frames 20 --screenshot "$out/viewer_drag.png"
# The debugger: a lambda round and one of its iterates picked, lm and ipopt compared, at
# 1280x720 and at 1920x1080 (the layout and the font scale with the window).
printf '0 key space\n1 set round 0\n2 set iterate 2\n3 set compare 1\n' > "$script"
view 1600x900 PointPush2 --seed 4 --camera follow --size 1280x720 --frames 12 --screenshot "$out/viewer_debugger.png"
view 1920x1080 PointPush2 --seed 4 --camera follow --size 1920x1080 --frames 12 --screenshot "$out/viewer_1080p.png"
# A slow plan (ipopt, 300 waypoints) on the worker thread: the frames go on, the scene keeps the
# last finished plan and the view says "planning".
printf '0 key space\n2 set waypoints 300\n4 set solver ipopt\n' > "$script"
view 1600x900 PointPush1 --camera top --size 1280x720 --frames 9 --screenshot "$out/viewer_planning.png"
# The SAC-Lagrangian baseline's 2M actor in the viewer: episode 1013 run at 20 steps a frame to
# step 300, where it stands in a hazard; no planner, the cost bookmarks on the timeline.
printf '0 set speed 20\n15 key space\n' > "$script"
view 1600x900 PointPush1 --seed 1013 --camera follow --size 1280x720 --frames 18 \
  --policy results/PointPush1-saclag-run-seed0/actor_0002000000.bin \
  --screenshot "$out/viewer_baseline.png"
# An early end: the shipped AntPush1 policy's Ant falls at step 95 of episode 0, and the run
# pauses there (the default rule at an episode's end) with what ended it in the Run section and
# the heads-up text.
printf '0 set speed 20\n' > "$script"
view 1600x900 AntPush1 --seed 0 --camera follow --size 1280x720 --frames 40 \
  --policy assets/policies/AntPush1-semdp-push-flipnotterm-9M-seed0.bin \
  --screenshot "$out/viewer_episode_end.png"
rm -f "$script"
