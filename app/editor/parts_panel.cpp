// Parts and materials: every part of the model with the material it is drawn with (reassign by
// drop-down, or by dragging a material onto it), and the scene's materials with thumbnails (select
// one to edit it in the Material panel; create, duplicate, rename, delete with a replacement).
// Materials no part uses are marked.
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/property_path.h"

#include <cstdio>

namespace phong {
namespace {

constexpr float kThumb = 18.0f;

void assign(EditorContext& c, const std::string& part, const std::string& id) {
    if (c.execute(std::make_unique<SetPropertyCommand>(assignPath(part), id))) c.selectedMaterial = id;
}

bool usedByAnyPart(const Scene& scene, std::span<const MeshPart> parts, const std::string& id) {
    for (const MeshPart& p : parts)
        if (scene.materialIdForPart(p.name, p.material) == id) return true;
    return false;
}

void partsList(EditorContext& c) {
    const Scene& scene = c.document.scene();
    const std::span<const MeshPart> parts = c.parts();
    if (parts.empty()) {
        ImGui::TextDisabled("The model is loading.");
        return;
    }
    if (parts.size() > 1) drawFilter(c, c.filters.parts, "filter parts", "parts.filter");
    if (!ImGui::BeginTable("parts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) return;
    for (const MeshPart& part : parts) {
        if (!c.filters.parts.PassFilter(part.name.c_str())) continue;
        ImGui::PushID(part.name.c_str());
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        const std::string& current = scene.materialIdForPart(part.name, part.material);
        if (ImGui::Selectable(part.name.c_str(), c.selectedPart == part.name, ImGuiSelectableFlags_SpanAllColumns |
                                                                                 ImGuiSelectableFlags_AllowItemOverlap))
            c.selectPart(part.name);
        if (c.widgetRects) c.note("parts." + part.name);
        if (ImGui::BeginDragDropTarget()) {
            if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kMaterialPayload))
                assign(c, part.name, std::string(static_cast<const char*>(payload->Data),
                                                 static_cast<std::size_t>(payload->DataSize)));
            ImGui::EndDragDropTarget();
        }
        if (ImGui::IsItemHovered() && !part.material.empty() && part.material != current) {
            ImGui::SetTooltip("%s: its faces name \"%s\"", part.name.c_str(), part.material.c_str());
        } else {
            tooltipWhenCut(part.name.c_str());
        }
        ImGui::TableNextColumn();
        ImGui::SetNextItemWidth(-1.0f);
        PathBuffer label;
        const bool open = ImGui::BeginCombo("##material", label.materialLabel(current, scene.material(current)));
        if (!open) tooltipWhenCut(label.materialLabel(current, scene.material(current)));
        if (open) {
            for (const auto& [id, m] : scene.materials) {
                ImGui::PushID(id.c_str());
                if (ImGui::Selectable(label.materialLabel(id, m), id == current) && id != current) assign(c, part.name, id);
                if (c.widgetRects) c.note("parts." + part.name + ".material." + id);
                ImGui::PopID();
            }
            ImGui::EndCombo();
        }
        if (c.widgetRects) c.note("parts." + part.name + ".material");
        ImGui::PopID();
    }
    ImGui::EndTable();
}

void materialActions(EditorContext& c) {
    const Scene& scene = c.document.scene();
    const Material* selected = scene.findMaterial(c.selectedMaterial);
    const bool full = scene.materials.size() >= static_cast<std::size_t>(kMaxMaterials);
    if (full) ImGui::BeginDisabled();
    if (ImGui::Button("New")) {
        const std::string id = scene.unusedMaterialId("material");
        Material m;
        m.name = id;
        if (c.execute(std::make_unique<AddMaterialCommand>(id, m))) c.selectedMaterial = id;
    }
    c.note("materials.new");
    ImGui::SameLine();
    if (ImGui::Button("Duplicate") && selected) {
        const std::string id = scene.unusedMaterialId(c.selectedMaterial + " copy");
        Material m = *selected;
        m.name = id;
        if (c.execute(std::make_unique<AddMaterialCommand>(id, m))) c.selectedMaterial = id;
    }
    c.note("materials.duplicate");
    if (full) ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Rename") && selected) {
        c.materialName = selected->name;
        ImGui::OpenPopup("Rename material");
    }
    c.note("materials.rename");
    ImGui::SameLine();
    const bool onlyOne = scene.materials.size() < 2;
    if (onlyOne) ImGui::BeginDisabled();
    if (ImGui::Button("Delete") && selected) {
        c.replacementMaterial = scene.materialIdForPart("", ""); // the default, or the first
        if (c.replacementMaterial == c.selectedMaterial)
            for (const auto& [id, m] : scene.materials)
                if (id != c.selectedMaterial) {
                    c.replacementMaterial = id;
                    break;
                }
        ImGui::OpenPopup("Delete material");
    }
    c.note("materials.delete");
    if (onlyOne) ImGui::EndDisabled();

    if (ImGui::BeginPopupModal("Rename material", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("New name of %s (its id %s stays, so sessions and parts keep finding it):",
                    selected ? selected->name.c_str() : c.selectedMaterial.c_str(), c.selectedMaterial.c_str());
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        const bool entered = ImGui::InputText("##name", &c.materialName, ImGuiInputTextFlags_EnterReturnsTrue);
        c.note("materials.rename.name");
        if (ImGui::Button("Rename") || entered) {
            PathBuffer path;
            c.execute(std::make_unique<SetPropertyCommand>(std::string(path.material(c.selectedMaterial, "name")),
                                                           toJsonText(c.materialName)));
            ImGui::CloseCurrentPopup();
        }
        c.note("materials.rename.confirm");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopupModal("Delete material", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        PathBuffer label;
        ImGui::Text("Delete %s? Its parts get:", selected ? label.materialLabel(c.selectedMaterial, *selected) : c.selectedMaterial.c_str());
        const Material* replacement = scene.findMaterial(c.replacementMaterial);
        if (ImGui::BeginCombo("replacement", replacement ? label.materialLabel(c.replacementMaterial, *replacement)
                                                         : c.replacementMaterial.c_str())) {
            for (const auto& [id, m] : scene.materials) {
                if (id == c.selectedMaterial) continue;
                ImGui::PushID(id.c_str());
                if (ImGui::Selectable(label.materialLabel(id, m), id == c.replacementMaterial)) c.replacementMaterial = id;
                if (c.widgetRects) c.note("materials.delete.replacement." + id);
                ImGui::PopID();
            }
            ImGui::EndCombo();
        }
        c.note("materials.delete.replacement");
        if (ImGui::Button("Delete")) {
            if (c.execute(makeDeleteMaterial(scene, c.parts(), c.selectedMaterial, c.replacementMaterial)))
                c.selectedMaterial = c.replacementMaterial;
            ImGui::CloseCurrentPopup();
        }
        c.note("materials.delete.confirm");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

void materialsList(EditorContext& c) {
    const Scene& scene = c.document.scene();
    const std::span<const MeshPart> parts = c.parts();
    const float size = kThumb * uiScale();
    if (scene.materials.size() > 1) drawFilter(c, c.filters.materials, "filter materials", "materials.filter");
    for (const auto& [id, m] : scene.materials) {
        if (!c.filters.materials.PassFilter(m.name.c_str()) && !c.filters.materials.PassFilter(id.c_str())) continue;
        ImGui::PushID(id.c_str());
        if (const ImTextureID texture = c.services->thumbnail(id, m)) {
            ImGui::Image(texture, ImVec2(size, size));
        } else {
            ImGui::ColorButton("##swatch", ImVec4(m.Od.r, m.Od.g, m.Od.b, 1.0f), ImGuiColorEditFlags_NoTooltip,
                               ImVec2(size, size));
        }
        ImGui::SameLine();
        const bool used = parts.empty() || usedByAnyPart(scene, parts, id);
        const bool mapMissing = c.services->anyMapUnavailable(m);
        // The name, the id where it differs, whether any part uses it, and whether a map could not
        // be drawn (on the stack: no allocation per frame).
        char label[2 * kMaxMaterialIdBytes + 96];
        std::snprintf(label, sizeof label, "%s%s%s%s%s%s", m.name.c_str(), m.name != id ? "  (" : "", m.name != id ? id.c_str() : "",
                      m.name != id ? ")" : "", used ? "" : "  - unused", mapMissing ? "  - a map is missing" : "");
        if (mapMissing) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.55f, 0.45f, 1.0f));
        if (ImGui::Selectable(label, c.selectedMaterial == id, 0, ImVec2(0, size))) c.selectedMaterial = id;
        if (!mapMissing) tooltipWhenCut(label);
        if (mapMissing) {
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("A texture map of this material cannot be drawn: the Material panel says which and why.");
            if (c.widgetRects) c.note("materials." + id + ".map_missing");
        }
        if (c.widgetRects) c.note("materials." + id);
        if (ImGui::BeginDragDropSource()) {
            ImGui::SetDragDropPayload(kMaterialPayload, id.data(), id.size());
            ImGui::Text("Assign %s to a part", id.c_str());
            ImGui::EndDragDropSource();
        }
        ImGui::PopID();
    }
}

} // namespace

void drawPartsPanel(EditorContext& c) {
    sectionHeading("Parts (click one in the viewport to select it)");
    partsList(c);
    sectionHeading("Materials");
    materialActions(c);
    materialsList(c);
}

} // namespace phong
