// Lighting: ambient la, attenuation (the seed's Fatt, or per-light distance falloff) and the
// lights, each with enabled, kind (point, directional, spot), position, direction, cone,
// headlight, its own attenuation, ld and ls; Add and Remove.
#include "edit_widgets.h"
#include "file_actions.h"
#include "panels.h"

#include "phong/core/field_schema.h"
#include "phong/core/scene_json.h"
#include "phong/core/shadows.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <glm/trigonometric.hpp>

namespace phong {
namespace {


// A new light between the camera and its target, in view to be dragged and apart from the lights
// already there: the first up and to the right, each next one turned about the view axis by the
// golden angle (137.5 degrees), so three clicks on Add give three markers a user can pick apart.
Light newLight(const Scene& scene) {
    Light light;
    light.id = scene.unusedLightId();
    const Camera& cam = scene.camera;
    const float distance = glm::length(cam.target - cam.eye);
    const glm::vec3 forward = (cam.target - cam.eye) / distance;
    const glm::vec3 right = glm::normalize(glm::cross(forward, cam.safeUp()));
    const glm::vec3 up = glm::cross(right, forward);
    const glm::vec3 centre = cam.eye + forward * (0.6f * distance);
    const float spacing = 0.08f * distance; // about 30 pixels apart in a 400-pixel-high viewport
    for (int k = 0; k < 256; ++k) {
        const float angle = glm::radians(35.0f + 137.5f * static_cast<float>(k));
        const float radius = 0.25f * distance * (1.0f - 0.4f * static_cast<float>(k % 3) / 2.0f);
        light.position = centre + (right * std::cos(angle) + up * std::sin(angle)) * radius;
        bool apart = true;
        for (const Light& other : scene.lights) apart &= glm::length(other.position - light.position) > spacing;
        if (apart) break;
    }
    light.ld = light.ls = glm::vec3(0.8f);
    return light;
}

} // namespace

namespace {

void applyLightRig(EditorContext& c, const LightRig& rig) {
    if (c.execute(makeApplyLightRig(rig))) {
        c.selectedLight = -1;
        c.viewport.soloLight = -1;
        c.post(Message::Level::Info, "Light rig \"" + rig.name + "\" (Ctrl+Z takes it back)");
    }
}

void readUserLightRigs(EditorContext& c) {
    c.userLightRigs.clear();
    c.userLightRigsRead = true;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(c.paths.lightRigs(), ec)) {
        if (entry.path().extension() != ".json") continue;
        try {
            c.userLightRigs.push_back(loadLightRig(entry.path()));
        } catch (const InputError& e) {
            c.post(Message::Level::Warning, e.what());
        }
    }
    std::sort(c.userLightRigs.begin(), c.userLightRigs.end(), [](const LightRig& a, const LightRig& b) { return a.name < b.name; });
}

// Keeps the next small button of `label` on this line when it fits the panel, else starts a new
// line: a row of rig buttons wraps instead of running off a narrow panel.
void sameLineIfItFits(const char* label) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = ImGui::CalcTextSize(label).x + style.FramePadding.x * 2.0f;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
}

// Built-in rigs to apply (L cycles them), the user's saved ones, and Save as rig.
void drawLightRigs(EditorContext& c) {
    sectionHeading("Light rig (L: the next one)");
    const std::vector<LightRig>& rigs = builtinLightRigs();
    for (std::size_t i = 0; i < rigs.size(); ++i) {
        if (i > 0) sameLineIfItFits(rigs[i].name.c_str());
        if (ImGui::SmallButton(rigs[i].name.c_str())) {
            c.lightRigIndex = static_cast<int>(i);
            applyLightRig(c, rigs[i]);
        }
        if (c.widgetRects) c.note("rigs." + rigs[i].name);
    }
    if (!c.userLightRigsRead) readUserLightRigs(c);
    for (std::size_t i = 0; i < c.userLightRigs.size(); ++i) {
        sameLineIfItFits(c.userLightRigs[i].name.c_str());
        ImGui::PushID(static_cast<int>(i));
        if (ImGui::SmallButton(c.userLightRigs[i].name.c_str())) applyLightRig(c, c.userLightRigs[i]);
        ImGui::PopID();
    }
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    ImGui::InputText("##rig name", &c.lightRigName);
    ImGui::SameLine();
    if (ImGui::Button("Save as rig") && !c.lightRigName.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(c.paths.lightRigs(), ec);
        std::string file;
        for (const char ch : c.lightRigName) file += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
        const std::filesystem::path path = c.paths.lightRigs() / (file + ".json");
        try {
            saveLightRig(path, lightRigOf(c.document.scene(), c.lightRigName));
            c.post(Message::Level::Info, "Saved the lights as " + path.string());
            readUserLightRigs(c);
        } catch (const std::exception& e) {
            c.post(Message::Level::Error, e.what());
        }
    }
    c.note("rigs.save");
}

// The environment: none, a built-in, or the file dropped on the window; what it does to the light
// (intensity, rotation) and what shows behind the model.
void drawEnvironment(EditorContext& c) {
    sectionHeading("Environment");
    const Environment& e = c.document.scene().environment;
    // The file's name, a view into the scene's string: nothing is allocated per frame.
    const std::size_t slash = e.file.find_last_of('/');
    const char* shown = !e.on() ? "none" : e.file.c_str() + (slash == std::string::npos ? 0 : slash + 1);
    if (ImGui::BeginCombo("environment", shown)) {
        if (ImGui::Selectable("none", !e.on())) setEnvironmentFile(c, "");
        c.note("environment.none");
        for (const std::string_view name : builtinEnvironmentNames()) {
            const std::string label(name); // only while the list is open
            if (ImGui::Selectable(label.c_str(), e.file == name)) setEnvironmentFile(c, label);
            c.note("environment." + label);
        }
        if (e.on() && !isBuiltinEnvironment(e.file)) ImGui::Selectable(shown, true);
        if (ImGui::Selectable("Choose file...")) openFileBrowser(c, BrowseFor::Environment, isBuiltinEnvironment(e.file) ? "" : e.file);
        c.note("environment.choose_file");
        ImGui::EndCombo();
    }
    c.note("environment.file");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\nLight from an image of the world around the scene. Drop an .hdr panorama on the window for your own.",
                          e.on() ? e.file.c_str() : "none");
    if (!e.on()) return;
    const auto fields = environmentFields();
    PathBuffer path;
    editSlider(c, "intensity", path.section("environment", "intensity"), e.intensity, 0.0f, 4.0f, "%.2f", ImGuiSliderFlags_None);
    editSlider(c, "rotation", path.section("environment", "rotation_deg"), e.rotationDeg, fieldSpec(fields, "rotation_deg"));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Or Alt+drag in the viewport, away from the light markers.");
    editChoice(c, "behind", path.section("environment", "background"), toString(e.background), environmentBackgroundNameList());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("What shows where no model is: the background colour, the image, or the image blurred.");
    if (!e.sun) {
        if (ImGui::SmallButton("Sun from the environment")) takeSunFromEnvironment(c);
        c.note("environment.take_sun");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The environment casts no shadow. This takes its brightest compact region (a sun) out\n"
                              "as a directional light that does, and draws the rest as before: one undo step.");
    } else {
        editCheckbox(c, "sun taken out", path.section("environment", "sun"), e.sun);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Its sun is drawn as the sky around it, and a light carries its light.\n"
                              "Untick to draw it whole again (the light stays: remove it in its row).");
    }
}

} // namespace

void applyNextLightRig(EditorContext& c) {
    const std::vector<LightRig>& rigs = builtinLightRigs();
    const int count = static_cast<int>(rigs.size());
    c.lightRigIndex = (c.lightRigIndex + 1) % count;
    // With no environment, "none" would turn the model black: L passes it by.
    if (!c.document.scene().environment.on() && rigs[static_cast<std::size_t>(c.lightRigIndex)].name == kNoLightsRigName)
        c.lightRigIndex = (c.lightRigIndex + 1) % count;
    applyLightRig(c, rigs[static_cast<std::size_t>(c.lightRigIndex)]);
}

namespace {

// The scene's attenuation: none, a constant Fatt, or 1 / (c0 + c1 d + c2 d^2).
void drawSceneAttenuation(EditorContext& c) {
    const Attenuation& a = c.document.scene().attenuation;
    sectionHeading("Attenuation");
    const auto fields = attenuationFields();
    PathBuffer path;
    editChoice(c, "mode", path.section("attenuation", "mode"), toString(a.mode), attenuationModeNameList());
    if (a.mode == AttenuationMode::Constant) {
        editSlider(c, "Fatt", path.section("attenuation", "Fatt"), a.Fatt, fieldSpec(fields, "Fatt"));
    } else if (a.mode == AttenuationMode::Distance) {
        ImGui::TextDisabled("f = min(1, 1 / (c0 + c1 d + c2 d^2))");
        editDrag(c, "c0", path.section("attenuation", "c0"), a.c0, 0.01f, fieldSpec(fields, "c0"));
        editDrag(c, "c1", path.section("attenuation", "c1"), a.c1, 0.01f, fieldSpec(fields, "c1"));
        editDrag(c, "c2", path.section("attenuation", "c2"), a.c2, 0.01f, fieldSpec(fields, "c2"));
    }
}

// Add light (where it is in view and apart from the others), and how many there are of the most.
void drawAddLight(EditorContext& c) {
    const Scene& scene = c.document.scene();
    const bool full = scene.lights.size() >= static_cast<std::size_t>(kMaxLights);
    if (full) ImGui::BeginDisabled();
    if (ImGui::Button("Add light")) {
        if (c.execute(std::make_unique<AddLightCommand>(newLight(scene))))
            c.selectedLight = static_cast<int>(c.document.scene().lights.size()) - 1;
    }
    c.note("lights.add");
    if (full) {
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "The maximum of %d lights is reached.", kMaxLights);
    } else {
        ImGui::SameLine();
        ImGui::TextDisabled("%zu of %d", scene.lights.size(), kMaxLights);
    }
}

// One light's fields: kind, place, cone, headlight, shadows, its own attenuation, colours;
// Remove (done after the list: `removeId`) and solo.
void drawLightEditor(EditorContext& c, const Light& light, std::size_t i, PathBuffer& path, std::string& removeId) {
    // Paths on the stack: nothing is allocated per frame.
    const auto at = [&](const char* field) { return path.light(light.id, field); };
    const bool solo = c.viewport.soloLight == static_cast<int>(i);
    editCheckbox(c, "enabled", at("enabled"), light.enabled);
    editChoice(c, "kind", at("kind"), toString(light.kind), lightKindNameList());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("point: from its position in every direction. directional: a sun, along its direction,\n"
                          "with no falloff. spot: from its position into a cone around its direction.");
    if (light.kind != LightKind::Directional) editDrag3(c, "position", at("position"), light.position, 0.02f);
    if (light.kind != LightKind::Point) editDrag3(c, "direction", at("direction"), light.direction, 0.01f);
    if (light.kind == LightKind::Spot) {
        const auto own = lightFields();
        editSlider(c, "inner (deg)", at("inner_deg"), light.innerDeg, fieldSpec(own, "inner_deg"), "%.1f");
        editSlider(c, "outer (deg)", at("outer_deg"), light.outerDeg, fieldSpec(own, "outer_deg"), "%.1f");
    }
    // Switching keeps the light where it is: its position and direction change frame with it.
    bool headlight = light.headlight;
    if (ImGui::Checkbox("headlight", &headlight)) {
        const Light moved = withHeadlight(light, headlight, c.document.scene().camera);
        std::vector<std::unique_ptr<Command>> edits;
        edits.push_back(std::make_unique<SetPropertyCommand>(std::string(at("headlight")), headlight));
        edits.push_back(std::make_unique<SetPropertyCommand>(std::string(at("position")), toJson(moved.position)));
        edits.push_back(std::make_unique<SetPropertyCommand>(std::string(at("direction")), toJson(moved.direction)));
        c.execute(std::make_unique<CompositeCommand>((headlight ? "Headlight " : "Placed light ") + light.id, std::move(edits)));
        c.document.endEdit();
    }
    c.notePath(at("headlight"));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Position and direction in the camera's frame (x right, y up, looking down -z):\n"
                          "the light follows the camera, as a model viewer's headlight does.");
    editCheckbox(c, "shadows", at("shadows"), light.shadows);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Casts shadows (a shadow map: six faces for a point light, one for a spot or\n"
                          "a directional light). At most %d lights at once; the rest are drawn unshadowed.",
                          kMaxShadowedLights);
    if (light.shadows && light.enabled && shadowSlot(c.document.scene(), i) < 0)
        ImGui::TextDisabled("no shadow: %d lights before it cast them already", kMaxShadowedLights);
    if (light.kind != LightKind::Directional) {
        editChoice(c, "attenuation", at("attenuation"), toString(light.attenuation), lightAttenuationNameList());
        const auto own = lightFields();
        if (light.attenuation == LightAttenuation::Constant) {
            editSlider(c, "Fatt", at("Fatt"), light.own.Fatt, fieldSpec(own, "Fatt"));
        } else if (light.attenuation == LightAttenuation::Distance) {
            editDrag(c, "c0", at("c0"), light.own.c0, 0.01f, fieldSpec(own, "c0"));
            editDrag(c, "c1", at("c1"), light.own.c1, 0.01f, fieldSpec(own, "c1"));
            editDrag(c, "c2", at("c2"), light.own.c2, 0.01f, fieldSpec(own, "c2"));
        }
    }
    editColour(c, "ld diffuse", at("ld"), light.ld, true);
    editColour(c, "ls specular", at("ls"), light.ls, true);
    if (ImGui::Button("Remove")) removeId = light.id;
    c.note(at("remove"));
    ImGui::SameLine();
    // A view setting, not an edit: the viewport shows this light's diffuse and specular alone.
    bool soloed = solo;
    if (ImGui::Checkbox("solo", &soloed)) c.viewport.soloLight = soloed ? static_cast<int>(i) : -1;
    c.note(at("solo"));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show only this light's contribution (no ambient, no other light).");
}

} // namespace

void drawLightingPanel(EditorContext& c) {
    const Scene& scene = c.document.scene();
    editColour(c, "la ambient", "ambient", scene.ambient, true);

    // Scene-wide: it changes every material, so it sits with the lights, not with one material.
    editCheckbox(c, "normalize energy", "normalize_energy", scene.normalizeEnergy);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Scale the lobes so every material conserves energy: kd/pi, and (n+2)/2pi for Phong or\n"
                          "(n+8)/8pi for Blinn-Phong, so a change of n keeps the highlight's energy.");

    drawSceneAttenuation(c);

    drawEnvironment(c);
    drawLightRigs(c);

    sectionHeading("Lights");
    editCheckbox(c, "shadow catcher", "shadow_catcher", scene.shadowCatcher);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("An invisible ground under the model that shows only the shadows falling on it, over the\n"
                          "background: turn on a light's shadows (or Sun from the environment) to see them.");
    drawAddLight(c);

    PathBuffer path; // paths on the stack: nothing is allocated per frame
    std::string removeId;
    for (std::size_t i = 0; i < c.document.scene().lights.size(); ++i) {
        const Light light = c.document.scene().lights[i]; // a copy: edits below change the scene
        ImGui::PushID(light.id.c_str());
        const bool selected = c.selectedLight == static_cast<int>(i);
        if (selected) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
        char header[128];
        const bool solo = c.viewport.soloLight == static_cast<int>(i);
        // A headlight has no marker in the viewport (hasViewportMarker): its row says where it is.
        std::snprintf(header, sizeof header, "%s%s%s%s###header", light.id.c_str(), light.enabled ? "" : " (off)",
                      solo ? " (solo)" : "", light.headlight ? " (headlight: follows the camera)" : "");
        const bool open = ImGui::CollapsingHeader(header);
        if (ImGui::IsItemClicked()) c.selectedLight = static_cast<int>(i);
        if (open) drawLightEditor(c, light, i, path, removeId);
        ImGui::PopID();
    }
    if (!removeId.empty() && c.execute(std::make_unique<RemoveLightCommand>(removeId))) {
        c.selectedLight = -1;
        c.viewport.soloLight = -1; // the indices after it moved
    }
    if (c.viewport.soloLight >= static_cast<int>(c.document.scene().lights.size())) c.viewport.soloLight = -1;
}

} // namespace phong
