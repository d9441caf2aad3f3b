#!/usr/bin/env bash
# Extracts the zoo meshes used by the examples, tests and benchmarks from Debian's libcgal-demo
# (/usr/share/doc/libcgal-dev/data.tar.gz) into examples/zoo/meshes/ (ignored by git). Idempotent.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dest="$here/zoo/meshes"
archive=/usr/share/doc/libcgal-dev/data.tar.gz
animals=(armadillo bear bull camel cow diplodocus dino elephant elk lion pig triceratops)
mkdir -p "$dest"
need=()
for a in "${animals[@]}"; do [ -s "$dest/$a.off" ] || need+=("data/meshes/$a.off"); done
[ ${#need[@]} -eq 0 ] && exit 0
if [ ! -f "$archive" ]; then
  echo "fetch_zoo: $archive not found: install Debian's libcgal-demo (scripts/setup.sh does)" >&2
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
tar -xzf "$archive" -C "$tmp" "${need[@]}"
for f in "${need[@]}"; do mv "$tmp/$f" "$dest/"; done
echo "fetch_zoo: extracted ${#need[@]} zoo meshes into $dest"
