// Fit: "make my material look like this". Choose a reference image of the model under the current
// lights and camera (and, optionally, a mask); Fit finds the selected material's Oa, Od, Os, ka,
// kd, ks and n whose render matches it best (phong/core/material_fit.h) in the background, with a
// progress bar and Cancel, and applies the result as one undoable edit. The reference and the
// fitted render's difference map are shown, with the fit's error.
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

#include <algorithm>

namespace phong {
namespace {

void pathField(EditorContext& c, const char* label, std::string& path, BrowseFor purpose, const char* note) {
    ImGui::PushID(label);
    ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 160.0f * uiScale()));
    ImGui::InputText("##path", &path);
    c.note(note);
    ImGui::SameLine();
    if (ImGui::Button("Browse...")) openFileBrowser(c, purpose, path);
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
    ImGui::PopID();
}

// An image scaled to `height`, keeping its aspect, with a caption under it.
void picture(ImTextureID texture, int width, int height, float shownHeight, const char* caption) {
    ImGui::BeginGroup();
    const float w = shownHeight * static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    ImGui::Image(texture, ImVec2(w, shownHeight));
    ImGui::TextDisabled("%s", caption);
    ImGui::EndGroup();
}

} // namespace

void pollFit(EditorContext& c) {
    FitPanelState& s = c.fit;
    const EditorServices::FitStatus& status = c.services->fitStatus();
    s.running = status.running;
    // A fit that finished since the last frame: its material is applied, once, as one step.
    if (status.finished != s.appliedFit) {
        s.appliedFit = status.finished;
        if (!status.result.cancelled && c.document.scene().findMaterial(status.materialId)) {
            std::vector<std::unique_ptr<Command>> fit;
            fit.push_back(std::make_unique<SetPropertyCommand>(materialPath(status.materialId), toJson(status.result.material)));
            c.execute(std::make_unique<CompositeCommand>(
                "Fit material " + status.materialId + " to " + std::filesystem::path(s.referencePath).filename().string(),
                std::move(fit)));
            c.post(Message::Level::Info, "Fitted " + status.materialId + " to the reference");
            if (!status.warning.empty()) c.post(Message::Level::Warning, "The fit may be wrong: " + status.warning);
        }
    }
}

void drawFitPanel(EditorContext& c) {
    FitPanelState& s = c.fit;
    const EditorServices::FitStatus& status = c.services->fitStatus();

    pathField(c, "reference", s.referencePath, BrowseFor::FitReference, "fit.reference");
    pathField(c, "mask (optional)", s.maskPath, BrowseFor::FitMask, "fit.mask");
    if (status.running) {
        ImGui::ProgressBar(status.progress, ImVec2(std::max(100.0f, ImGui::GetContentRegionAvail().x - 90.0f * uiScale()), 0));
        c.note("fit.progress");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) c.services->cancelFit();
        c.note("fit.cancel");
    } else {
        const bool ready = !s.referencePath.empty() && c.document.scene().findMaterial(c.selectedMaterial);
        if (!ready) ImGui::BeginDisabled();
        if (ImGui::Button("Fit")) {
            s.problem = c.services->startFit({s.referencePath, s.maskPath, c.selectedMaterial});
            if (!s.problem.empty()) c.post(Message::Level::Error, s.problem);
        }
        c.note("fit.start");
        if (!ready) ImGui::EndDisabled();
        ImGui::SameLine();
        const Material* fitted = c.document.scene().findMaterial(c.selectedMaterial);
        PathBuffer label;
        ImGui::TextDisabled("material %s, %s shading, %s output",
                            fitted ? label.materialLabel(c.selectedMaterial, *fitted) : c.selectedMaterial.c_str(),
                            toString(c.document.scene().shading).data(), toString(c.document.scene().output).data());
    }
    if (!s.problem.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", s.problem.c_str());
    if (status.finished > 0 && !status.running) {
        const FitResult& r = status.result;
        ImGui::Text("RMSE %.2f/255, worst 1 %% %.2f/255; n %.1f; %d values of n over %zu pixels in %.0f ms%s", r.rmse, r.p99Error,
                    r.material.n, r.iterations, status.pixels, status.ms, r.cancelled ? " (cancelled: not applied)" : "");
        c.note("fit.result");
        if (!status.warning.empty()) {
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Not to be trusted: %s", status.warning.c_str());
            ImGui::PopTextWrapPos();
            c.note("fit.warning");
        }
        if (!r.cancelled) {
            if (ImGui::SmallButton("Save as preset")) saveToLibrary(c, r.material.name + " fitted");
            c.note("fit.save");
            ImGui::SameLine();
            ImGui::TextDisabled("as \"%s fitted\" in My presets", r.material.name.c_str());
        }
    }
    if (status.reference) {
        const float h = std::max(48.0f, ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing() - 4.0f);
        picture(status.reference, status.width, status.height, h, "reference");
        if (status.difference && !status.running) {
            ImGui::SameLine();
            picture(status.difference, status.width, status.height, h, "difference (white: 8/255)");
        }
    }
}

} // namespace phong
