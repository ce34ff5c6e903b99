// Lobe: the selected material's reflection in the plane of incidence, for a unit white light at
// the incidence angle (a slider, or drag the light's line in the polar plot): a polar plot and a
// cartesian one of the intensity sent toward each outgoing angle, Phong and Blinn-Phong overlaid
// (phong/core/lobe.h; ambient excluded; the scene's energy normalisation applies). With a
// measured BRDF (the material's, or A's while comparing) its lobe is overlaid in white and its
// image slices beside the selected material's take the 3D view's place.
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/lobe.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <glm/trigonometric.hpp>

namespace phong {
namespace {

const ImU32 kPhongColour = IM_COL32(255, 140, 60, 255);
const ImU32 kBlinnColour = IM_COL32(90, 170, 255, 255);
const ImU32 kGrid = IM_COL32(80, 80, 90, 255);
const ImU32 kLightColour = IM_COL32(240, 210, 70, 255);
const ImU32 kMeasuredColour = IM_COL32(235, 235, 235, 255);
constexpr int kSliceCells = 45; // 2 degrees a cell: 2,025 rectangles an image

// A plot's title over it, in the grid's colour; the plot is drawn below in what is left of `size`.
ImVec2 caption(const char* text, ImVec2 size) {
    textCutToWidth(text, true, size.x);
    return ImVec2(size.x, std::max(20.0f, size.y - ImGui::GetTextLineHeightWithSpacing()));
}

// A legend entry on the row so far, or at the start of the next one where it would be cut.
void flowText(ImVec4 colour, const char* text) {
    ImGui::SameLine();
    if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize(text).x) ImGui::NewLine();
    ImGui::TextColored(colour, "%s", text);
}

// What a curve plots: the intensity's luminance (Rec. 709 weights), so one line per model.
float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

void resample(EditorContext& c, const Material& m) {
    LobeState& s = c.lobe;
    const bool normalized = c.document.scene().normalizeEnergy;
    if (s.sampledMaterial == m && s.sampledIncidence == s.incidenceDeg && s.sampledNormalized == normalized) return;
    s.phong = sampleLobe(m, ShadingModel::Phong, normalized, s.incidenceDeg);
    // Over the whole hemisphere, for the 3D view: each direction scaled by the intensity sent there.
    s.phong3d.clear();
    const float i = glm::radians(s.incidenceDeg);
    const glm::vec3 L(-std::sin(i), 0.0f, std::cos(i));
    for (int ring = 0; ring < kLobe3dRings; ++ring)
        for (int segment = 0; segment < kLobe3dSegments; ++segment) {
            const float theta = glm::radians(90.0f) * static_cast<float>(ring) / static_cast<float>(kLobe3dRings - 1);
            const float phi = glm::radians(360.0f) * static_cast<float>(segment) / static_cast<float>(kLobe3dSegments);
            const glm::vec3 V(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            s.phong3d.push_back(V * luminance(reflectedIntensity(m, ShadingModel::Phong, normalized, L, V)));
        }
    s.blinnPhong = sampleLobe(m, ShadingModel::BlinnPhong, normalized, s.incidenceDeg);
    s.sampledMaterial = m;
    s.sampledIncidence = s.incidenceDeg;
    s.sampledNormalized = normalized;
}

// The measured BRDF to show beside the lobes: the material's own, or, while A is held, A's
// material of the same id (so a fit made from it is drawn against it).
// A view of the scene's own string: nothing is copied per frame.
std::string_view measuredSourceFor(const EditorContext& c, const Material& m) {
    if (!m.measured.empty()) return m.measured;
    if (c.compare.holding)
        if (const Material* a = c.compare.held.findMaterial(c.selectedMaterial)) return a->measured;
    return {};
}

void resampleMeasured(EditorContext& c, const Material& m) {
    LobeState& s = c.lobe;
    const std::string_view source = measuredSourceFor(c, m);
    if (source != s.measuredSource) s.measuredSource = source; // copied only when it changes
    if (s.measuredSource.empty()) {
        s.measured.clear();
        s.slice = {};
        return;
    }
    const ShadingModel shading = c.document.scene().shading;
    const bool lobeStale = s.sampledMeasured != s.measuredSource || s.sampledMeasuredIncidence != s.incidenceDeg;
    const bool sliceStale = s.sampledMeasured != s.measuredSource || !(s.slicedMaterial == m) || s.slicedShading != shading;
    if (!lobeStale && !sliceStale) return;
    try {
        const auto table = c.services->measuredLibrary().table(s.measuredSource);
        if (lobeStale) s.measured = sampleLobe(*table, s.incidenceDeg);
        // The fitted side: the selected material's lobes as a fit reads them (normalised).
        const LobeBrdf lobes = LobeBrdf::normalised(glm::dvec3(m.kd * m.Od), glm::dvec3(m.ks * m.Os), m.n,
                                                    shading == ShadingModel::BlinnPhong ? shading : ShadingModel::Phong);
        if (sliceStale) {
            s.slice = brdfSlice(*table, lobes, kSliceCells);
            s.difference.resize(s.slice.measured.size());
            for (std::size_t i = 0; i < s.difference.size(); ++i) s.difference[i] = glm::abs(s.slice.fitted[i] - s.slice.measured[i]);
        }
    } catch (const InputError&) {
        s.measured.clear();
        s.slice = {};
    }
    s.sampledMeasured = s.measuredSource;
    s.sampledMeasuredIncidence = s.incidenceDeg;
    s.slicedMaterial = m;
    s.slicedShading = shading;
}

// One image slice, `values` on a log scale (BRDF Explorer's): log(1 + v / floor) against the peak's.
void sliceImage(const std::vector<glm::vec3>& values, int cells, float peak, ImVec2 size, const char* title) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float floor = std::max(peak * 1e-4f, 1e-6f), top = std::log1p(peak / floor);
    const float cell = std::min(size.x, size.y - ImGui::GetTextLineHeight()) / static_cast<float>(cells);
    const float y0 = at.y + ImGui::GetTextLineHeight();
    draw->AddText(at, IM_COL32(200, 200, 200, 255), title);
    for (int row = 0; row < cells; ++row)
        for (int column = 0; column < cells; ++column) {
            const glm::vec3 v = values[static_cast<std::size_t>(row * cells + column)];
            const auto channel = [&](float x) { return static_cast<int>(255.0f * std::clamp(std::log1p(std::max(x, 0.0f) / floor) / top, 0.0f, 1.0f)); };
            const ImVec2 min(at.x + static_cast<float>(column) * cell, y0 + static_cast<float>(row) * cell);
            draw->AddRectFilled(min, ImVec2(min.x + cell, min.y + cell), IM_COL32(channel(v.r), channel(v.g), channel(v.b), 255));
        }
}

// Measured, fitted and their difference: theta_h across, theta_d down, phi_d 90 degrees.
void slicePlots(EditorContext& c, ImVec2 size) {
    const BrdfSlice& s = c.lobe.slice;
    const auto count = static_cast<std::size_t>(s.size * s.size);
    if (s.measured.size() != count || s.fitted.size() != count || c.lobe.difference.size() != count || count == 0) return;
    float peak = 1e-6f;
    for (const glm::vec3& v : s.measured) peak = std::max({peak, v.r, v.g, v.b});
    ImGui::BeginGroup();
    const float axesRow = ImGui::GetTextLineHeightWithSpacing();
    const float side = std::min(size.y - axesRow, (size.x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f);
    sliceImage(s.measured, s.size, peak, ImVec2(side, side), "measured");
    ImGui::SameLine();
    sliceImage(s.fitted, s.size, peak, ImVec2(side, side), "lobes");
    ImGui::SameLine();
    sliceImage(c.lobe.difference, s.size, peak, ImVec2(side, side), "|difference|");
    // What the images' axes are, under them (it was in the tooltip alone).
    textCutToWidth("theta_h 0-90 across, theta_d 0-90 down, phi_d 90; log scale", true, size.x);
    c.note("lobe.slices.axes");
    ImGui::EndGroup();
    c.note("lobe.slices");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Image slices (as BRDF Explorer draws them): theta_h 0-90 across, theta_d 0-90 down, phi_d 90;\n"
                          "log scale, white at the measurement's peak (%.3g /sr). \"lobes\": the selected material's,\n"
                          "energy-normalised, in the scene's shading.", static_cast<double>(peak));
}

float peakOf(const LobeState& s) {
    float peak = 0.0f;
    for (const LobeSample& x : s.measured) peak = std::max(peak, luminance(x.intensity));
    for (const auto* lobe : {&s.phong, &s.blinnPhong})
        for (const LobeSample& x : *lobe) peak = std::max(peak, luminance(x.intensity));
    return std::max(peak, 1e-6f);
}

// The polar plot: the surface along the bottom, N up; dragging in it sets the incidence.
void polarPlot(EditorContext& c, ImVec2 size, float peak) {
    ImGui::BeginGroup();
    size = caption("plane of incidence (N up)", size);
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
    for (const auto& [lobe, colour] :
         {std::pair{&c.lobe.phong, kPhongColour}, {&c.lobe.blinnPhong, kBlinnColour}, {&c.lobe.measured, kMeasuredColour}}) {
        for (const LobeSample& x : *lobe) draw->PathLineTo(point(static_cast<float>(x.thetaDeg), luminance(x.intensity) / peak));
        draw->PathStroke(colour, 0, 2.0f);
    }
    ImGui::EndGroup();
}

// The cartesian plot: outgoing angle -90..90 across, intensity up, the mirror angle marked.
void cartesianPlot(EditorContext& c, ImVec2 size, float peak) {
    ImGui::BeginGroup();
    size = caption("intensity by outgoing angle", size);
    // The angles under the frame, never over the curves (which run along its bottom).
    const float tickRow = ImGui::GetTextLineHeight() + 2.0f;
    size.y = std::max(20.0f, size.y - tickRow - ImGui::GetStyle().ItemSpacing.y);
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
    for (const auto& [lobe, colour] :
         {std::pair{&c.lobe.phong, kPhongColour}, {&c.lobe.blinnPhong, kBlinnColour}, {&c.lobe.measured, kMeasuredColour}}) {
        for (const LobeSample& x : *lobe) draw->PathLineTo(point(static_cast<float>(x.thetaDeg), luminance(x.intensity)));
        draw->PathStroke(colour, 0, 2.0f);
    }
    const ImU32 tickColour = ImGui::GetColorU32(ImGuiCol_TextDisabled);
    ImGui::Dummy(ImVec2(size.x, tickRow)); // the angles' row, where they are drawn
    c.note("lobe.cartesian.ticks");
    const ImVec2 ticksAt = ImGui::GetItemRectMin();
    // -90 at the left, 90 at the right, 0 under the normal where it clears both, "deg" where it fits.
    const float gap = ImGui::CalcTextSize(" ").x;
    const float left = ImGui::CalcTextSize("-90").x, zero = ImGui::CalcTextSize("0").x;
    const char* right = left + gap + zero + gap + ImGui::CalcTextSize("90 deg").x * 2.0f <= size.x ? "90 deg" : "90";
    const float rightX = end.x - ImGui::CalcTextSize(right).x, zeroX = point(0.0f, 0.0f).x - zero * 0.5f;
    draw->AddText(ticksAt, tickColour, "-90");
    if (zeroX >= ticksAt.x + left + gap && zeroX + zero + gap <= rightX) draw->AddText(ImVec2(zeroX, ticksAt.y), tickColour, "0");
    if (rightX >= ticksAt.x + left + gap) draw->AddText(ImVec2(rightX, ticksAt.y), tickColour, right);
    ImGui::EndGroup();
}

// The Phong lobe in 3D, seen from above and to the side: a wire mesh over the hemisphere whose
// distance from the point lit is the intensity sent that way, the light's direction in yellow.
void lobe3dPlot(EditorContext& c, ImVec2 size, float peak) {
    ImGui::BeginGroup();
    size = caption("Phong lobe in 3D", size);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);
    c.note("lobe.3d");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 centre(at.x + size.x * 0.5f, at.y + size.y * 0.72f);
    const float scale = std::min(size.x * 0.45f, size.y * 0.62f) / peak;
    const float yaw = glm::radians(-35.0f), pitch = glm::radians(25.0f);
    const auto project = [&](glm::vec3 p) { // turn about N (z), tilt toward the viewer; orthographic
        const float x = p.x * std::cos(yaw) - p.y * std::sin(yaw), y = p.x * std::sin(yaw) + p.y * std::cos(yaw);
        return ImVec2(centre.x + x * scale, centre.y - (p.z * std::cos(pitch) - y * std::sin(pitch)) * scale);
    };
    draw->AddLine(project({-peak, 0, 0}), project({peak, 0, 0}), kGrid);
    draw->AddLine(project({0, -peak, 0}), project({0, peak, 0}), kGrid);
    draw->AddLine(project({0, 0, 0}), project({0, 0, peak}), kGrid);
    const float i = glm::radians(c.lobe.incidenceDeg);
    draw->AddLine(project({0, 0, 0}), project(glm::vec3(-std::sin(i), 0.0f, std::cos(i)) * peak), kLightColour, 2.0f);
    const auto point = [&](int ring, int segment) {
        return project(c.lobe.phong3d[static_cast<std::size_t>(ring * kLobe3dSegments + segment % kLobe3dSegments)]);
    };
    if (c.lobe.phong3d.size() != static_cast<std::size_t>(kLobe3dRings * kLobe3dSegments)) return ImGui::EndGroup();
    const ImU32 wire = IM_COL32(255, 140, 60, 150);
    for (int ring = 0; ring < kLobe3dRings; ++ring)
        for (int segment = 0; segment < kLobe3dSegments; ++segment) {
            draw->AddLine(point(ring, segment), point(ring, segment + 1), wire);
            if (ring + 1 < kLobe3dRings) draw->AddLine(point(ring, segment), point(ring + 1, segment), wire);
        }
    ImGui::EndGroup();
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
    // The legend flows onto a second row where the panel is narrow: no entry is cut.
    flowText(ImColor(kPhongColour), "Phong");
    c.note("lobe.legend.phong");
    flowText(ImColor(kBlinnColour), "Blinn-Phong");
    c.note("lobe.legend.blinn");
    resample(c, *m);
    resampleMeasured(c, *m);
    if (!c.lobe.measuredSource.empty()) {
        const char* source = c.lobe.measuredSource.c_str();
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize("measured ").x + ImGui::CalcTextSize(source).x) ImGui::NewLine();
        ImGui::TextColored(ImColor(kMeasuredColour).Value, "measured %s", source);
        c.note("lobe.measured");
    }
    flowText(ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), "(?)");
    c.note("lobe.legend.help");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The luminance of the light %s sends toward each outgoing angle, for a unit white light;\n"
                          "ambient left out. Drag the light (yellow) in the polar plot to change its incidence.",
                          m->name.c_str());
    const float peak = peakOf(c.lobe);
    const float height = std::max(60.0f, ImGui::GetContentRegionAvail().y - 4.0f);
    const float width = ImGui::GetContentRegionAvail().x;
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float polarWidth = std::min(width * 0.4f, height * 2.0f);
    const float rest = std::max(120.0f, width - polarWidth - 2.0f * spacing);
    polarPlot(c, ImVec2(polarWidth, height), peak);
    ImGui::SameLine();
    // With a measurement, its image slices take the 3D view's place, and the room three images need.
    const bool slices = c.lobe.slice.size > 0;
    cartesianPlot(c, ImVec2(rest * (slices ? 0.35f : 0.5f), height), peak);
    ImGui::SameLine();
    if (slices) {
        slicePlots(c, ImVec2(rest * 0.65f - spacing, height));
    } else {
        lobe3dPlot(c, ImVec2(rest * 0.5f, height), peak);
    }
}

} // namespace phong
