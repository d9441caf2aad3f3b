#!/usr/bin/env bash
# Regenerates the animated zoo under examples/zoo/gaits/: every zoo quadruped is rigged (`zooworld-cli rig`,
# bone-heat weights) with its hand-made skeleton (examples/zoo/NAME.txt: bear, camel, cow, elephant) or the
# automatic skeleton (`zooworld-cli skeleton`, written to examples/zoo/gaits/skeletons/NAME.txt and used as it
# is: docs/auto_skeleton.md says which needed what) and gets a generated walk (`zooworld-cli gait`, 2 cycles,
# root motion); the big ones (cow, camel, elephant, bull) also a trot and a gallop. Every project is exported to
# glTF binary and FBX (examples/zoo/gaits/exports/, not committed); each .glb is checked by the Khronos
# glTF-Validator (tools/node_modules; one run for all of them) and both are imported in Blender headless
# (scripts/blender_import_check.py, one Blender process for all of them: bone count, frame count, a moving
# skinned mesh) when node / blender are installed. The projects' .weights sidecars are not committed (bone heat is recomputed
# when a project is opened without one, about a second per animal, and they would add ~4 MB of binary that
# changes with every skeleton); the JSON projects and the automatic skeletons are. Deterministic: the same build
# writes the same files.
#
# The mesh unit is set so that the animal has its real height (the default speed of a gait follows from the
# leg length in metres: docs/gaits.md).
#
# usage: scripts/make_zoo.sh [BUILD_DIR [OUT_DIR]]
#   OUT_DIR: where the projects go (default examples/zoo/gaits; the interop.zoo_gaits test writes them into the
#   build tree). ZOO_ANIMALS="cow bear" limits it to some animals. ZOO_REQUIRE_CHECKS=1: exit 77 (skipped, for
#   ctest) when node, the validator or Blender is missing instead of leaving their checks out (and count a
#   missing zoo mesh as a failure). ZOO_CLI / ZOO_BLENDER / ZOO_NODE: the executables (default: BUILD_DIR's
#   zooworld-cli, blender / node on PATH).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build/release}"
cli="${ZOO_CLI:-$build/app/zooworld-cli}"
zoo="$here/examples/zoo"
out="${2:-$zoo/gaits}"
exports="$out/exports"
blender="${ZOO_BLENDER:-$(command -v blender || true)}"
node="${ZOO_NODE:-$(command -v node || true)}"
[[ -n "$blender" && ! -x "$blender" ]] && blender=""  # e.g. CMake's ZOO_BLENDER_EXECUTABLE-NOTFOUND
[[ -n "$node" && ! -x "$node" ]] && node=""
mkdir -p "$out" "$exports"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# name  up (the pig's file is upside down: its legs point along +y)  real height in metres (ground to the top
# of the mesh)  gaits  skeleton (hand: examples/zoo/NAME.txt; auto: the automatic skeleton, the quadruped
# template where it finds no body plan)
animals=(
  "cow y 1.5 walk,trot,gallop hand"
  "camel y 2.1 walk,trot,gallop hand"
  "elephant y 3.2 walk,trot,gallop hand"
  "bull y 1.7 walk,trot,gallop auto"
  "bear y 1.5 walk hand"
  "pig -y 0.9 walk auto"
  "elk y 2.3 walk auto"
  "diplodocus y 6.0 walk auto"
  "triceratops y 3.0 walk auto"
)
skeletons="$out/skeletons"
mkdir -p "$skeletons"

# The Khronos glTF-Validator: where scripts/setup.sh installs it (npm), or an unpacked copy in tools/.
validator=""
for d in "$here/tools/node_modules/gltf-validator" "$here/tools/gltf-validator"; do
  [[ -f "$d/index.js" ]] && { validator="$d"; break; }
done
[[ -z "$validator" ]] && echo "note      no glTF validator in tools/ (scripts/setup.sh installs it): exports not validated"
[[ -z "$node" ]] && echo "note      no node: exports not validated"
[[ -z "$blender" ]] && echo "note      no blender: exports not imported"
if [[ "${ZOO_REQUIRE_CHECKS:-0}" == 1 && ( -z "$validator" || -z "$node" || -z "$blender" ) ]]; then
  echo "skipped: the checks need node, the glTF validator and Blender"; exit 77
fi
glbs=()          # every .glb, validated in one run
blender_args=()  # FILE BONES FRAMES FPS per export, imported in one Blender process

failures=0
for entry in "${animals[@]}"; do
  read -r name up height gaits source <<<"$entry"
  if [[ -n "${ZOO_ANIMALS:-}" && " $ZOO_ANIMALS " != *" $name "* ]]; then continue; fi
  mesh="$zoo/meshes/$name.off"
  if [[ ! -f "$mesh" ]]; then
    echo "skip      $name: no mesh ($mesh; run scripts/setup.sh)"
    [[ "${ZOO_REQUIRE_CHECKS:-0}" == 1 ]] && failures=$((failures + 1))
    continue
  fi
  if [[ "$source" == hand ]]; then
    skeleton="$zoo/$name.txt"
  else
    skeleton="$skeletons/$name.txt"
    # The quadruped template where no body plan is found (the pig: docs/auto_skeleton.md).
    "$cli" skeleton "$mesh" --up "$up" --fallback quadruped -o "$skeleton" | sed -n 's/^found  */skeleton  '"$name"': /p'
  fi
  # Height of the mesh along its up axis, from `zooworld-cli info`'s bounding box (signed: -y is height too).
  axis=$(case "${up#-}" in x) echo 1 ;; z) echo 3 ;; *) echo 2 ;; esac)
  units=$("$cli" info "$mesh" | sed -n 's/^bounding box *\[\(.*\)\] \.\. \[\(.*\)\]/\1,\2/p' |
          awk -F, -v a="$axis" '{ print $(a + 3) - $a }')
  mpu=$(awk -v h="$height" -v u="$units" 'BEGIN { printf "%.6g", h / u }')
  "$cli" rig "$mesh" --skeleton "$skeleton" --up "$up" --metres-per-unit "$mpu" -o "$tmp/$name.zoo" >/dev/null
  bones=$(( $(grep -c . "$skeleton") - 2 ))
  for g in ${gaits//,/ }; do
    project="$out/${name}_$g.zoo"
    "$cli" gait "$tmp/$name.zoo" --gait "$g" --cycles 2 -o "$project" >"$tmp/gait.txt"
    sed -n 's/^gait  */gait      '"$name"': /p;s/^note  */note      '"$name"': /p' "$tmp/gait.txt"
    # The clip's frames and fps as the generator reports them (cycles × frames per cycle): what every export
    # must hold.
    read -r cycles cycle_frames fps < <(sed -n 's/^gait .*, \([0-9]*\) cycle(s) of \([0-9]*\) frames at \([0-9.]*\) fps.*/\1 \2 \3/p' "$tmp/gait.txt")
    frames=$(( cycles * cycle_frames ))
    glb="$exports/${name}_$g.glb"
    fbx="$exports/${name}_$g.fbx"
    report=$("$cli" export "$project" -o "$glb")
    "$cli" export "$project" -o "$fbx" >/dev/null
    exported=$(sed -n 's/.*(\([0-9]*\) frames.*/\1/p' <<<"$report")
    if [[ "$exported" != "$frames" ]]; then
      echo "FAILED    $glb: the export reports '$report', the gait $frames frames"; failures=$((failures + 1))
    fi
    glbs+=("$glb")
    blender_args+=("$glb" "$bones" "$frames" "$fps" "$fbx" "$bones" "$frames" "$fps")
  done
done
if [[ -n "$node" && -n "$validator" && ${#glbs[@]} -gt 0 ]]; then
  if "$node" "$here/tests/interop/validate_gltf.mjs" --validator "$validator" "${glbs[@]}" >"$tmp/validate.txt" 2>&1; then
    echo "valid     ${#glbs[@]} .glb file(s) (Khronos glTF-Validator: no error, no warning)"
  else
    echo "INVALID   (glTF-Validator)"; cat "$tmp/validate.txt"; failures=$((failures + 1))
  fi
fi
if [[ -n "$blender" && ${#blender_args[@]} -gt 0 ]]; then
  "$blender" -b --factory-startup --python-exit-code 1 --python "$here/scripts/blender_import_check.py" -- \
    "${blender_args[@]}" >"$tmp/blender.txt" 2>&1 && rc=0 || rc=$?
  grep "^BLENDER_IMPORT_CHECK OK .*:.*bones" "$tmp/blender.txt" | sed 's/^BLENDER_IMPORT_CHECK OK /blender   /' || true
  if (( rc != 0 )) || ! grep -q "^BLENDER_IMPORT_CHECK OK: $(( ${#blender_args[@]} / 4 )) of" "$tmp/blender.txt"; then
    echo "BLENDER FAILED (exit $rc)"; grep -E "BLENDER_IMPORT_CHECK FAIL|Error" "$tmp/blender.txt" | tail -20
    failures=$((failures + 1))
  fi
fi
if (( failures > 0 )); then echo "$failures check(s) failed"; exit 1; fi
echo "wrote the zoo's gait projects under $out/"
