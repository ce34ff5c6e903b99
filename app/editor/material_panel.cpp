// Material: the surface colours Oa, Od, Os and the coefficients ka, kd, ks, n of equation (7),
// of the material selected in the Parts and materials panel. Ranges come from the field schema.
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/field_schema.h"

namespace phong {

void sectionHeading(const char* text) {
    ImGui::Spacing();
    ImGui::TextDisabled("%s", text);
    ImGui::Separator();
}

void drawMaterialPanel(EditorContext& c) {
    const Material* selected = c.document.scene().findMaterial(c.selectedMaterial);
    if (!selected) {
        ImGui::TextDisabled("No material selected.");
        return;
    }
    const Material m = *selected; // a copy: the edits below change the scene
    const std::string& id = c.selectedMaterial;
    const auto fields = materialFields();
    PathBuffer path;
    ImGui::Text("%s", m.name.c_str());
    if (m.name != id) {
        ImGui::SameLine();
        ImGui::TextDisabled("(id %s)", id.c_str());
    }
    sectionHeading(c.document.scene().output == OutputEncoding::Srgb ? "Colours (sRGB as displayed; kept linear)"
                                                                      : "Colours (linear RGB)");
    editColour(c, "Oa ambient", path.material(id, "Oa"), m.Oa);
    editColour(c, "Od diffuse", path.material(id, "Od"), m.Od);
    editColour(c, "Os specular", path.material(id, "Os"), m.Os);
    sectionHeading("Coefficients");
    for (const char* k : {"ka", "kd", "ks"}) {
        const FieldSpec& spec = fieldSpec(fields, k);
        editSlider(c, k, path.material(id, k), findField(fields, k)->get(m).get<float>(), spec);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%.*s. Ctrl+click to type a value.", static_cast<int>(spec.meaning.size()), spec.meaning.data());
    }
    const FieldSpec& n = fieldSpec(fields, "n");
    editSlider(c, "n shininess", path.material(id, "n"), m.n, n, "%.1f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Shininess n in (R.V)^n, %.0f to %.0f. Ctrl+click to type.", n.min, n.max);
}

} // namespace phong
