#include "workspace.h"

#include "panels.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace phong {
namespace {

constexpr PanelInfo kPanels[] = {
    {PanelId::Parts, "Parts and materials", PanelColumn::Left, 225.0f, drawPartsPanel},
    {PanelId::Material, "Material", PanelColumn::Left, 250.0f, drawMaterialPanel},
    {PanelId::Lighting, "Lighting", PanelColumn::Left, 300.0f, drawLightingPanel},
    {PanelId::View, "View", PanelColumn::Right, 330.0f, drawViewPanel},
    {PanelId::Transform, "Transform", PanelColumn::Right, 260.0f, drawTransformPanel},
    {PanelId::History, "History", PanelColumn::Right, 160.0f, drawHistoryPanel},
    {PanelId::Presets, "Presets", PanelColumn::Bottom, 0.0f, drawPresetsPanel},
    {PanelId::Session, "Session", PanelColumn::Bottom, 0.0f, drawSessionPanel},
    {PanelId::Inspector, "Inspector", PanelColumn::Bottom, 0.0f, drawInspectorPanel},
    {PanelId::Lobe, "Lobe", PanelColumn::Bottom, 0.0f, drawLobePanel},
    {PanelId::Fit, "Fit", PanelColumn::Bottom, 0.0f, drawFitPanel},
};

// The smallest viewport the columns leave, as a share of the display: they give way first.
constexpr float kMinViewportShare = 0.4f;
constexpr float kMinColumn = 160.0f, kMinStrip = 90.0f;

bool anyShown(const WorkspaceState& state, PanelColumn column) {
    for (const PanelInfo& p : kPanels)
        if (p.column == column && state.shown[static_cast<std::size_t>(p.id)]) return true;
    return false;
}

// The tab flag that brings panel `id` to the front when a reveal asked for it.
ImGuiTabItemFlags revealFlag(const EditorContext& c, PanelId id) {
    return c.workspace.revealRequest == static_cast<int>(id) ? ImGuiTabItemFlags_SetSelected : 0;
}

// What is under the mouse stays where it is: the current window's content keeps its height
// (padded with space at its end) while the mouse is over it, so a list that gets shorter cannot
// make ImGui clamp the scroll and move the rest. Call after the window's last item.
void keepHeightUnderTheMouse(float& keptHeight) {
    const float used = ImGui::GetCursorPosY();
    if (ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows)) {
        if (used < keptHeight) ImGui::Dummy(ImVec2(1.0f, keptHeight - used));
        keptHeight = std::max(keptHeight, used);
    } else {
        keptHeight = used;
    }
}

// The shown panels of `column` as tabs, each drawing into its own scrolling child.
void drawTabs(EditorContext& c, PanelColumn column, float& keptHeight) {
    if (!ImGui::BeginTabBar("tabs")) return;
    for (const PanelInfo& p : kPanels) {
        if (p.column != column || !c.workspace.shown[static_cast<std::size_t>(p.id)]) continue;
        if (ImGui::BeginTabItem(p.name, nullptr, revealFlag(c, p.id))) {
            // A column's tab scrolls sideways when too narrow for its controls (kColumnFlags); the
            // strip is wide, and a long line of text there is no reason for a scrollbar.
            ImGui::BeginChild("contents", ImVec2(0.0f, 0.0f), false,
                              column == PanelColumn::Bottom ? ImGuiWindowFlags_None : ImGuiWindowFlags_HorizontalScrollbar);
            p.draw(c);
            keepHeightUnderTheMouse(keptHeight);
            ImGui::EndChild();
            ImGui::EndTabItem();
        }
    }
    ImGui::EndTabBar();
}

// A column too narrow for its contents (a large UI scale on a small window) scrolls sideways: no
// control is ever out of reach.
constexpr ImGuiWindowFlags kColumnFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_HorizontalScrollbar;

// One column window: its panels stacked under headers when they fit, as tabs when they do not.
// `width` is set only when the user dragged the column's edge: a column the layout narrowed to
// fit a small window keeps the share it had.
void drawColumn(EditorContext& c, PanelColumn column, const char* windowName, const UiRect& rect, float minWidth,
                float maxWidth, std::optional<float>& width, float& keptHeight) {
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.w, rect.h), ImGuiCond_Always);
    // The limits hold a drag, never the width the layout chose: a clamped width would read as a drag.
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(minWidth, rect.w), rect.h), ImVec2(std::max({minWidth, maxWidth, rect.w}), rect.h));
    if (ImGui::Begin(windowName, nullptr, kColumnFlags)) {
        // A dragged edge is the new width from the next frame on (ImGui keeps sizes in whole pixels:
        // a difference within one is its rounding of the layout's width, not a drag).
        if (std::abs(ImGui::GetWindowWidth() - rect.w) > 1.5f) width = ImGui::GetWindowWidth();
        const float scale = uiScale();
        float wanted = 0.0f;
        for (const PanelInfo& p : kPanels)
            if (p.column == column && c.workspace.shown[static_cast<std::size_t>(p.id)]) wanted += p.preferredHeight * scale;
        if (wanted > rect.h) {
            drawTabs(c, column, keptHeight);
        } else {
            for (const PanelInfo& p : kPanels) {
                if (p.column != column || !c.workspace.shown[static_cast<std::size_t>(p.id)]) continue;
                ImGui::PushID(p.name);
                if (revealFlag(c, p.id) != 0) {
                    ImGui::SetNextItemOpen(true);
                    ImGui::SetScrollHereY(0.0f);
                }
                if (ImGui::CollapsingHeader(p.name, ImGuiTreeNodeFlags_DefaultOpen)) p.draw(c);
                ImGui::PopID();
            }
            keepHeightUnderTheMouse(keptHeight);
        }
    }
    ImGui::End();
}

} // namespace

std::span<const PanelInfo> panelTable() { return kPanels; }

WorkspaceLayout computeLayout(ImVec2 display, float top, float status, const WorkspaceState& state, float scale) {
    WorkspaceLayout l;
    const float height = std::max(0.0f, display.y - top - status);
    l.status = {0.0f, top + height, display.x, status};
    float left = anyShown(state, PanelColumn::Left) ? std::max(state.leftShare * display.x * scale, kMinColumn * scale) : 0.0f;
    float right = anyShown(state, PanelColumn::Right) ? std::max(state.rightShare * display.x * scale, kMinColumn * scale) : 0.0f;
    // The columns give way to keep the viewport usable: each keeps its share of what is left.
    const float maxColumns = display.x * (1.0f - kMinViewportShare);
    if (left + right > maxColumns && left + right > 0.0f) {
        const float k = maxColumns / (left + right);
        left *= k;
        right *= k;
    }
    float bottom = 0.0f;
    if (anyShown(state, PanelColumn::Bottom))
        bottom = state.bottomOpen ? std::min(std::max(state.bottomShare * height * scale, kMinStrip * scale),
                                             height * (1.0f - kMinViewportShare))
                                  : ImGui::GetFrameHeight();
    l.left = {0.0f, top, left, height};
    l.right = {display.x - right, top, right, height};
    l.bottom = {left, top + height - bottom, display.x - left - right, bottom};
    l.viewport = {left, top, std::max(1.0f, display.x - left - right), std::max(1.0f, height - bottom)};
    return l;
}

void drawWorkspace(EditorContext& c) {
    WorkspaceState& s = c.workspace;
    const ImGuiIO& io = ImGui::GetIO();
    const float scale = uiScale();
    const float top = ImGui::GetFrameHeight(); // the menu bar
    const float status = ImGui::GetFrameHeight(); // one line, as tall as the menu bar
    const WorkspaceLayout l = computeLayout(io.DisplaySize, top, status, s, scale);
    const float maxColumn = io.DisplaySize.x * (1.0f - kMinViewportShare) * 0.5f;
    const float shareOf = std::max(io.DisplaySize.x * scale, 1.0f); // a width's share at scale 1
    if (l.left.w > 0.0f) {
        std::optional<float> dragged;
        drawColumn(c, PanelColumn::Left, "##left column", l.left, kMinColumn * scale, maxColumn, dragged, s.leftKeptHeight);
        if (dragged) s.leftShare = *dragged / shareOf;
    }
    if (l.right.w > 0.0f) {
        std::optional<float> dragged;
        drawColumn(c, PanelColumn::Right, "##right column", l.right, kMinColumn * scale, maxColumn, dragged, s.rightKeptHeight);
        if (dragged) s.rightShare = *dragged / shareOf;
    }
    if (l.bottom.h > 0.0f) {
        // The strip: Presets and Session as tabs under a title bar that folds it away. Its top
        // edge resizes it (ImGui's edge resize, held to the strip's width), as the columns' inner edges do.
        const float height = std::max(1.0f, io.DisplaySize.y - top - status);
        ImGui::SetNextWindowPos(ImVec2(l.bottom.x, l.bottom.y), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(l.bottom.w, l.bottom.h), ImGuiCond_Always);
        if (s.bottomOpen)
            ImGui::SetNextWindowSizeConstraints(ImVec2(l.bottom.w, std::min(kMinStrip * scale, l.bottom.h)),
                                                ImVec2(l.bottom.w, std::max({kMinStrip * scale, height * (1.0f - kMinViewportShare), l.bottom.h})));
        ImGui::SetNextWindowCollapsed(!s.bottomOpen, ImGuiCond_Always);
        const bool open = ImGui::Begin("Presets, session, inspector, lobe and fit###bottom strip", nullptr,
                                       ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoBringToFrontOnFocus);
        const bool wasOpen = s.bottomOpen;
        s.bottomOpen = !ImGui::IsWindowCollapsed();
        if (wasOpen && s.bottomOpen && std::abs(ImGui::GetWindowHeight() - l.bottom.h) > 1.5f)
            s.bottomShare = ImGui::GetWindowHeight() / (height * scale);
        if (open) drawTabs(c, PanelColumn::Bottom, s.bottomKeptHeight);
        ImGui::End();
    }
    s.revealRequest = -1;
    c.viewportRect = l.viewport;
    c.statusRect = l.status;
}

} // namespace phong
