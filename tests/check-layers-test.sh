#!/bin/sh
# The layering check (cmake/check-layers.cmake) on small trees: it passes a tree that keeps
# the layering and fails, naming the file, on an upward include and on a declared cycle.
# Usage: check-layers-test.sh SOURCE_DIR
set -u
src=$1
check="$src/cmake/check-layers.cmake"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/engine/core" "$t/engine/loop" "$t/engine/learn"
echo '#pragma once' > "$t/engine/core/rng.h"
printf '#include "engine/core/rng.h"\n' > "$t/engine/loop/runner.cpp"
printf '#include "engine/loop/runner.h"\n#include "engine/core/rng.h"\n' > "$t/engine/learn/trainer.cpp"
layers="core:engine/core:|loop:engine/loop:core|learn:engine/learn:core,loop"
fail=0
if ! cmake -DROOT="$t" "-DLAYERS=$layers" -P "$check" > "$t/ok.log" 2>&1; then
  echo "FAIL: a tree that keeps the layering was refused:"; cat "$t/ok.log"; fail=1
fi
# The loop reaches up into learn.
printf '#include "engine/learn/trainer.h"\n' >> "$t/engine/loop/runner.cpp"
if cmake -DROOT="$t" "-DLAYERS=$layers" -P "$check" > "$t/up.log" 2>&1; then
  echo "FAIL: an upward include passed"; fail=1
elif ! grep -q "engine/loop/runner.cpp includes engine/learn/trainer.h" "$t/up.log"; then
  echo "FAIL: the error does not name the include:"; cat "$t/up.log"; fail=1
fi
# A cycle: loop declares learn, which is not below it.
if cmake -DROOT="$t" "-DLAYERS=core:engine/core:|loop:engine/loop:core,learn|learn:engine/learn:core,loop" \
    -P "$check" > "$t/cycle.log" 2>&1; then
  echo "FAIL: a declared cycle passed"; fail=1
elif ! grep -q "module loop declares learn, which is not a module below it" "$t/cycle.log"; then
  echo "FAIL: the cycle error is unclear:"; cat "$t/cycle.log"; fail=1
fi
[ $fail = 0 ] && echo "layering check: keeps, upward include and cycle all judged right"
exit $fail
