#!/usr/bin/env bash
# The README's contact sheet of the generated gaits (docs/images/gaits/NAME_GAIT.png): six frames spread over
# the first stride of each export made by scripts/make_zoo.sh (examples/zoo/gaits/exports/*.glb), rendered by
# Blender headless from the animal's left with a fixed camera (scripts/blender_frame_strip.py), so the body
# travels across the strip and planted feet stay where they are.
# usage: scripts/make_zoo_contact_sheet.sh [NAME_GAIT ...]   (default: every export)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exports="$here/examples/zoo/gaits/exports"
images="$here/docs/images/gaits"
mkdir -p "$images"
names=("$@")
if (( ${#names[@]} == 0 )); then for f in "$exports"/*.glb; do names+=("$(basename "$f" .glb)"); done; fi
for n in "${names[@]}"; do
  project="$here/examples/zoo/gaits/$n.zoo"
  # Frames per stride: the clip holds 2 strides (make_zoo.sh).
  last=$(sed -n 's/.*"last_frame": *\([0-9]*\).*/\1/p' "$project" | head -1)
  N=$(( (last + 1) / 2 ))
  frames=$(awk -v n="$N" 'BEGIN { for (k = 0; k < 6; ++k) printf "%d ", int(k * n / 6 + 0.5) }')
  # shellcheck disable=SC2086
  blender -b --factory-startup --python "$here/scripts/blender_frame_strip.py" -- "$exports/$n.glb" \
    "$images/$n.png" $frames 2>&1 | grep -E "^wrote|Error" || true
done
