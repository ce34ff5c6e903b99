// Material: the surface colours Oa, Od, Os and the coefficients ka, kd, ks, n of equation (7),
// of the material selected in the Parts and materials panel. Ranges come from the field schema.
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/measured_library.h"

#include "phong/core/field_schema.h"
#include "phong/core/lobe.h"

#include <algorithm>

namespace phong {

void sectionHeading(const char* text) {
    ImGui::Spacing();
    // Cut to the column: a long heading must not widen the column's content (and give the whole
    // column a sideways scrollbar); the whole of it is in a tooltip.
    textCutToWidth(text, true);
    ImGui::Separator();
}

namespace {

// The directional albedo at 0 and 60 degrees (lobe.h): integrated again only when the material
// or the shading changes, and a warning when the material reflects more than it receives.
void drawEnergy(EditorContext& c, const Material& m) {
    const Scene& scene = c.document.scene();
    EnergyState& e = c.energy;
    if (!e.valid || !(e.material == m) || e.shading != scene.shading || e.normalized != scene.normalizeEnergy) {
        // A measured material reflects what its table says, whatever the lobes' settings.
        std::shared_ptr<const MerlTable> table;
        if (!m.measured.empty()) {
            try {
                table = c.services->measuredLibrary().table(m.measured);
            } catch (const InputError&) {
                // drawn with its lobes (the renderer says why): so are its figures
            }
        }
        e.atNormal = table ? directionalAlbedo(*table, 0.0) : directionalAlbedo(m, scene.shading, scene.normalizeEnergy, 0.0f);
        e.at60 = table ? directionalAlbedo(*table, 60.0) : directionalAlbedo(m, scene.shading, scene.normalizeEnergy, 60.0f);
        e.measured = table ? m.measured : std::string();
        e.material = m, e.shading = scene.shading, e.normalized = scene.normalizeEnergy, e.valid = true;
    }
    sectionHeading("Energy");
    if (!e.measured.empty()) {
        ImGui::TextDisabled("measured: %s", e.measured.c_str());
    } else {
        textCutToWidth(scene.normalizeEnergy ? "lobes normalized (Lighting: normalize energy)"
                                             : "lobes as printed (Lighting: normalize energy)",
                       true);
    }
    const auto largest = [](glm::vec3 v) { return std::max({v.r, v.g, v.b}); };
    ImGui::Text("reflects %.2f at 0 deg, %.2f at 60 deg", largest(e.atNormal), largest(e.at60));
    c.note("material.albedo");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The directional albedo: the fraction of the light arriving from that angle that leaves\n"
                          "in any direction (the largest channel), integrated over the hemisphere.");
    if (std::max(largest(e.atNormal), largest(e.at60)) > 1.0f) {
        ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "Reflects more light than it receives.");
        c.note("material.energy_warning");
    }
    // While A holds this material drawn from a measurement (Compare with its fit): its albedo
    // beside the fit's, integrated once per measurement.
    const Material* a = c.compare.holding ? c.compare.held.findMaterial(c.selectedMaterial) : nullptr;
    if (!a || a->measured.empty() || a->measured == e.measured) return;
    if (e.heldMeasured != a->measured) {
        try {
            const auto table = c.services->measuredLibrary().table(a->measured);
            e.heldAtNormal = directionalAlbedo(*table, 0.0);
            e.heldAt60 = directionalAlbedo(*table, 60.0);
            e.heldMeasured = a->measured;
        } catch (const InputError&) {
            return;
        }
    }
    ImGui::Text("A, measured %s: %.2f at 0 deg, %.2f at 60 deg", a->measured.c_str(), largest(e.heldAtNormal), largest(e.heldAt60));
    c.note("material.albedo.held");
}

} // namespace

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
    // Emission is a light of the surface's own: an intensity, which may pass 1 (glTF's
    // emissiveStrength), edited as the lights' intensities are.
    editColour(c, "Ke emission", path.material(id, "Ke"), m.Ke, true);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", "Emission Ke: added after the lights, lit by nothing (times map_Ke).");
    editCheckbox(c, "unlit", path.material(id, "unlit"), m.unlit);
    if (ImGui::IsItemHovered()) {
        const FieldSpec& unlit = fieldSpec(fields, "unlit");
        ImGui::SetTooltip("Unlit: %.*s.", static_cast<int>(unlit.meaning.size()), unlit.meaning.data());
    }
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
    // Every field a file carries has a control: MTL's d (and its map_d below) included.
    const FieldSpec& d = fieldSpec(fields, "d");
    editSlider(c, "d opacity", path.material(id, "d"), m.d, d);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%.*s. Ctrl+click to type a value.", static_cast<int>(d.meaning.size()), d.meaning.data());
    const FieldSpec& cutoff = fieldSpec(fields, "alphaCutoff");
    editSlider(c, "alpha cutoff", path.material(id, "alphaCutoff"), m.alphaCutoff, cutoff);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Alpha cutoff: %.*s.", static_cast<int>(cutoff.meaning.size()), cutoff.meaning.data());
    drawTextureMaps(c, id, m);
    drawMeasuredSection(c, id, m);
    drawEnergy(c, m);
}

} // namespace phong
