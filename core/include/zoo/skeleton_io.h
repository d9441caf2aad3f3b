#pragma once
// Reading and writing skeleton files.
//
// 1. The original prototype's text format ("pinocchino_skeleton.txt"):
//
//      node_name x y z previous_node_name                      <- optional header line
//      0 starting point 0.0 0.2416 0.7927                      <- the root: no parent name
//      1 spine.004 0.0 0.4085 0.7928 starting point
//      11 spine.002 -0.0021 0.7014 0.7851 spine.003            <- lines need not be in index order,
//      2 spine.003 0.0 0.5555 0.7567 spine.004                 <- and a parent may come after its child
//
//    One line per joint: `index name x y z parentName`. Tokens are separated by blanks (spaces/tabs); a name
//    is one or more tokens and keeps single spaces between them ("starting point"). Blank lines, lines whose
//    first character (after blanks) is '#', a UTF-8 byte-order mark and CR line ends are ignored.
//    The header is recognised on the first non-blank line only: its first token is not an integer and it
//    contains the tokens `x y z` (any case) in a row. Any other line whose first token is not a
//    non-negative integer is garbage (ParseError).
//
//    Where the coordinates are (the split rule). Because names may contain blanks on BOTH sides of the
//    coordinates, a line such as `5 toe 2 0.1 0.2 0.3 foot` has several readings when a name contains
//    numeric tokens. The rule:
//      a. A split is a position i >= 2 (the name has at least one token) such that tokens i, i+1, i+2 are
//         all numbers (anything strtod reads completely, so `nan` and `inf` count, and are then rejected as
//         non-finite). The name is tokens 1..i-1, the parent name is tokens i+3..end (empty: the root).
//      b. A line with exactly one split is read that way. A line with none is an error (missing fields /
//         coordinate not a number).
//      c. After ALL lines have been read, splits of ambiguous lines are narrowed to those whose parent part
//         is empty or is the name of some other line under one of its still possible splits; this repeats
//         until nothing changes (so two ambiguous lines can resolve each other).
//      d. If several splits remain, a split with a parent beats the root split (a file has one root but
//         many children), and then the one with the LONGEST name (the rightmost run of three numbers) is
//         taken: numeric tokens are more likely a name's suffix ("toe 2") than a parent's prefix. If none of
//         a line's splits resolves, the rightmost one is taken and validation reports the unknown parent.
//      So `5 toe 2 0.1 0.2 0.3 foot` is joint "toe 2" at (0.1, 0.2, 0.3) under "foot" (if "0.3 foot" is no
//      joint's name), and a root line `0 bone 1 2 3 4` is "bone 1" at (2, 3, 4) (unless a joint is named "4").
//    write_skeleton checks that every file it writes reads back to the same skeleton under this rule.
//
// 2. Pinocchio's `skeleton.out`: one line per joint `index x y z parentIndex`, parentIndex −1 for the root.
//    Joints get the names "joint<index>".
//
// Joint order: a Skeleton's joints are stored in ascending file index (so file indices 0..n-1 keep their
// numbers; gaps such as 0, 5, 7 are closed up). Bones are then numbered in joint order, skipping the root
// (skeleton.h) — for the original's bear (root = joint 0) that is Pinocchio's "sequence of bone formation".
//
// Errors: every fault is a ParseError "FILE:LINE: what" found BEFORE the Skeleton is constructed:
// empty file (no joints), garbage line, missing fields, a coordinate that is not a number, a non-finite
// coordinate, duplicate index, duplicate name, unknown parent (named), a joint that is its own parent,
// a second root (both named), no root, a parent cycle (the cycle is listed). IoError if the file cannot be
// opened. Messages name the joint and the line, e.g.
//   "bear.txt:7: parent 'spine.099' of joint 'thigh.L' is not defined".
#include <string>

#include "zoo/skeleton.h"

namespace zoo {

/// Which skeleton file format a file holds.
enum class SkeletonFormat {
  Text,       ///< the original's `index name x y z parentName` (with optional header)
  Pinocchio,  ///< Pinocchio's skeleton.out `index x y z parentIndex`
};

/// Guesses the format from the content: Pinocchio if every joint line is exactly five numeric tokens, the
/// first and the last integers (the header of the text format never matches); otherwise Text.
/// @param[in] text  whole file content
SkeletonFormat detect_skeleton_format(const std::string& text);

/// Reads a skeleton file of either format (detect_skeleton_format on its content).
/// @param[in] path  file to read
/// @return validated skeleton, joints in ascending file index
/// @throws IoError (cannot open), ParseError (see the list above)
Skeleton read_skeleton(const std::string& path);

/// Reads the original's text format (see the top of this file).
/// @param[in] path  file to read
/// @throws IoError, ParseError
Skeleton read_skeleton_text(const std::string& path);

/// Parses text-format content; `source_name` is the file name used in error messages.
/// @param[in] text         whole content
/// @param[in] source_name  name used as FILE in "FILE:LINE: ..." messages
Skeleton parse_skeleton_text(const std::string& text, const std::string& source_name);

/// Reads Pinocchio's skeleton.out (`index x y z parentIndex`, −1 for the root); names "joint<index>".
/// @param[in] path  file to read
/// @throws IoError, ParseError
Skeleton read_pinocchio_skeleton(const std::string& path);

/// Parses skeleton.out content; `source_name` is used in error messages.
Skeleton parse_pinocchio_skeleton(const std::string& text, const std::string& source_name);

/// The text format of `skeleton` as written by write_skeleton: the header line, then one line per joint in
/// joint order, `index name x y z parentName` with index = joint index and coordinates in the shortest form
/// that reads back to the identical double.
/// @throws InvalidInput if a name cannot be written so that it reads back unchanged: empty, containing a
///         line break, tab or '\0', leading/trailing/double spaces, or a name whose numeric tokens make the
///         line read differently (checked by parsing the result).
std::string format_skeleton_text(const Skeleton& skeleton);

/// Writes the original's text format (format_skeleton_text) ATOMICALLY: to a temporary file beside `path`,
/// renamed onto `path` once complete, so a failed write leaves an existing file intact.
/// @param[in] path      target file
/// @param[in] skeleton  skeleton to write
/// @throws InvalidInput (unwritable name, see format_skeleton_text), IoError (cannot create, write or rename)
void write_skeleton(const std::string& path, const Skeleton& skeleton);

/// Writes Pinocchio's skeleton.out (`index x y z parentIndex`, one line per joint in joint order), atomically.
/// @throws IoError
void write_pinocchio_skeleton(const std::string& path, const Skeleton& skeleton);

}  // namespace zoo
