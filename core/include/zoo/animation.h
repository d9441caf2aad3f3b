#pragma once
// The animation: the clip model (zoo/animation_clip.h), its JSON form in a project (zoo/animation_json.h) and
// baking it into per-frame bone transforms (zoo/animation_bake.h).
#include "zoo/animation_bake.h"
#include "zoo/animation_clip.h"
#include "zoo/animation_json.h"
