// The Presets panel's Measured group: the 200 presets fitted to the shipped measured materials
// (measured_presets.h), one shading model's at a time. Applying one asks whether to turn on what
// it was fitted with (energy normalisation, its shading model: one undo step with the preset), or
// applies it alone and says what will look different.
#include "edit_widgets.h"
#include "panels.h"
#include "preset_tile.h"

#include "phong/core/command.h"
#include "phong/core/reference.h"
#include "phong/core/scene_json.h"

#include <cstdio>

namespace phong {
namespace {

constexpr const char* kFittedLookTitle = "Apply a fitted preset";

// A preset fitted to a measured material, with what it was fitted with (energy normalisation,
// its shading model) turned on in the same undo step, or alone; `lightAsTiles` also makes the
// scene's lights pi times brighter, as the tiles are lit (normalised lobes reflect 1/pi of what
// the seed's do under the same light: thumbnail_cache.cpp), in that step too.
void applyMeasured(EditorContext& c, const MeasuredPreset& p, bool withLook, bool lightAsTiles = false) {
    std::vector<std::unique_ptr<Command>> steps;
    steps.push_back(std::make_unique<LoadPresetCommand>(c.selectedMaterial, p.material));
    const Scene& scene = c.document.scene();
    if (withLook && !scene.normalizeEnergy) steps.push_back(std::make_unique<SetPropertyCommand>("normalize_energy", Json(true)));
    if (withLook && scene.shading != p.shading)
        steps.push_back(std::make_unique<SetPropertyCommand>("shading", Json(std::string(toString(p.shading)))));
    if (lightAsTiles) {
        constexpr float kPi = 3.14159265358979f;
        PathBuffer path;
        for (const Light& light : scene.lights) {
            steps.push_back(std::make_unique<SetPropertyCommand>(std::string(path.light(light.id, "ld")), toJson(light.ld * kPi)));
            steps.push_back(std::make_unique<SetPropertyCommand>(std::string(path.light(light.id, "ls")), toJson(light.ls * kPi)));
        }
    }
    c.execute(std::make_unique<CompositeCommand>("Load preset " + p.material.name + " into " + c.selectedMaterial, std::move(steps)));
}

// What a fitted preset shows differently without its look, said when the user keeps the scene's.
std::string lookDifference(const Scene& scene, const MeasuredPreset& p) {
    std::string text = "Applied \"" + p.material.name + "\" as the scene is:";
    if (!scene.normalizeEnergy) {
        const LobeScale scale = lobeScale(true, p.shading, p.material.n);
        char figures[160];
        std::snprintf(figures, sizeof figures,
                      " without energy normalisation its diffuse term shows %.2f times and its highlight %.3g times as bright as fitted",
                      1.0 / static_cast<double>(scale.diffuse), 1.0 / static_cast<double>(scale.specular));
        text += figures;
    }
    if (scene.shading != p.shading)
        text += std::string(scene.normalizeEnergy ? "" : ";") + " its highlight is drawn with " + std::string(toString(scene.shading)) +
                " shading, not the " + std::string(toString(p.shading)) + " it was fitted with";
    return text + " (View: normalize energy and shading give its fitted look)";
}

void askOrApplyMeasured(EditorContext& c, const MeasuredPreset& p) {
    const Scene& scene = c.document.scene();
    if (scene.normalizeEnergy && scene.shading == p.shading) {
        applyMeasured(c, p, false);
        return;
    }
    c.pendingMeasuredPreset = p;
    ImGui::OpenPopup(kFittedLookTitle);
}

void fittedLookPopup(EditorContext& c) {
    if (!ImGui::BeginPopupModal(kFittedLookTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    if (!c.pendingMeasuredPreset) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    const MeasuredPreset& p = *c.pendingMeasuredPreset;
    ImGui::Text("\"%s\" was fitted to a measured material with energy normalisation on\nand %s shading. "
                "Turn them on for the scene as well?",
                p.material.name.c_str(), std::string(toString(p.shading)).c_str());
    if (!c.document.scene().normalizeEnergy)
        ImGui::TextDisabled("Normalised, the lobes reflect 1/pi of what they do now under the same lights: a dark\n"
                            "paint looks near black under these. The tiles are lit pi times brighter.");
    if (ImGui::Button("Turn on and apply")) {
        applyMeasured(c, p, true);
        c.pendingMeasuredPreset.reset();
        ImGui::CloseCurrentPopup();
    }
    c.note("presets.fitted.turn_on");
    ImGui::SameLine();
    if (ImGui::Button("... and light as the tiles")) {
        applyMeasured(c, p, true, /*lightAsTiles=*/true);
        c.pendingMeasuredPreset.reset();
        ImGui::CloseCurrentPopup();
    }
    c.note("presets.fitted.light_as_tiles");
    ImGui::SameLine();
    if (ImGui::Button("Apply only")) {
        c.post(Message::Level::Info, lookDifference(c.document.scene(), p));
        applyMeasured(c, p, false);
        c.pendingMeasuredPreset.reset();
        ImGui::CloseCurrentPopup();
    }
    c.note("presets.fitted.apply_only");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
        c.pendingMeasuredPreset.reset();
        ImGui::CloseCurrentPopup();
    }
    c.note("presets.fitted.cancel");
    ImGui::EndPopup();
}

} // namespace

// The presets fitted to the 100 shipped measured materials, one shading model's at a time.
void drawMeasuredPresets(EditorContext& c) {
    ImGui::TextDisabled("Fitted to the MERL materials (Matusik et al. 2003) in BRDF space; hover for the error.");
    for (const ShadingModel shading : {ShadingModel::BlinnPhong, ShadingModel::Phong}) {
        if (shading != ShadingModel::BlinnPhong) ImGui::SameLine();
        if (ImGui::RadioButton(shading == ShadingModel::BlinnPhong ? "Blinn-Phong fits" : "Phong fits", c.measuredPresetShading == shading))
            c.measuredPresetShading = shading;
        c.note(shading == ShadingModel::BlinnPhong ? "presets.measured.blinn_phong" : "presets.measured.phong");
    }
    const float step = (kThumb + 14.0f) * uiScale();
    const int perRow = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / step));
    int shown = 0;
    for (const MeasuredPreset& p : shippedMeasuredPresets()) {
        if (p.shading != c.measuredPresetShading) continue;
        if (shown++ % perRow != 0) ImGui::SameLine();
        if (presetTile(c, p.material, "measured.", &p)) askOrApplyMeasured(c, p);
    }
    fittedLookPopup(c);
}

} // namespace phong
