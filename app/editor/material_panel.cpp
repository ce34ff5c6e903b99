// Material: the surface colours Oa, Od, Os and the coefficients ka, kd, ks, n of equation (7),
// of the material selected in the Parts and materials panel. Ranges come from the field schema.
#include "compare.h"
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/command.h"
#include "phong/core/measured_library.h"
#include "phong/core/measured_presets.h"
#include "phong/core/field_schema.h"
#include "phong/core/lobe.h"

#include <algorithm>

namespace phong {

void sectionHeading(const char* text) {
    ImGui::Spacing();
    ImGui::TextDisabled("%s", text);
    ImGui::Separator();
}

namespace {

// The directional albedo at 0 and 60 degrees (lobe.h): integrated again only when the material
// or the shading changes, and a warning when the material reflects more than it receives.
void drawEnergy(EditorContext& c, const Material& m) {
    const Scene& scene = c.document.scene();
    EnergyState& e = c.energy;
    if (!e.valid || !(e.material == m) || e.shading != scene.shading || e.normalized != scene.normalizeEnergy) {
        e.valid = false;
        if (!m.measured.empty()) {
            // A measured material reflects what its table says, whatever the lobes' settings.
            try {
                const auto table = c.services->measuredLibrary().table(m.measured);
                e.atNormal = directionalAlbedo(*table, 0.0);
                e.at60 = directionalAlbedo(*table, 60.0);
                e.valid = true;
            } catch (const InputError&) {
            }
        }
        if (!e.valid) {
            e.atNormal = directionalAlbedo(m, scene.shading, scene.normalizeEnergy, 0.0f);
            e.at60 = directionalAlbedo(m, scene.shading, scene.normalizeEnergy, 60.0f);
        }
        e.measured = e.valid ? m.measured : std::string();
        e.material = m, e.shading = scene.shading, e.normalized = scene.normalizeEnergy, e.valid = true;
    }
    sectionHeading("Energy");
    if (!e.measured.empty()) {
        ImGui::TextDisabled("measured: %s", e.measured.c_str());
    } else {
        ImGui::TextDisabled("lobes %s (Lighting: normalize energy)", scene.normalizeEnergy ? "normalized" : "as printed");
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

// The shipped preset fitted to `source` with the scene's shading (Blinn-Phong unless it is Phong).
const MeasuredPreset* fittedPresetOf(const std::string& source, ShadingModel shading) {
    const ShadingModel fitted = shading == ShadingModel::Phong ? ShadingModel::Phong : ShadingModel::BlinnPhong;
    for (const MeasuredPreset& p : shippedMeasuredPresets())
        if (p.source == source && p.shading == fitted) return &p;
    return nullptr;
}

// A measured BRDF in place of the lobes (Material::measured): one of the shipped materials, or
// none. With one, the A/B split shows it beside its fit in one step.
void drawMeasured(EditorContext& c, const std::string& id, const Material& m) {
    sectionHeading("Measured BRDF");
    PathBuffer path;
    constexpr const char* kNone = "none: Phong's lobes";
    // A measurement chosen takes its ambient colour too (measuredMaterial): one undo step. Its
    // table is made now (about half a second the first time) and the viewport draws from it.
    const auto choose = [&](const std::string& name) {
        if (name.empty()) {
            c.execute(std::make_unique<SetPropertyCommand>(std::string(path.material(id, "measured")), Json(nullptr)));
            return;
        }
        try {
            const Material measured = measuredMaterial(m, name, *c.services->measuredLibrary().table(name));
            std::vector<std::unique_ptr<Command>> steps;
            steps.push_back(std::make_unique<SetPropertyCommand>(std::string(path.material(id, "measured")), Json(name)));
            steps.push_back(std::make_unique<SetPropertyCommand>(std::string(path.material(id, "Oa")), toJson(measured.Oa)));
            steps.push_back(std::make_unique<SetPropertyCommand>(std::string(path.material(id, "ka")), Json(measured.ka)));
            c.execute(std::make_unique<CompositeCommand>("Draw " + id + " from " + name, std::move(steps)));
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what());
        }
    };
    if (ImGui::BeginCombo("measured", m.measured.empty() ? kNone : m.measured.c_str())) {
        if (ImGui::Selectable(kNone, m.measured.empty())) choose({});
        if (c.widgetRects) c.note("material.measured.none");
        for (const std::string& name : shippedMeasuredNames()) {
            if (ImGui::Selectable(name.c_str(), name == m.measured)) choose(name);
            if (c.widgetRects) c.note("material.measured." + name);
        }
        ImGui::EndCombo();
    }
    c.note("material.measured");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Draw this material from a MERL measurement (Matusik et al. 2003) instead of the lobes.\n"
                          "A MERL .binary file can be named in a session or with --render --measured.");
    if (m.measured.empty()) return;
    ImGui::TextWrapped("Drawn from the measurement: Od, Os, kd, ks and n do not apply; ka Oa still gives the ambient term.");
    const MeasuredPreset* fit = fittedPresetOf(m.measured, c.document.scene().shading);
    if (!fit) return;
    if (ImGui::Button("Compare with its fit")) {
        // A: the measurement. B, the current state: the fitted preset, as it was fitted.
        holdAsA(c);
        std::vector<std::unique_ptr<Command>> steps;
        steps.push_back(std::make_unique<LoadPresetCommand>(id, fit->material));
        const Scene& scene = c.document.scene();
        if (!scene.normalizeEnergy) steps.push_back(std::make_unique<SetPropertyCommand>("normalize_energy", Json(true)));
        if (scene.shading != fit->shading)
            steps.push_back(std::make_unique<SetPropertyCommand>("shading", Json(std::string(toString(fit->shading)))));
        c.execute(std::make_unique<CompositeCommand>("Compare " + m.measured + " with its fit", std::move(steps)));
    }
    c.note("material.measured.compare");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Holds the measurement as A and makes this material its %s fit (error %.4g),\n"
                          "with energy normalisation on: the viewport shows them side by side.",
                          std::string(toString(fit->shading)).c_str(), fit->error);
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
    drawTextureMaps(c, id, m);
    drawMeasured(c, id, m);
    drawEnergy(c, m);
}

} // namespace phong
