#pragma once
// The A/B compare: "Hold as A" keeps the material side of the scene (its materials, the parts'
// assignments, the shading model and energy normalisation); the viewport then shows A left of a
// split line and the current state right of it, both with the current model, camera and lights,
// so they are lit and seen identically. Phong against Blinn-Phong or Gouraud is the same thing:
// hold, change the shading model, compare.
#include "editor_context.h"

namespace phong {

void holdAsA(EditorContext& c);
// The current state takes A's material side (one undo step) and A takes the current one's.
void swapAB(EditorContext& c);
void stopComparing(EditorContext& c);
// Brings A's view, lights and model up to date with the current scene; call once a frame before
// drawing. Copies into A's existing storage, so an unchanged scene allocates nothing.
void syncCompare(EditorContext& c);

} // namespace phong
