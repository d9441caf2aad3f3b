#!/usr/bin/env bash
# The README's contact sheet of the animated zoo (docs/images/zoo_gaits_sheet.png): one strip per project made
# by scripts/make_zoo.sh (examples/zoo/gaits/NAME_GAIT.zoo), four frames a quarter stride apart, each
# drawn by the editor's `zooworld --screenshot --frame N` (the frame posed exactly as bake() and every exporter
# pose it; the view is refitted to each frame, so the animal stays in the picture as it travels), labelled and
# tiled with ImageMagick's montage (setup installs it). Needs a display or xvfb-run.
# usage: scripts/make_zoo_contact_sheet.sh [BUILD_DIR] [NAME_GAIT ...]   (default: every project, in make_zoo order)
set -euo pipefail
# One virtual display for every screenshot.
if [[ -z "${DISPLAY:-}" ]]; then exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" "$@"; fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build/release}"
shift || true
gaits="$here/examples/zoo/gaits"
names=("$@")
if (( ${#names[@]} == 0 )); then
  for a in cow camel elephant bull bear pig elk diplodocus triceratops; do
    for g in walk trot gallop; do [[ -f "$gaits/${a}_$g.zoo" ]] && names+=("${a}_$g"); done
  done
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
tiles=()
for n in "${names[@]}"; do
  project="$gaits/$n.zoo"
  # Frames per stride: the clip holds 2 strides (make_zoo.sh).
  last=$(sed -n 's/.*"last_frame": *\([0-9]*\).*/\1/p' "$project" | head -1)
  N=$(( (last + 1) / 2 ))
  for k in 0 1 2 3; do
    f=$(( (k * N + 2) / 4 ))
    "$build/app/zooworld" --screenshot "$tmp/${n}_$k.png" --size 200x150 --frame "$f" "$project" >/dev/null
    label=""
    (( k == 0 )) && label="${n/_/ }"
    tiles+=(-label "$label  frame $f" "$tmp/${n}_$k.png")
  done
  echo "strip     $n (frames per stride $N)"
done
montage "${tiles[@]}" -font DejaVu-Sans -tile 4x -geometry +2+2 -background '#26262b' -fill '#dddddd' -pointsize 12 \
  -colors 256 "PNG8:$here/docs/images/zoo_gaits_sheet.png"
echo "wrote docs/images/zoo_gaits_sheet.png"
