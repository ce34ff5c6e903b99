// Presets: the built-in library and the user's folder, each with a rendered thumbnail; a click
// applies one to the selected material; save the selected material under a name (asking before
// overwriting); delete; preset and .mtl files by path.
#include "file_actions.h"
#include "panels.h"
#include "edit_widgets.h"

#include <cstdio>
#include <imgui_internal.h> // RenderTextEllipsis

namespace phong {
namespace {

constexpr float kThumb = 48.0f;

// One clickable thumbnail with the name under it; returns true when clicked. `group` and the
// material's name make its ID, so no string is built per frame.
bool presetTile(EditorContext& c, const Material& m, const char* group) {
    const std::string& target = c.selectedMaterial;
    ImGui::PushID(group);
    ImGui::PushID(m.name.c_str());
    ImGui::BeginGroup();
    const float size = kThumb * uiScale();
    // Keyed by group and name: a tile keeps its texture while the list around it changes.
    char key[160];
    std::snprintf(key, sizeof key, "preset:%s%s", group, m.name.c_str());
    const ImTextureID texture = c.services->thumbnail(key, m);
    bool clicked;
    if (texture) {
        clicked = ImGui::ImageButton(texture, ImVec2(size, size), ImVec2(0, 0), ImVec2(1, 1), 2);
    } else {
        clicked = ImGui::Button("##swatch", ImVec2(size + 4, size + 4));
    }
    if (c.widgetRects) c.note(std::string(group) + m.name);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\nka %.2f  kd %.2f  ks %.2f  n %.1f\nClick to apply to %s", m.name.c_str(), m.ka, m.kd, m.ks,
                          m.n, target.c_str());
    // The name on one line, cut with "..." where it is wider than the tile (never broken inside a
    // word); the tooltip has it whole.
    const float room = size + 4.0f;
    if (ImGui::CalcTextSize(m.name.c_str()).x <= room) {
        ImGui::TextUnformatted(m.name.c_str());
    } else {
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float lineHeight = ImGui::GetTextLineHeight();
        ImGui::RenderTextEllipsis(ImGui::GetWindowDrawList(), at, ImVec2(at.x + room, at.y + lineHeight), at.x + room,
                                  at.x + room, m.name.c_str(), nullptr, nullptr);
        ImGui::Dummy(ImVec2(room, lineHeight));
    }
    ImGui::EndGroup();
    ImGui::PopID();
    ImGui::PopID();
    return clicked;
}

// Lays tiles out in rows that fit the panel.
template <typename OnClick>
void tileGrid(EditorContext& c, const std::vector<Material>& materials, const char* group, OnClick onClick) {
    const float step = (kThumb + 14.0f) * uiScale();
    const int perRow = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / step));
    for (std::size_t i = 0; i < materials.size(); ++i) {
        if (i % static_cast<std::size_t>(perRow) != 0) ImGui::SameLine();
        if (presetTile(c, materials[i], group)) onClick(materials[i]);
    }
}

void apply(EditorContext& c, const Material& m) { c.execute(std::make_unique<LoadPresetCommand>(c.selectedMaterial, m)); }

void saveToLibrary(EditorContext& c, const std::string& name) {
    const Material* selected = c.document.scene().findMaterial(c.selectedMaterial);
    if (!selected) return;
    Material m = *selected;
    m.name = name;
    try {
        c.userPresets.save(m);
        c.userPresetsStale = true;
        c.post(Message::Level::Info, "Saved \"" + name + "\" to " + c.userPresets.pathFor(name).string());
        PathBuffer path;
        c.execute(std::make_unique<SetPropertyCommand>(std::string(path.material(c.selectedMaterial, "name")), toJsonText(name)));
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
    }
}

} // namespace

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

    if (ImGui::CollapsingHeader("My presets", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextDisabled("%s", c.userPresets.folder().c_str());
        const std::vector<Material>& mine = c.presetsInFolder(); // deletion waits for the end of the list
        if (mine.empty()) ImGui::TextDisabled("None yet: save the current material above.");
        std::string toDelete;
        const float step = (kThumb + 14.0f) * uiScale();
        const int perRow = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / step));
        for (std::size_t i = 0; i < mine.size(); ++i) {
            if (i % static_cast<std::size_t>(perRow) != 0) ImGui::SameLine();
            if (presetTile(c, mine[i], "user.")) apply(c, mine[i]);
            ImGui::PushID(static_cast<int>(i));
            if (ImGui::BeginPopupContextItem("delete")) {
                if (ImGui::MenuItem("Delete...")) toDelete = mine[i].name;
                if (c.widgetRects) c.note("user." + mine[i].name + ".delete");
                ImGui::EndPopup();
            }
            ImGui::PopID();
        }
        if (!mine.empty()) ImGui::TextDisabled("Right-click a preset to delete it.");
        if (!toDelete.empty()) c.pending = Confirmation{Confirmation::Kind::DeletePreset, {}, toDelete}; // asks first
    }

    if (ImGui::CollapsingHeader("Built-in library", ImGuiTreeNodeFlags_DefaultOpen))
        tileGrid(c, builtinMaterials(), "builtin.", [&](const Material& m) { apply(c, m); });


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
