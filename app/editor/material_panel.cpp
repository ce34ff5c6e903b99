// Material: the surface colours Oa, Od, Os and the coefficients ka, kd, ks, n of equation (7).
#include "edit_widgets.h"
#include "panels.h"

namespace phong {

void placePanel(float x, float y, float width, float height) {
    const float scale = uiScale();
    ImGui::SetNextWindowPos(ImVec2(x * scale, y * scale), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(width * scale, height * scale), ImGuiCond_FirstUseEver);
}

void sectionHeading(const char* text) {
    ImGui::Spacing();
    ImGui::TextDisabled("%s", text);
    ImGui::Separator();
}

void drawMaterialPanel(EditorContext& c) {
    placePanel(10, 30, 330, 290);
    if (!ImGui::Begin("Material")) return ImGui::End();
    const Material& m = c.document.scene().material;
    ImGui::TextDisabled("%s", m.name.c_str());
    sectionHeading("Colours (linear RGB)");
    editColour(c, "Oa ambient", "material.Oa", m.Oa);
    editColour(c, "Od diffuse", "material.Od", m.Od);
    editColour(c, "Os specular", "material.Os", m.Os);
    sectionHeading("Coefficients");
    editSlider(c, "ka", "material.ka", m.ka, 0.0f, 1.0f);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ambient coefficient. Ctrl+click to type a value.");
    editSlider(c, "kd", "material.kd", m.kd, 0.0f, 1.0f);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Diffuse coefficient. Ctrl+click to type a value.");
    editSlider(c, "ks", "material.ks", m.ks, 0.0f, 1.0f);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Specular coefficient. Ctrl+click to type a value.");
    editSlider(c, "n shininess", "material.n", m.n, kShininessMin, kShininessMax, "%.1f",
               ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Shininess n in (R.V)^n, %.0f to %.0f. Ctrl+click to type.",
                                                  kShininessMin, kShininessMax);
    ImGui::End();
}

} // namespace phong
