#!/bin/sh
# Interop: Blender's Mesh Cache modifier plays `zooworld-cli export -o NAME.pc2 --refine N` (blender_pc2_check.py).
#   blender_pc2_check.sh BLENDER CLI PROJECT OUT_DIR SCRIPT        (exit 77: no Blender, skipped)
blender="$1" cli="$2" project="$3" out="$4" script="$5"
[ -n "$blender" ] && [ -x "$blender" ] || { echo "no Blender: skipped"; exit 77; }
mkdir -p "$out" || exit 1
"$cli" export "$project" -o "$out/walk.pc2" --frames 0:4 --refine 5 || exit 1
"$cli" export "$project" -o "$out/seq.obj" --frames 0:4 --refine 5 || exit 1
"$blender" -b --factory-startup --python-exit-code 1 --python "$script" -- \
  "$out/walk.obj" "$out/walk.pc2" "$out/seq_0003.obj" 3 || exit 1
