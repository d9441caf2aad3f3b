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
