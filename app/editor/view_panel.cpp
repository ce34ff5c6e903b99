// View: shading model (the seed's per-vertex look is "gouraud"), debug view, output encoding,
// background, overlays, the frame-time graph and the viewport screenshot.
#include "compare.h"
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/field_schema.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace phong {
namespace {


// A/B: hold the material side of the scene as A, then compare it with what the edits make of it.
void drawCompareSection(EditorContext& c) {
    sectionHeading("Compare A/B");
    CompareState& s = c.compare;
    if (ImGui::Button(s.holding ? "Hold again" : "Hold as A")) holdAsA(c);
    c.note("compare.hold");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Keep the materials and the shading model as they are now as A: the viewport then\n"
                          "shows A left of a split line (drag it) and the current state right of it.");
    if (!s.holding) return;
    ImGui::SameLine();
    if (ImGui::Button("Swap")) swapAB(c);
    c.note("compare.swap");
    ImGui::SameLine();
    if (ImGui::Button("Stop")) stopComparing(c);
    c.note("compare.stop");
    ImGui::SliderFloat("split", &s.split, 0.0f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    c.note("compare.split");
    ImGui::Checkbox("difference", &s.difference);
    c.note("compare.difference");
    if (s.difference) {
        ImGui::SliderFloat("gain", &s.gain, 1.0f, 255.0f, "x%.0f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("Black where A and B are equal, then red, yellow; white is a difference of %.1f/255.", 255.0f / s.gain);
        ImGui::PopStyleColor();
    } else {
        ImGui::TextDisabled("A (held, %s) left | current (%s) right", toString(s.held.shading).data(),
                            toString(c.document.scene().shading).data());
    }
}

} // namespace

void drawViewPanel(EditorContext& c) {
    const Scene& scene = c.document.scene();
    editChoice(c, "shading", "shading", toString(scene.shading), shadingNameList());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("phong: per fragment. blinn-phong: half vector. gouraud: per vertex, as the seed's shader did.");
    editChoice(c, "view", "view", toString(scene.view), viewNameList());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("full, ambient, diffuse, specular: the terms of equation (7). normals: the normal lit with,\n"
                          "bump and normal maps applied. texcoords: u red, v green. map_...: that map alone.");
    editChoice(c, "tone map", "tone_map", toString(scene.toneMap), toneMapNameList());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("How light beyond 1 is shown. none: clipped, as the seed's equation. neutral: Khronos PBR\n"
                          "Neutral (colours kept up to 0.76). aces: Narkowicz's ACES fit. agx: AgX, soft and desaturating.");
    {
        const FieldSpec& spec = fieldSpec(sceneFields(), "exposure");
        editSlider(c, "exposure", "exposure", scene.exposure, -6.0f, 6.0f, "%+.1f EV", ImGuiSliderFlags_None);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The light times 2^EV before the tone map (Ctrl+click to type, %g to %g).",
                              static_cast<double>(spec.min), static_cast<double>(spec.max));
    }
    editChoice(c, "output", "output", toString(scene.output), outputNameList());
    editColour(c, "background", "background", scene.background);
    ImGui::Checkbox("wireframe overlay", &c.viewport.wireframe);
    c.note("viewport.wireframe");
    ImGui::Checkbox("light markers", &c.viewport.lightMarkers);
    ImGui::Checkbox("half size while dragging", &c.viewport.reduceWhileDragging);
    c.note("viewport.reduce_while_dragging");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("When a full frame takes longer than 1/30 s, a drag draws the viewport at half size;\n"
                          "the frame after the drag is full quality.");
    ImGui::Checkbox("refine when still", &c.viewport.refineAtRest);
    c.note("viewport.refine_at_rest");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Once the view stops changing, 16 frames with sub-pixel camera offsets are averaged:\n"
                          "smooth edges and thin highlights, then the viewport stops drawing. Off: the plain\n"
                          "single-sampled frame, as every frame during a drag.");
    {
        const bool environment = scene.environment.on();
        ImGui::BeginDisabled(!environment || !c.viewport.refineAtRest);
        ImGui::Checkbox("converge the environment", &c.viewport.convergeEnvironment);
        ImGui::EndDisabled();
        c.note("viewport.converge_environment");
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("At rest, the environment's light is sampled (its bright regions and each lobe) frame after\n"
                              "frame instead of read from its prefiltered images: the exact integral, to about 1/255,\n"
                              "at grazing angles and for Blinn-Phong too. Measured materials are always drawn this way.%s",
                              environment ? "" : "\n(The scene has no environment: Lighting panel.)");
        if (c.viewport.refineAtRest && c.viewport.refinementGoal > 0) {
            // Where the refinement is: the status a user waits on for the converged image.
            ImGui::TextDisabled("%s %d of %d frames", c.viewport.refiningRadiance ? "converging:" : "refining:",
                                c.viewport.refinementSamples, c.viewport.refinementGoal);
        }
    }

    drawCompareSection(c);

    sectionHeading("Frame time");
    float peak = 0.0f;
    for (float t : c.frameTimesMs) peak = std::max(peak, t);
    const int count = static_cast<int>(c.frameTimesMs.size());
    const float last = c.frameTimesMs[static_cast<std::size_t>((c.frameTimeCursor + count - 1) % count)];
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%.2f ms (peak %.2f)", last, peak);
    // PlotLines in 1.86 takes no negative width (it drew a one-pixel strip): the width is given.
    ImGui::PlotLines("##frametimes", c.frameTimesMs.data(), count, c.frameTimeCursor, overlay, 0.0f,
                     std::max(peak * 1.2f, 1.0f), ImVec2(ImGui::GetContentRegionAvail().x, 50.0f * uiScale()));
    c.note("view.frame_times");
    ImGui::TextDisabled("Drawn only when something changes.");

    sectionHeading("Screenshot (F12)");
    ImGui::InputInt2("size", c.screenshotSize);
    c.screenshotSize[0] = std::clamp(c.screenshotSize[0], 16, 8192);
    c.screenshotSize[1] = std::clamp(c.screenshotSize[1], 16, 8192);
    ImGui::InputText("file##screenshot", &c.screenshotPath);
    if (ImGui::Button("Save screenshot")) {
        const std::string error = c.services->saveViewportScreenshot(c.screenshotPath, c.screenshotSize[0], c.screenshotSize[1]);
        if (error.empty()) {
            c.post(Message::Level::Info, "Viewport saved to " + c.screenshotPath);
        } else {
            c.post(Message::Level::Error, error);
        }
    }

    if (ImGui::CollapsingHeader("Developer")) {
        if (ImGui::Button("Reload shaders (F5)")) {
            const std::string error = c.services->reloadShaders();
            c.post(error.empty() ? Message::Level::Info : Message::Level::Error, error.empty() ? "Shaders reloaded" : error);
        }
    }
}

void drawTransformPanel(EditorContext& c) {
    const Scene& scene = c.document.scene();
    const std::string_view model = scene.model.isFile() ? std::string_view(scene.model.filePath) : toString(scene.model.primitive);
    char line[512]; // on the stack: nothing allocated per frame; a longer path is cut here and in full in the tooltip
    std::snprintf(line, sizeof line, "Model: %.*s", static_cast<int>(model.size()), model.data());
    textCutToWidth(line, true); // a long path must not widen the column
    PathBuffer path;
    editDrag3(c, "translate", path.section("transform", "translate"), scene.transform.translate, 0.01f);
    editDrag3(c, "rotate (deg)", path.section("transform", "rotate_deg"), scene.transform.rotateDeg, 0.5f);
    editDrag(c, "scale", path.section("transform", "scale"), scene.transform.scale, 0.005f,
             fieldSpec(transformFields(), "scale"));
    if (scene.model.isFile()) {
        // Generated normals are smooth across edges flatter than this, hard across sharper ones.
        editSliderOnRelease(c, "crease angle", "model.crease_deg", static_cast<int>(std::lround(scene.model.creaseDeg)), 0,
                            180, "%d deg");
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("In the viewport: Shift+drag moves, Ctrl+drag rotates, Ctrl+wheel scales.");
    ImGui::PopStyleColor();
    sectionHeading("Camera");
    editDrag(c, "fov y (deg)", path.section("camera", "fov_y_deg"), scene.camera.fovYDeg, 0.2f,
             fieldSpec(cameraFields(), "fov_y_deg"));
    editDrag3(c, "eye", path.section("camera", "eye"), scene.camera.eye, 0.02f);
    editDrag3(c, "target", path.section("camera", "target"), scene.camera.target, 0.02f);
}

} // namespace phong
