// Lobe: the selected material's reflection in the plane of incidence, for a unit white light at
// the incidence angle (a slider, or drag the light's line in the polar plot): a polar plot and a
// cartesian one of the intensity sent toward each outgoing angle, Phong and Blinn-Phong overlaid
// (phong/core/lobe.h; ambient excluded; the scene's energy normalisation applies).
#include "panels.h"

#include "phong/core/lobe.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

namespace phong {
namespace {

const ImU32 kPhongColour = IM_COL32(255, 140, 60, 255);
const ImU32 kBlinnColour = IM_COL32(90, 170, 255, 255);
const ImU32 kGrid = IM_COL32(80, 80, 90, 255);
const ImU32 kLightColour = IM_COL32(240, 210, 70, 255);

// What a curve plots: the intensity's luminance (Rec. 709 weights), so one line per model.
float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

void resample(EditorContext& c, const Material& m) {
    LobeState& s = c.lobe;
    const bool normalized = c.document.scene().normalizeEnergy;
    if (s.sampledMaterial == m && s.sampledIncidence == s.incidenceDeg && s.sampledNormalized == normalized) return;
    s.phong = sampleLobe(m, ShadingModel::Phong, normalized, s.incidenceDeg);
    s.blinnPhong = sampleLobe(m, ShadingModel::BlinnPhong, normalized, s.incidenceDeg);
    s.sampledMaterial = m;
    s.sampledIncidence = s.incidenceDeg;
    s.sampledNormalized = normalized;
}

float peakOf(const LobeState& s) {
    float peak = 0.0f;
    for (const auto* lobe : {&s.phong, &s.blinnPhong})
        for (const LobeSample& x : *lobe) peak = std::max(peak, luminance(x.intensity));
    return std::max(peak, 1e-6f);
}

// The polar plot: the surface along the bottom, N up; dragging in it sets the incidence.
void polarPlot(EditorContext& c, ImVec2 size, float peak) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("polar", size);
    c.note("lobe.polar");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin(at.x + size.x * 0.5f, at.y + size.y - 4.0f);
    const float radius = std::min(size.x * 0.5f, size.y - 8.0f);
    if (ImGui::IsItemActive()) { // the light follows the mouse, on the incidence side
        const ImVec2 m = ImGui::GetIO().MousePos;
        const float angle = glm::degrees(std::atan2(std::abs(m.x - origin.x), std::max(origin.y - m.y, 0.0f)));
        c.lobe.incidenceDeg = std::clamp(angle, 0.0f, 89.0f);
    }
    const auto point = [&](float thetaDeg, float r) {
        const float t = glm::radians(thetaDeg);
        return ImVec2(origin.x + std::sin(t) * r * radius, origin.y - std::cos(t) * r * radius);
    };
    for (const float ring : {0.5f, 1.0f}) draw->PathArcTo(origin, ring * radius, -3.14159f, 0.0f, 48), draw->PathStroke(kGrid, 0, 1.0f);
    draw->AddLine(ImVec2(origin.x - radius, origin.y), ImVec2(origin.x + radius, origin.y), kGrid, 1.5f);
    draw->AddLine(origin, point(0.0f, 1.0f), kGrid);
    draw->AddLine(origin, point(-c.lobe.incidenceDeg, 1.0f), kLightColour, 2.0f);
    draw->AddCircleFilled(point(-c.lobe.incidenceDeg, 1.0f), 5.0f, kLightColour);
    for (const auto& [lobe, colour] : {std::pair{&c.lobe.phong, kPhongColour}, {&c.lobe.blinnPhong, kBlinnColour}}) {
        for (const LobeSample& x : *lobe) draw->PathLineTo(point(static_cast<float>(x.thetaDeg), luminance(x.intensity) / peak));
        draw->PathStroke(colour, 0, 2.0f);
    }
}

// The cartesian plot: outgoing angle -90..90 across, intensity up, the mirror angle marked.
void cartesianPlot(EditorContext& c, ImVec2 size, float peak) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);
    c.note("lobe.cartesian");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(at.x + size.x, at.y + size.y);
    draw->AddRect(at, end, kGrid);
    const auto point = [&](float thetaDeg, float value) {
        return ImVec2(at.x + (thetaDeg + 90.0f) / 180.0f * size.x, end.y - value / peak * (size.y - 4.0f));
    };
    draw->AddLine(point(0.0f, 0.0f), ImVec2(point(0.0f, 0.0f).x, at.y), kGrid);
    draw->AddLine(point(c.lobe.incidenceDeg, 0.0f), ImVec2(point(c.lobe.incidenceDeg, 0.0f).x, at.y), IM_COL32(240, 210, 70, 90));
    for (const auto& [lobe, colour] : {std::pair{&c.lobe.phong, kPhongColour}, {&c.lobe.blinnPhong, kBlinnColour}}) {
        for (const LobeSample& x : *lobe) draw->PathLineTo(point(static_cast<float>(x.thetaDeg), luminance(x.intensity)));
        draw->PathStroke(colour, 0, 2.0f);
    }
    draw->AddText(ImVec2(at.x + 3, end.y - ImGui::GetTextLineHeight() - 2), kGrid, "-90");
    draw->AddText(ImVec2(end.x - ImGui::CalcTextSize("90").x - 3, end.y - ImGui::GetTextLineHeight() - 2), kGrid, "90");
}

} // namespace

void drawLobePanel(EditorContext& c) {
    const Material* m = c.document.scene().findMaterial(c.selectedMaterial);
    if (!m) {
        ImGui::TextDisabled("No material selected.");
        return;
    }
    ImGui::SetNextItemWidth(std::min(220.0f * uiScale(), ImGui::GetContentRegionAvail().x * 0.4f));
    ImGui::SliderFloat("incidence", &c.lobe.incidenceDeg, 0.0f, 89.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
    c.note("lobe.incidence");
    ImGui::SameLine();
    ImGui::TextColored(ImColor(kPhongColour).Value, "Phong");
    ImGui::SameLine();
    ImGui::TextColored(ImColor(kBlinnColour).Value, "Blinn-Phong");
    ImGui::SameLine();
    ImGui::TextDisabled("(%s, luminance; drag the light in the polar plot)", m->name.c_str());
    resample(c, *m);
    const float peak = peakOf(c.lobe);
    const float height = std::max(60.0f, ImGui::GetContentRegionAvail().y - 4.0f);
    const float width = ImGui::GetContentRegionAvail().x;
    const float polarWidth = std::min(width * 0.5f, height * 2.0f);
    polarPlot(c, ImVec2(polarWidth, height), peak);
    ImGui::SameLine();
    cartesianPlot(c, ImVec2(std::max(60.0f, width - polarWidth - ImGui::GetStyle().ItemSpacing.x), height), peak);
}

} // namespace phong
