// The Material panel's texture maps: one row per map slot of the selected material (kMapSlots),
// with the image as the viewport draws it, its file, its options and Replace / Remove. Each change
// is one undo step over the map's property path (materials.<id>.map_Kd); an option drag is one
// step too, merged while the widget is held, as every slider's is.
#include "edit_widgets.h"
#include "file_actions.h"
#include "panels.h"

#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

#include <algorithm>
#include <cstdio>
#include <string_view>

namespace phong {
namespace {

// "map_Kd.remove": a widget's name for the tests (noted only while one watches), on the stack.
struct WidgetName {
    char text[48];
    WidgetName(std::string_view key, const char* what) {
        std::snprintf(text, sizeof text, "%.*s.%s", static_cast<int>(key.size()), key.data(), what);
    }
};

// Commits `map` as the slot's new value (merged while the widget that changed it stays active).
void commitMap(EditorContext& c, std::string_view path, bool changed, const TextureMap& map, const MapSlotInfo& info,
               const char* option) {
    if (changed) c.execute(std::make_unique<SetPropertyCommand>(std::string(path), toJson(map)), EditMode::Continue);
    if (ImGui::IsItemDeactivatedAfterEdit()) c.document.endEdit();
    c.notePath(path);
    c.note(WidgetName(info.key, option).text);
}

void drawOptions(EditorContext& c, std::string_view path, const MapSlotInfo& info, TextureMap map) {
    const float width = std::max(80.0f, ImGui::GetContentRegionAvail().x - 70.0f * uiScale());
    ImGui::SetNextItemWidth(width);
    float offset[2] = {map.offset.x, map.offset.y};
    bool changed = ImGui::DragFloat2("offset -o", offset, 0.005f, -100.0f, 100.0f, "%.3f");
    map.offset = {offset[0], offset[1]};
    commitMap(c, path, changed, map, info, "offset");
    ImGui::SetNextItemWidth(width);
    float scale[2] = {map.scale.x, map.scale.y};
    changed = ImGui::DragFloat2("scale -s", scale, 0.01f, -1000.0f, 1000.0f, "%.3f");
    map.scale = {scale[0], scale[1]};
    commitMap(c, path, changed, map, info, "scale");
    changed = ImGui::Checkbox("clamp (-clamp on)", &map.clamp);
    commitMap(c, path, changed, map, info, "clamp");
    if (info.slot == MapSlot::Bump) {
        ImGui::SetNextItemWidth(width);
        changed = ImGui::DragFloat("bump -bm", &map.bumpMultiplier, 0.01f, -100.0f, 100.0f, "%.3f");
        commitMap(c, path, changed, map, info, "bm");
    }
    if (!info.colour) {
        static constexpr const char* kChannels[] = {"default", "r", "g", "b", "m (alpha)", "l (luminance)", "z"};
        int channel = static_cast<int>(map.channel);
        ImGui::SetNextItemWidth(width);
        changed = ImGui::Combo("channel", &channel, kChannels, static_cast<int>(std::size(kChannels)));
        map.channel = static_cast<MapChannel>(channel);
        commitMap(c, path, changed, map, info, "channel");
    }
}

} // namespace

void drawTextureMaps(EditorContext& c, const std::string& id, const Material& m) {
    sectionHeading("Texture maps");
    ImGui::Checkbox("draw the maps", &c.viewport.drawMaps);
    c.note("material.draw_maps");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Off: every material as if it had no texture maps, to see what they add.");
    c.hoveredMapSlot.reset();
    PathBuffer path;
    const float thumb = 40.0f * uiScale();
    for (std::size_t i = 0; i < kMapSlots.size(); ++i) {
        const MapSlotInfo& info = kMapSlots[i];
        const std::optional<TextureMap>& map = m.maps[info.slot];
        ImGui::PushID(static_cast<int>(i));
        const ImVec2 rowStart = ImGui::GetCursorScreenPos();
        if (!map) {
            ImGui::TextDisabled("%.*s", static_cast<int>(info.key.size()), info.key.data());
            ImGui::SameLine();
            ImGui::TextDisabled("(%.*s) none", static_cast<int>(info.label.size()), info.label.data());
            ImGui::SameLine();
            if (ImGui::SmallButton("Add...")) {
                c.browsingMapSlot = info.slot;
                openFileBrowser(c, BrowseFor::TextureMap, {});
            }
            c.note(WidgetName(info.key, "add").text);
        } else {
            const EditorServices::MapImage image = c.services->mapImage(map->path, info.colour);
            const bool drawn = info.slot != MapSlot::Bump && info.slot != MapSlot::Normal;
            if (image.texture) {
                ImGui::Image(image.texture, ImVec2(thumb, thumb), ImVec2(0, 1), ImVec2(1, 0)); // row 0 at the bottom
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%d x %d texels", image.width, image.height);
            } else {
                // Not drawn yet, or not readable: a mark instead of the picture, and why.
                const bool missing = !image.problem.empty();
                ImGui::PushStyleColor(ImGuiCol_Button, missing ? ImVec4(0.55f, 0.12f, 0.1f, 1.0f) : ImVec4(0.25f, 0.25f, 0.28f, 1.0f));
                ImGui::Button(missing ? "!" : (drawn ? "..." : "-"), ImVec2(thumb, thumb));
                ImGui::PopStyleColor();
                c.note(WidgetName(info.key, missing ? "missing" : "pending").text);
                if (ImGui::IsItemHovered())
                    ImGui::SetTooltip("%s", missing ? image.problem.c_str()
                                                    : (drawn ? "Read when the viewport draws it." : "Read and kept; not drawn yet."));
            }
            ImGui::SameLine();
            ImGui::BeginGroup();
            ImGui::Text("%.*s", static_cast<int>(info.key.size()), info.key.data());
            ImGui::SameLine();
            if (info.slot == MapSlot::Bump && image.normalMap) {
                ImGui::TextDisabled("holds a normal map: drawn as norm");
                c.note(WidgetName(info.key, "normal_map").text);
            } else {
                ImGui::TextDisabled("%.*s", static_cast<int>(info.label.size()), info.label.data());
            }
            const std::string_view name = mapFileLabel(map->path);
            if (!image.problem.empty()) {
                ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%.*s (missing)", static_cast<int>(name.size()), name.data());
            } else {
                ImGui::TextUnformatted(name.data(), name.data() + name.size());
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", map->path.c_str());
            if (ImGui::SmallButton("Replace...")) {
                c.browsingMapSlot = info.slot;
                openFileBrowser(c, BrowseFor::TextureMap, map->path);
            }
            c.note(WidgetName(info.key, "replace").text);
            ImGui::SameLine();
            if (ImGui::SmallButton("Remove")) removeTextureMap(c, info.slot);
            c.note(WidgetName(info.key, "remove").text);
            ImGui::EndGroup();
            const bool open = ImGui::TreeNode("options");
            c.note(WidgetName(info.key, "options").text);
            if (open) {
                drawOptions(c, path.material(id, info.key), info, *map);
                ImGui::TreePop();
            }
        }
        const ImVec2 rowEnd = ImGui::GetCursorScreenPos();
        const UiRect row{rowStart.x, rowStart.y, ImGui::GetContentRegionAvail().x + (ImGui::GetCursorScreenPos().x - rowStart.x),
                         rowEnd.y - rowStart.y};
        c.mapRows[i] = row;
        if (ImGui::IsWindowHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem) && row.contains(ImGui::GetMousePos()))
            c.hoveredMapSlot = info.slot;
        ImGui::PopID();
    }
}

} // namespace phong
