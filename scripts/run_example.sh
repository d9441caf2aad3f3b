#!/usr/bin/env bash
# Command (a): install what is missing, build, and run the main job on the bundled example.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
cli=build/release/app/zooworld-cli
mkdir -p out
echo "== zooworld-cli info examples/zoo/meshes/bear.off"
"$cli" info examples/zoo/meshes/bear.off
echo "== zooworld-cli deform (whole-surface ARAP: one end of the bear pinned, the other turned and lifted)"
"$cli" deform examples/zoo/meshes/bear.off --constraints examples/zoo/bear_bend.constraints \
  -o out/bear_deformed.obj --stats
echo "wrote out/bear_deformed.obj"
echo "== zooworld-cli rig (pseudo mesh + bone-heat weights for the zoo bear and its skeleton examples/zoo/bear.txt)"
"$cli" rig examples/zoo/meshes/bear.off --skeleton examples/zoo/bear.txt -o out/bear.zoo --stats
echo "== zooworld-cli pose (head turned to its left, left foot lifted; pelvis, other feet and hands pinned)"
"$cli" pose out/bear.zoo --target "head.top=0.15,0.74,0.08" --target "foot.L=0.62,-0.38,0.15" \
  --fix pelvis --fix foot.R --fix hand.L --fix hand.R -o out/bear_posed.obj --stats
echo "wrote out/bear_posed.obj"
echo "== zooworld-cli export examples/zoo/bear_walk.zoo (the bear's 24-frame walk cycle, baked)"
"$cli" export examples/zoo/bear_walk.zoo -o out/bear_walk.glb --progress
"$cli" export examples/zoo/bear_walk.zoo -o out/bear_walk.fbx
editor=build/release/app/zooworld
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x "$editor" ]]; then
  echo "== opening the editor on examples/zoo/bear_walk.zoo"
  "$editor" examples/zoo/bear_walk.zoo &
else
  echo "no display: the walk is exported headless to $here/out/bear_walk.glb (glTF 2.0) and $here/out/bear_walk.fbx"
fi
