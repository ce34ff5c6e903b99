// Presets: the built-in library, the user's folder and the fits to measured materials
// (measured_presets_group.cpp), each with a rendered thumbnail; a click
// applies one to the selected material; save the selected material under a name (asking before
// overwriting); delete; preset and .mtl files by path.
#include "file_actions.h"
#include "panels.h"
#include "edit_widgets.h"
#include "preset_tile.h"

#include <cstdio>
#include <imgui_internal.h> // RenderTextEllipsis

namespace phong {

// One clickable thumbnail with the name under it; returns true when clicked. `group` and the
// material's name make its ID, so no string is built per frame. A preset `fitted` to a measured
// material is drawn as it was fitted (its shading, energy-normalised) and says how well it fits.
bool presetTile(EditorContext& c, const Material& m, const char* group, const MeasuredPreset* fitted) {
    const std::string& target = c.selectedMaterial;
    ImGui::PushID(group);
    ImGui::PushID(m.name.c_str());
    ImGui::BeginGroup();
    const float size = kThumb * uiScale();
    // Keyed by group and name: a tile keeps its texture while the list around it changes.
    char key[160];
    std::snprintf(key, sizeof key, "preset:%s%s", group, m.name.c_str());
    const ImTextureID texture = fitted ? c.services->thumbnail(key, m, fitted->shading, true) : c.services->thumbnail(key, m);
    bool clicked;
    if (texture) {
        clicked = ImGui::ImageButton(texture, ImVec2(size, size), ImVec2(0, 0), ImVec2(1, 1), 2);
    } else {
        clicked = ImGui::Button("##swatch", ImVec2(size + 4, size + 4));
    }
    if (c.widgetRects) c.note(std::string(group) + m.name);
    // Applied: the selected material carries this preset's name (applying copies it). Modified:
    // it was edited since. Read from the scene each frame, so undo, redo and playback keep it right.
    const Material* selected = c.document.scene().findMaterial(target);
    const bool applied = selected && selected->name == m.name;
    const bool modified = applied && !(*selected == m);
    if (applied) {
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        ImDrawList* draw = ImGui::GetWindowDrawList();
        draw->AddRect(min, max, ImGui::GetColorU32(ImGuiCol_CheckMark), 0.0f, 0, 2.0f);
        if (modified) {
            const float r = 4.0f * uiScale();
            draw->AddCircleFilled(ImVec2(max.x - r - 3.0f, min.y + r + 3.0f), r, IM_COL32(255, 170, 40, 255));
            if (c.widgetRects) c.note("presets.modified." + std::string(group) + m.name);
        }
    }
    if (ImGui::IsItemHovered() && fitted) {
        char published[64] = "";
        if (fitted->nganError) std::snprintf(published, sizeof published, "; Ngan et al.'s published fit: %.4g", *fitted->nganError);
        ImGui::SetTooltip("%s\nfitted to the measured %s with %s shading and energy normalisation\n"
                          "error %.4g (Ngan's error, measured_fit.h)%s\nkd %.3f  ks %.3f  n %.1f\n%s",
                          m.name.c_str(), fitted->source.c_str(), std::string(toString(fitted->shading)).c_str(), fitted->error,
                          published, m.kd, m.ks, m.n, applied ? "Applied to the selected material" : "Click to apply to the selected material");
    } else if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s\nka %.2f  kd %.2f  ks %.2f  n %.1f\n%s", m.name.c_str(), m.ka, m.kd, m.ks, m.n,
                          modified  ? "Applied, then modified (the dot): Save current keeps the changes"
                          : applied ? "Applied to the selected material"
                                    : "Click to apply to the selected material");
    }
    // The name on two lines, broken between words ("Black" / "Plastic", "Black" / "Rubber": two
    // tiles a user tells apart), the second cut with "..." where it is still wider than the tile;
    // the tooltip has it whole. Every tile takes two lines, so the rows stay aligned.
    const float room = size + 4.0f;
    const float lineHeight = ImGui::GetTextLineHeight();
    const char* name = m.name.c_str();
    const char* end = name + m.name.size();
    const char* split = end; // the first line is [name, split), the second what follows the space there
    if (ImGui::CalcTextSize(name, end).x > room) {
        split = nullptr;
        for (const char* p = name; p < end; ++p)
            if (*p == ' ' && ImGui::CalcTextSize(name, p).x <= room) split = p;
        if (!split) split = end; // one long word: cut on the first line
    }
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    ImGui::RenderTextEllipsis(draw, at, ImVec2(at.x + room, at.y + lineHeight), at.x + room, at.x + room, name, split, nullptr);
    if (split < end)
        ImGui::RenderTextEllipsis(draw, ImVec2(at.x, at.y + lineHeight), ImVec2(at.x + room, at.y + 2.0f * lineHeight),
                                  at.x + room, at.x + room, split + 1, end, nullptr);
    ImGui::Dummy(ImVec2(room, 2.0f * lineHeight));
    ImGui::EndGroup();
    ImGui::PopID();
    ImGui::PopID();
    return clicked;
}

namespace {

// Lays tiles out in rows that fit the panel.
template <typename OnClick>
void tileGrid(EditorContext& c, const std::vector<Material>& materials, const char* group, OnClick onClick) {
    const float step = (kThumb + 14.0f) * uiScale();
    const int perRow = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / step));
    int shown = 0;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        if (!c.filters.presets.PassFilter(materials[i].name.c_str())) continue;
        if (shown++ % perRow != 0) ImGui::SameLine();
        if (presetTile(c, materials[i], group)) onClick(materials[i]);
    }
}

void apply(EditorContext& c, const Material& m) { c.execute(std::make_unique<LoadPresetCommand>(c.selectedMaterial, m)); }

constexpr const char* kRenameTitle = "Rename preset";

void duplicatePreset(EditorContext& c, const std::string& name) {
    try {
        Material copy = loadPreset(c.userPresets.pathFor(name));
        copy.name = c.userPresets.unusedName(name + " copy");
        c.userPresets.save(copy);
        c.post(Message::Level::Info, "Duplicated \"" + name + "\" as \"" + copy.name + "\"");
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
    }
    c.userPresetsStale = true;
}

// The new name for c.presetRenameFrom. The materials that carry the old name (applied from the
// preset) take the new one too, as one undoable step, so they still show as applied.
void renamePopup(EditorContext& c) {
    if (!ImGui::BeginPopupModal(kRenameTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("Rename the preset \"%s\" to", c.presetRenameFrom.c_str());
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool entered = ImGui::InputText("##newname", &c.presetRenameTo,
                                          ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    c.note("presets.rename.name");
    if (ImGui::Button("Rename") || entered) {
        try {
            const Material renamed = c.userPresets.rename(c.presetRenameFrom, c.presetRenameTo);
            c.post(Message::Level::Info, "Renamed \"" + c.presetRenameFrom + "\" to \"" + renamed.name + "\"");
            std::vector<std::unique_ptr<Command>> renames;
            PathBuffer path;
            for (const auto& [id, material] : c.document.scene().materials)
                if (material.name == c.presetRenameFrom)
                    renames.push_back(std::make_unique<SetPropertyCommand>(std::string(path.material(id, "name")),
                                                                           toJsonText(renamed.name)));
            if (!renames.empty())
                c.execute(std::make_unique<CompositeCommand>("Rename preset " + renamed.name, std::move(renames)));
            ImGui::CloseCurrentPopup();
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what()); // the popup stays, with the name to correct
        }
        c.userPresetsStale = true;
    }
    c.note("presets.rename.ok");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) ImGui::CloseCurrentPopup();
    c.note("presets.rename.cancel");
    ImGui::EndPopup();
}

} // namespace

void saveToLibrary(EditorContext& c, const std::string& name) {
    const Material* selected = c.document.scene().findMaterial(c.selectedMaterial);
    if (!selected) return;
    Material m = *selected;
    m.name = name;
    try {
        c.userPresets.save(m);
        c.userPresetsStale = true;
        // A file is written; the scene's material keeps its name (saving is not an edit).
        c.post(Message::Level::Info, "Saved \"" + name + "\" to " + c.userPresets.pathFor(name).string());
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
    }
}

void drawPresetsPanel(EditorContext& c) {

    // Save controls first: they stay in view however long the lists below get.
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    ImGui::InputText("##presetname", &c.presetName, ImGuiInputTextFlags_AutoSelectAll); // a click selects it
    c.note("presets.name");
    ImGui::SameLine();
    if (ImGui::Button("Save current")) {
        if (c.presetName.empty()) {
            c.post(Message::Level::Error, "A preset needs a name");
        } else if (c.userPresets.contains(c.presetName)) {
            c.pendingOverwrite = c.presetName;
            ImGui::OpenPopup("Overwrite preset?");
        } else {
            saveToLibrary(c, c.presetName);
        }
    }
    c.note("presets.save");
    if (ImGui::BeginPopupModal("Overwrite preset?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("A preset named \"%s\" exists. Replace it?", c.pendingOverwrite.c_str());
        if (ImGui::Button("Replace")) {
            saveToLibrary(c, c.pendingOverwrite);
            ImGui::CloseCurrentPopup();
        }
        c.note("presets.overwrite.replace");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    drawFilter(c, c.filters.presets, "filter presets", "presets.filter");
    if (ImGui::CollapsingHeader("My presets", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextDisabled("%s", c.userPresets.folder().c_str());
        const std::vector<Material>& mine = c.presetsInFolder(); // deletion waits for the end of the list
        if (mine.empty()) ImGui::TextDisabled("None yet: save the current material above.");
        std::string toDelete, toDuplicate;
        bool openRename = false;
        const float step = (kThumb + 14.0f) * uiScale();
        const int perRow = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / step));
        int shown = 0;
        for (std::size_t i = 0; i < mine.size(); ++i) {
            if (!c.filters.presets.PassFilter(mine[i].name.c_str())) continue;
            if (shown++ % perRow != 0) ImGui::SameLine();
            if (presetTile(c, mine[i], "user.")) apply(c, mine[i]);
            ImGui::PushID(static_cast<int>(i));
            if (ImGui::BeginPopupContextItem("tile menu")) {
                if (ImGui::MenuItem("Rename...")) {
                    c.presetRenameFrom = c.presetRenameTo = mine[i].name;
                    openRename = true;
                }
                if (c.widgetRects) c.note("user." + mine[i].name + ".rename");
                if (ImGui::MenuItem("Duplicate")) toDuplicate = mine[i].name;
                if (c.widgetRects) c.note("user." + mine[i].name + ".duplicate");
                if (ImGui::MenuItem("Delete...")) toDelete = mine[i].name;
                if (c.widgetRects) c.note("user." + mine[i].name + ".delete");
                ImGui::EndPopup();
            }
            ImGui::PopID();
        }
        if (!mine.empty()) ImGui::TextDisabled("Right-click a preset to rename, duplicate or delete it.");
        // After the list, which these change.
        if (!toDuplicate.empty()) duplicatePreset(c, toDuplicate);
        if (!toDelete.empty()) c.pending = Confirmation{Confirmation::Kind::DeletePreset, {}, toDelete}; // asks first
        if (openRename) ImGui::OpenPopup(kRenameTitle);
        renamePopup(c);
    }

    if (ImGui::CollapsingHeader("Built-in library", ImGuiTreeNodeFlags_DefaultOpen))
        tileGrid(c, builtinMaterials(), "builtin.", [&](const Material& m) { apply(c, m); });

    if (ImGui::CollapsingHeader("Measured")) drawMeasuredPresets(c);
    c.note("presets.measured");


    if (ImGui::CollapsingHeader("Files")) {
        ImGui::InputText("preset file", &c.presetFilePath);
        if (ImGui::Button("Open preset")) openPresetFile(c, c.presetFilePath);
        ImGui::SameLine();
        if (ImGui::Button("Save preset")) savePresetFile(c, c.presetFilePath);
        ImGui::InputText(".mtl file", &c.mtlPath);
        if (ImGui::Button("Import .mtl")) importMtl(c, c.mtlPath);
        ImGui::SameLine();
        if (ImGui::Button("Export .mtl")) exportMtl(c, c.mtlPath);
    }
}

} // namespace phong
