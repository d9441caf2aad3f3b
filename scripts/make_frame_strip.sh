#!/usr/bin/env bash
# Renders the README's frame strip of the bear walk (docs/images/bear_walk_strip.png): every 4th frame of
# examples/zoo/bear_walk.zoo posed by `zooworld-cli pose --frame N` (the same bake as every exporter), each
# drawn by `zooworld --screenshot`, then put side by side with ImageMagick's montage (not a project
# dependency: apt-get install imagemagick). Needs a display or xvfb-run. Usage: scripts/make_frame_strip.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build/release}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
run=()
[[ -z "${DISPLAY:-}" ]] && run=(xvfb-run -a)
frames=()
for f in 0 4 8 12 16 20; do
  "$build/app/zooworld-cli" pose "$here/examples/zoo/bear_walk.zoo" --frame "$f" -o "$tmp/f$f.obj" >/dev/null
  "${run[@]}" "$build/app/zooworld" --screenshot "$tmp/f$f.png" --size 320x360 --view -75,12 "$tmp/f$f.obj"
  frames+=("$tmp/f$f.png")
done
montage "${frames[@]}" -tile 6x1 -geometry +2+0 -background '#26262b' "$here/docs/images/bear_walk_strip.png"
echo "wrote docs/images/bear_walk_strip.png"
