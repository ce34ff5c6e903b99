// History: every edit as a line; the current position marked; click a line to go back or forward to it.
#include "panels.h"

namespace phong {

void drawHistoryPanel(EditorContext& c) {
    const History& history = c.document.history();
    if (ImGui::Button("Undo")) c.document.undo();
    ImGui::SameLine();
    if (ImGui::Button("Redo")) c.document.redo();
    ImGui::SameLine();
    ImGui::TextDisabled(history.size() == 1 ? "%zu step" : "%zu steps", history.size());
    const bool changed = c.historyLabelsRevision != c.document.revision();
    if (changed) { // labels are made per edit, not per frame
        c.historyLabels.clear();
        // A colour's numbers as its panel shows them (sRGB under sRGB output), not as stored.
        const OutputEncoding colours = c.document.scene().output;
        for (std::size_t i = 0; i < history.size(); ++i) {
            const Command& step = history.at(i);
            const auto* set = dynamic_cast<const SetPropertyCommand*>(&step);
            c.historyLabels.push_back(set ? set->labelShowingColoursIn(colours) : step.label());
        }
        c.historyLabelsRevision = c.document.revision();
    }
    ImGui::BeginChild("steps");
    std::size_t target = history.cursor();
    if (ImGui::Selectable("(start)", history.cursor() == 0)) target = 0;
    for (std::size_t i = 0; i < history.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const bool done = i < history.cursor();
        if (!done) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(c.historyLabels[i].c_str(), i + 1 == history.cursor())) target = i + 1;
        if (changed && i + 1 == history.cursor()) ImGui::SetScrollHereY(1.0f); // the newest step stays in view
        if (!done) ImGui::PopStyleColor();
        ImGui::PopID();
    }
    ImGui::EndChild();
    while (c.document.history().cursor() > target && c.document.undo()) {}
    while (c.document.history().cursor() < target && c.document.redo()) {}
}

void drawHelpWindow(EditorContext& c) {
    if (!c.showHelp) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::Begin("Help", &c.showHelp, ImGuiWindowFlags_AlwaysAutoResize)) return ImGui::End();
    constexpr const char* kShortcuts[][2] = {
        {"Left drag", "orbit the camera"},
        {"Right or middle drag", "pan"},
        {"Wheel", "zoom"},
        {"F", "frame the model"},
        {"Shift + left drag", "move the model"},
        {"Ctrl + left drag", "rotate the model"},
        {"Ctrl + wheel", "scale the model"},
        {"Click a light marker", "select it; drag to move it"},
        {"Alt + drag a light marker", "move it nearer (down) or farther (up) along the view"},
        {"L", "the next built-in light rig"},
        {"Drag the A/B split line", "move the split (View > Compare A/B)"},
        {"Hover, click (Inspector tab)", "read a pixel's terms; pin it"},
        {"Ctrl+N", "new scene"},
        {"Ctrl+O", "open a file"},
        {"Ctrl+S", "save the scene (asks where the first time)"},
        {"Ctrl+Shift+S", "save the scene as"},
        {"Ctrl+Q", "quit (asks first when work would be lost)"},
        {"Ctrl+Z", "undo"},
        {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
        {"Ctrl+click a slider", "type a value"},
        {"F12", "save a screenshot of the viewport"},
        {"F5", "reload shaders (with --shader-dir)"},
        {"F1", "this help"},
        {"Drop a file", "open a scene, a model (.obj, .gltf, .glb), an .mtl, a preset or a session"},
        {"Drop an image", "the selected material's map (the map row under the mouse, else map_Kd)"},
    };
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
        for (const auto& row : kShortcuts) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row[0]);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row[1]);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

} // namespace phong
