#pragma once
// The one typed change event of the document's data (Document::changed), after Tiled's ChangeEvent: every
// change of the data — by an edit, an undo or redo, a reset, a rig arriving — is announced once, and its parts
// say what it touched. A view that draws several parts handles them in the order of the enum (a reset first),
// the order in which it would have heard separate signals.
//
// View state (selection, display, mouse mode, axis, edit mode, snap, the current frame, key selection,
// auto-key, weight paint mode and settings) is not data: it keeps its own signals (Document::selectionChanged,
// ...), as do the document's file state (modifiedChanged, projectPathChanged) and its status messages.
#include <QMetaType>
#include <iterator>

namespace zoo::ui {

struct DocumentChange {
  enum Part : unsigned {
    Reset = 1u << 0,        ///< everything (a new mesh, an opened project, cleared): views rebuild all their state
                            ///< and frame the scene; a reset carries every other part too
    PseudoEdits = 1u << 1,  ///< δ, per-bone δ or pseudo-vertex offsets
    Mesh = 1u << 2,         ///< the rest mesh
    Skeleton = 1u << 3,     ///< the rest skeleton (joints, names, hierarchy)
    Handles = 1u << 4,      ///< the handle set (the keys of the targets; not their positions)
    Pose = 1u << 5,         ///< the posed joints, and the posed surface when `surface` is true
    UpAxis = 1u << 6,
    Clip = 1u << 7,  ///< keys, tracks, fps, range
    RefineSurface = 1u << 8,
    Weights = 1u << 9,  ///< the skin weights (a dab, a weight tool, an import, undo)
  };
  unsigned parts = 0;
  /// With Pose: the posed surface moved too (false: only the joints did, nothing to upload).
  bool surface = false;
  /// The joint the change is about (a dragged control point, a rotated joint), or -1: several or none.
  int joint = -1;

  bool has(Part p) const { return (parts & p) != 0; }
  /// Any of the parts in `mask` (e.g. Skeleton | Handles).
  bool any(unsigned mask) const { return (parts & mask) != 0; }
  /// Every part, as a reset announces.
  static constexpr unsigned kEverything =
      Reset | PseudoEdits | Mesh | Skeleton | Handles | Pose | UpAxis | Clip | RefineSurface | Weights;
};

/// The one joint whose entry differs between two joint-keyed maps (added, removed or another value), or -1 when
/// none or several do: DocumentChange::joint of a change of the handle targets or the rotations.
template <class Map, class Equal>
int only_changed_joint(const Map& a, const Map& b, Equal equal) {
  int found = -1;
  auto i = a.begin(), k = b.begin();
  while (i != a.end() || k != b.end()) {
    int j;
    if (k == b.end() || (i != a.end() && i->first < k->first)) {
      j = (i++)->first;
    } else if (i == a.end() || k->first < i->first) {
      j = (k++)->first;
    } else {
      const bool same = equal(i->second, k->second);
      j = i->first;
      ++i;
      ++k;
      if (same) continue;
    }
    if (found >= 0) return -1;
    found = j;
  }
  return found;
}

}  // namespace zoo::ui

Q_DECLARE_METATYPE(zoo::ui::DocumentChange)
