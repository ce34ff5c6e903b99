#pragma once
// The workspace: panels docked in a left column, a right column and a bottom strip, laid out from
// the window's size every frame; the viewport is the free rectangle between them, and the scene
// is drawn, picked and framed there, so no panel ever covers the model. Columns are resized by
// dragging their inner edge and the strip folds away; a column too short for its panels shows
// them as tabs. View > Panels toggles each panel, View > Reset layout restores the default.
#include "editor_context.h"

#include <array>
#include <span>
#include <string_view>

namespace phong {

enum class PanelColumn { Left, Right, Bottom };

// One row per panel: where it goes, the height it wants when stacked (UI pixels at scale 1) and
// what draws it. The menu's toggles, the layout and the tests all read this table.
struct PanelInfo {
    PanelId id;
    const char* name;
    PanelColumn column;
    float preferredHeight;
    void (*draw)(EditorContext&);
};
std::span<const PanelInfo> panelTable();

// Where everything goes for a display of `display` UI pixels below a menu bar of `top` pixels and
// above a status bar of `status` pixels (the message bar: it has a place of its own, so a
// message never covers the scene).
struct WorkspaceLayout {
    UiRect left, right, bottom, viewport, status;
};
WorkspaceLayout computeLayout(ImVec2 display, float top, float status, const WorkspaceState& state, float scale);

// Draws the column windows with their panels (reading back any edge the user dragged) and sets
// c.viewportRect. Call once a frame, after the menu bar.
void drawWorkspace(EditorContext& c);

} // namespace phong
