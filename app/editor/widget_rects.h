#pragma once
// Screen rectangles of named widgets, noted as the panels draw them. Only the UI tests attach
// one (to aim synthetic clicks at a slider or a button); in the editor the pointer stays null
// and noting costs a branch.
#include <imgui.h>
#include <map>
#include <string>

namespace phong {

struct WidgetRect {
    ImVec2 min, max;
    ImVec2 centre() const { return {(min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f}; }
};

using WidgetRects = std::map<std::string, WidgetRect>;

} // namespace phong
