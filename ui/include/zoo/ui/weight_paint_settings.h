#pragma once
// The weight paint brush as the editor keeps it (view state: not undoable, not saved with a project).
// The brush itself is zoo::WeightBrush (core/include/zoo/weight_brush.h); the stroke is Document's
// (document_weights.cpp) and the mouse is WeightPaintTool's (weight_paint_tool.h).
#include "zoo/weight_brush.h"

namespace zoo::ui {

struct WeightPaintSettings {
  BrushMode mode = BrushMode::Add;
  BrushFalloff falloff = BrushFalloff::Smooth;
  bool world_radius = false;   ///< false: radius_px on the screen (the world radius follows the zoom)
  double radius_px = 40;       ///< screen radius, logical pixels (1..1000)
  double radius_world = 0.05;  ///< world radius, mesh units (> 0)
  double strength = 0.5;       ///< [0, 1]
  double value = 1.0;          ///< the brush weight of add / subtract / replace, [0, 1]
  bool mirror = false;         ///< X-mirror: the .L ↔ .R twin bone at the mirror vertex too
  bool operator==(const WeightPaintSettings&) const = default;
};

}  // namespace zoo::ui
