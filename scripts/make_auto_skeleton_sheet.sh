#!/usr/bin/env bash
# Renders the README's contact sheet of the automatic skeleton (docs/images/auto_skeleton_sheet.png): each zoo
# animal rigged by `zooworld-cli rig MESH --skeleton auto` (Y-up, as the zoo meshes are), drawn with its
# skeleton by `zooworld --screenshot`, labelled and tiled with ImageMagick's montage (setup installs it).
# Needs a display or xvfb-run. Usage: scripts/make_auto_skeleton_sheet.sh [BUILD_DIR] [ANIMAL...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build/release}"
shift || true
animals=("$@")
[[ ${#animals[@]} -eq 0 ]] && animals=(bull camel cow diplodocus elephant elk pig triceratops bear dino armadillo)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
run=()
[[ -z "${DISPLAY:-}" ]] && run=(xvfb-run -a -s "-screen 0 1280x1024x24")
tiles=()
for a in "${animals[@]}"; do
  if "$build/app/zooworld-cli" rig "$here/examples/zoo/meshes/$a.off" --skeleton auto -o "$tmp/$a.zoo" \
       >"$tmp/$a.log" 2>&1; then
    "${run[@]}" "$build/app/zooworld" --screenshot "$tmp/$a.png" --size 360x300 "$tmp/$a.zoo"
    tiles+=(-label "$a" "$tmp/$a.png")
  else
    echo "$a: $(tail -1 "$tmp/$a.log")" >&2
  fi
done
montage "${tiles[@]}" -font DejaVu-Sans -tile 4x -geometry +2+2 -background '#26262b' -fill '#dddddd' -pointsize 16 \
  "$here/docs/images/auto_skeleton_sheet.png"
echo "wrote docs/images/auto_skeleton_sheet.png"
