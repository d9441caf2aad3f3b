#!/usr/bin/env bash
# Writes the corpus inputs that are too large to keep in git (or are not files) into OUT (tests/corpus):
# lines and strings of 20 MB, 60k numbers on one line, JSON nested 150k deep, a folder, a FIFO.
# usage: make_large.sh OUT
set -euo pipefail
base="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/base"
out="$1"
mkdir -p "$out"
cd "$out"
big() { head -c "$1" /dev/zero | tr '\0' "$2"; }   # N copies of one character

# A 20 MB token where a number is expected: the message quotes at most a few dozen characters of it.
{ printf 'OFF\n3 1 0\n0 0 0\n1 0 '; big 20000000 x; printf '\n0 1 0\n3 0 1 2\n'; } > off_long_token.off
{ printf 'v 0 0 0\nv 1 0 '; big 20000000 y; printf '\nv 0 1 0\nf 1 2 3\n'; } > obj_long_line.obj
{ printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 '; big 20000000 z; printf '\n'; } > stl_long_token.stl
{ big 20000000 x; printf '\n'; } > skeleton_long_line.txt
{ printf '0 '; big 20000000 n; printf ' 0 0\n'; } > constraints_long_token.constraints
{ big 20000000 w; printf ' 0.5\n'; } > attachment_long_token.out
# 60k numbers on one skeleton line (the split rule's work grows with a line's fields).
{ printf '0 root'; for i in $(seq 1 60000); do printf ' 0.5'; done; printf '\n'; } > skeleton_60k_numbers.txt
# Pinocchio's format with 60k fields on a line.
{ for i in $(seq 1 60000); do printf '1 '; done; printf '\n'; } > pinocchio_60k_fields.out
# A project whose JSON nests 150k levels deep, and one with a 20 MB string.
{ printf '{"format": "zooworld-project", "version": 1, "mesh": "%s/tube.off", "deep": ' "$base";
  big 150000 '['; big 150000 ']'; printf '}\n'; } > zoo_deep_nesting.zoo
{ printf '{"format": "zooworld-project", "version": 1, "mesh": "'; big 20000000 m; printf '.off"}\n'; } > zoo_long_string.zoo
{ printf '{"format": "zooworld-project", "version": 1, "mesh": "%s/tube.off", "animation": ' "$base";
  big 150000 '{"a":' ; printf '1'; big 150000 '}'; printf '}\n'; } > zoo_deep_objects.zoo
# Not files: a folder and a FIFO named like meshes (a FIFO would block a reader that opens it).
mkdir -p folder.off folder.txt
rm -f fifo.off fifo.zoo
mkfifo fifo.off fifo.zoo
