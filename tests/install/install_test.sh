#!/usr/bin/env bash
# Installs the build into a temporary prefix (`cmake --install`) and packs it (`cpack -G DEB`), then runs the
# installed programs from both: `zooworld-cli --version` (the project's version), `zooworld-cli info` and
# `zooworld --screenshot` on the installed example, and checks that the desktop entry's Exec and Icon exist.
# usage: install_test.sh BUILD_DIR EXPECTED_VERSION
set -euo pipefail
build="$1"
version="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

# Runs the programs installed under PREFIX (a folder with bin/ and share/).
check_prefix() {
  local prefix="$1" what="$2"
  local cli="$prefix/bin/zooworld-cli" editor="$prefix/bin/zooworld"
  [ -x "$cli" ] || fail "$what: $cli is missing"
  [ -x "$editor" ] || fail "$what: $editor is missing"
  local out
  out="$("$cli" --version)"
  [ "$out" = "zooworld-cli $version" ] || fail "$what: zooworld-cli --version printed '$out', expected 'zooworld-cli $version'"
  out="$("$editor" --version)"
  echo "$out" | grep -q "$version" || fail "$what: zooworld --version printed '$out'"

  local desktop="$prefix/share/applications/zooworld.desktop"
  [ -f "$desktop" ] || fail "$what: no desktop entry at $desktop"
  local exec icon
  exec="$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")"
  [ -x "$prefix/bin/$exec" ] || fail "$what: the desktop entry's Exec=$exec is not an installed program"
  icon="$(sed -n 's/^Icon=//p' "$desktop")"
  [ -f "$prefix/share/icons/hicolor/scalable/apps/$icon.svg" ] || fail "$what: the desktop entry's Icon=$icon is not installed"
  [ -f "$prefix/share/zooworld/shaders/surface.frag" ] || fail "$what: shaders are not installed"
  [ -f "$prefix/share/doc/zooworld/README.md" ] || fail "$what: README is not installed"
  [ -f "$prefix/share/doc/zooworld/project_format.md" ] || fail "$what: docs are not installed"

  local ex="$prefix/share/zooworld/examples/zoo"
  [ -f "$ex/bear_walk.zoo" ] || fail "$what: the example project is not installed"
  [ -f "$ex/meshes/bear.off" ] || fail "$what: the example's mesh is not installed (examples/fetch_zoo.sh)"
  "$cli" info "$ex/meshes/bear.off" >/dev/null || fail "$what: zooworld-cli info on the installed example failed"
  "$cli" pose "$ex/bear_walk.zoo" --frame 6 -o "$tmp/$what-frame6.obj" >/dev/null \
    || fail "$what: zooworld-cli pose on the installed example failed"
  [ -s "$tmp/$what-frame6.obj" ] || fail "$what: zooworld-cli pose wrote nothing"
  sh "$here/../ui/run_with_display.sh" "$editor" --screenshot "$tmp/$what.png" --size 320x240 --frame 6 \
    "$ex/bear_walk.zoo" >/dev/null || fail "$what: zooworld --screenshot on the installed example failed"
  [ -s "$tmp/$what.png" ] || fail "$what: zooworld --screenshot wrote no image"
  echo "install_test: $what: programs, desktop entry, icon, shaders, docs and example all work"
}

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
check_prefix "$tmp/prefix" "cmake --install"

(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pkg" >/dev/null)
deb="$(ls "$tmp"/pkg/zooworld_*.deb 2>/dev/null | head -n 1)"
[ -n "$deb" ] || fail "cpack -G DEB made no package"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "$depends" | grep -q "libqt6" || fail "the package's Depends lacks the Qt libraries: '$depends'"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "the package's version is not $version"
dpkg-deb -x "$deb" "$tmp/root"
check_prefix "$tmp/root/usr" "cpack DEB"
echo "install_test: $(basename "$deb") ($(du -h "$deb" | cut -f1)), Depends: $depends"
