#pragma once
// A preset's clickable thumbnail with its name under it, shared by the Presets panel's groups.
#include "editor_context.h"

namespace phong {

inline constexpr float kThumb = 48.0f; // a tile's side at UI scale 1

// Returns true when clicked. `group` and the material's name make its ID. A preset `fitted` to
// a measured material is drawn as it was fitted (its shading, energy-normalised) and says how
// well it fits.
bool presetTile(EditorContext& c, const Material& m, const char* group, const MeasuredPreset* fitted = nullptr);

// The Presets panel's Measured group (measured_presets_group.cpp).
void drawMeasuredPresets(EditorContext& c);

} // namespace phong
