// The Material panel's Measured BRDF section: the material drawn from one of the shipped
// measurements instead of its lobes (Material::measured), and Compare with its fit, which holds
// the measurement as A and makes the material its fitted preset (measured_presets.h).
#include "compare.h"
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/command.h"
#include "phong/core/measured_library.h"
#include "phong/core/measured_presets.h"

namespace phong {
namespace {

// The shipped preset fitted to `source` with the scene's shading (Blinn-Phong unless it is Phong).
const MeasuredPreset* fittedPresetOf(const std::string& source, ShadingModel shading) {
    const ShadingModel fitted = shading == ShadingModel::Phong ? ShadingModel::Phong : ShadingModel::BlinnPhong;
    for (const MeasuredPreset& p : shippedMeasuredPresets())
        if (p.source == source && p.shading == fitted) return &p;
    return nullptr;
}

} // namespace

// A measured BRDF in place of the lobes (Material::measured): one of the shipped materials, or
// none. With one, the A/B split shows it beside its fit in one step.
void drawMeasuredSection(EditorContext& c, const std::string& id, const Material& m) {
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
    // All 100 names: a tall list with a filter at its top, typed into as it opens.
    if (ImGui::BeginCombo("measured", m.measured.empty() ? kNone : m.measured.c_str(), ImGuiComboFlags_HeightLargest)) {
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        drawFilter(c, c.filters.measured, "filter: gold, paint, ...", "material.measured.filter");
        if (ImGui::Selectable(kNone, m.measured.empty())) choose({});
        if (c.widgetRects) c.note("material.measured.none");
        for (const std::string& name : shippedMeasuredNames()) {
            if (!c.filters.measured.PassFilter(name.c_str())) continue;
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


} // namespace phong
