// Inspector: every term of equation (7) at one pixel of the viewport, from the core's CPU
// reference at the surface the renderer saw there (its G-buffer's depth and normal, and the
// part), beside the 8-bit pixel actually drawn. Hover the viewport to read a pixel; click to pin
// it (the panel keeps showing it while the mouse is elsewhere).
#include "edit_widgets.h"
#include "panels.h"

#include "phong/core/inspection.h"

#include <cstdio>

namespace phong {
namespace {

const ImVec4 kWarning(1.0f, 0.7f, 0.3f, 1.0f);

void vectorRow(const char* name, glm::vec3 v, const char* format = "%.4f  %.4f  %.4f") {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text(format, v.x, v.y, v.z);
}

// The viewport pixel under the mouse, in framebuffer pixels from the bottom left; a click pins it.
bool pixelUnderMouse(EditorContext& c, int& x, int& y, int& width, int& height) {
    const ImGuiIO& io = ImGui::GetIO();
    const UiRect& r = c.viewportRect;
    const ImVec2 scale = io.DisplayFramebufferScale;
    width = std::max(1, static_cast<int>(r.w * scale.x));
    height = std::max(1, static_cast<int>(r.h * scale.y));
    // Where no panel wants the mouse, as the viewport's own input decides.
    if (!r.contains(io.MousePos) || io.WantCaptureMouse) return false;
    x = static_cast<int>((io.MousePos.x - r.x) * scale.x);
    y = height - 1 - static_cast<int>((io.MousePos.y - r.y) * scale.y);
    return true;
}

// The probe draws the scene's depth and normals for one pixel: only when the pixel or the scene
// changed, and the terms are worked out then.
void probeIfChanged(EditorContext& c, int x, int y, int width, int height) {
    InspectorState& s = c.inspector;
    if (s.probedRevision != c.document.revision() || s.probedX != x || s.probedY != y || s.probedWidth != width ||
        s.probedHeight != height) {
        s.surface = c.services->probeViewport(x, y, width, height);
        s.probedRevision = c.document.revision();
        s.probedX = x, s.probedY = y, s.probedWidth = width, s.probedHeight = height;
        if (s.surface.hit) {
            const Scene& scene = c.document.scene();
            const std::span<const MeshPart> parts = c.parts();
            s.partName.clear(); // (not = "?": GCC 12 warns wrongly, -Wrestrict, about that assignment)
            std::string materialId(kDefaultMaterialId);
            if (s.surface.part >= 0 && static_cast<std::size_t>(s.surface.part) < parts.size()) {
                const MeshPart& p = parts[static_cast<std::size_t>(s.surface.part)];
                s.partName = p.name;
                materialId = scene.materialIdForPart(p.name, p.material);
            }
            const std::shared_ptr<const EnvironmentLighting> environment = c.services->environmentLighting(scene);
            s.terms =
                inspectPoint(scene, materialId, s.surface.position, s.surface.normal, s.surface.texcoords,
                             &c.services->textureLibrary(), s.shadowRays.forScene(scene, c.meshes), environment.get(),
                             s.surface.vertexColour);
        }
    }
}

// A cross-hair where the pinned pixel is, over the viewport.
void drawPinMarker(const EditorContext& c, int x, int y, int height) {
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const UiRect& r = c.viewportRect;
    const ImVec2 at(r.x + (static_cast<float>(x) + 0.5f) / scale.x,
                    r.y + (static_cast<float>(height - 1 - y) + 0.5f) / scale.y);
    ImDrawList* overlay = ImGui::GetForegroundDrawList();
    const float arm = 7.0f * uiScale();
    for (const auto& [colour, thickness] :
         {std::pair{IM_COL32(0, 0, 0, 200), 3.0f}, {IM_COL32(255, 255, 255, 255), 1.0f}}) {
        overlay->AddLine(ImVec2(at.x - arm, at.y), ImVec2(at.x - 2, at.y), colour, thickness);
        overlay->AddLine(ImVec2(at.x + 2, at.y), ImVec2(at.x + arm, at.y), colour, thickness);
        overlay->AddLine(ImVec2(at.x, at.y - arm), ImVec2(at.x, at.y - 2), colour, thickness);
        overlay->AddLine(ImVec2(at.x, at.y + 2), ImVec2(at.x, at.y + arm), colour, thickness);
    }
}

// The surface at the pixel: P, N, V, the ambient and emission terms, the total, and each map's
// value there (the terms include them), from the CPU reference.
void surfaceTable(const PointInspection& r) {
    if (ImGui::BeginTable("surface", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
        vectorRow("P", r.position);
        vectorRow("N", r.normal);
        vectorRow("V", r.view);
        vectorRow("ambient", r.ambient);
        if (r.emission != glm::vec3(0.0f)) vectorRow("emission", r.emission);
        vectorRow("I_p total", r.total);
        if (r.vertexColour) vectorRow("vertex colour", *r.vertexColour); // multiplying Oa and Od (the terms include it)
        if (r.texcoords) {
            // The maps' values at this pixel (the terms above include them), from the CPU reference.
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted("uv");
            ImGui::TableNextColumn();
            ImGui::Text("%.4f %.4f", r.texcoords->first.x, r.texcoords->first.y);
            if (r.texcoords->second != r.texcoords->first) { // a second set of its own (glTF's TEXCOORD_1)
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted("uv 1");
                ImGui::TableNextColumn();
                ImGui::Text("%.4f %.4f", r.texcoords->second.x, r.texcoords->second.y);
            }
            for (const PointInspection::MapValue& v : r.maps) {
                const std::string_view key = mapSlotInfo(v.slot).key;
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::Text("%.*s", static_cast<int>(key.size()), key.data());
                ImGui::TableNextColumn();
                if (!v.readable) {
                    ImGui::TextColored(kWarning, "not readable: not applied");
                } else if (mapSlotInfo(v.slot).colour) {
                    ImGui::Text("%.3f %.3f %.3f", v.value.r, v.value.g, v.value.b);
                } else {
                    ImGui::Text("%.3f", v.value.r);
                }
            }
        }
        ImGui::EndTable();
    }
}

// Each light's terms at the point (the dot products, the specular power, Fatt, the spot's cone,
// the shadow ray, the diffuse and specular it adds), then the environment's row.
void lightsTable(EditorContext& c, const PointInspection& r, bool blinn) {
    if (ImGui::BeginTable("lights", 9,
                          ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
        ImGui::TableSetupColumn("light");
        ImGui::TableSetupColumn("L.N");
        ImGui::TableSetupColumn(blinn ? "N.H" : "R.V");
        ImGui::TableSetupColumn(blinn ? "(N.H)^n" : "(R.V)^n");
        ImGui::TableSetupColumn("Fatt");
        ImGui::TableSetupColumn("spot");
        ImGui::TableSetupColumn("visible");
        ImGui::TableSetupColumn("diffuse");
        ImGui::TableSetupColumn("specular");
        ImGui::TableHeadersRow();
        for (const LightInspection& l : r.lights) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(l.id.c_str());
            ImGui::TableNextColumn();
            if (l.terms.LdotN <= 0.0f) {
                ImGui::TextColored(kWarning, "%.4f", l.terms.LdotN);
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("The light is behind the surface: it adds nothing.");
            } else {
                ImGui::Text("%.4f", l.terms.LdotN);
            }
            ImGui::TableNextColumn();
            ImGui::Text("%.4f", blinn ? l.terms.NdotH : l.terms.RdotV);
            ImGui::TableNextColumn();
            ImGui::Text("%.4g", l.terms.specularPower);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", l.terms.fatt);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("The light's attenuation at the point (1 for a directional light).");
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", l.terms.spot);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("The spot's cone at the point (1 for point and directional lights).");
            ImGui::TableNextColumn();
            ImGui::Text("%.0f", l.terms.visibility);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip(
                    "1: nothing of the model between the point and the light (a ray cast); 0: in its shadow.\n"
                    "The shadow map softens the edge over a few texels.");
            ImGui::TableNextColumn();
            ImGui::Text("%.3f %.3f %.3f", l.terms.diffuse.r, l.terms.diffuse.g, l.terms.diffuse.b);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f %.3f %.3f", l.terms.specular.r, l.terms.specular.g, l.terms.specular.b);
        }
        if (r.environment) { // the environment's row: its terms as drawn, the per-light columns empty
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted("environment");
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("Light from every direction of the environment, as the prefiltered chain gives it\n"
                                  "(docs/file-formats.md, The environment). It casts no shadow.");
            c.note("inspector.environment");
            for (int column = 0; column < 6; ++column) ImGui::TableNextColumn();
            ImGui::TableNextColumn();
            const EnvironmentShare& e = *r.environment;
            ImGui::Text("%.3f %.3f %.3f", e.diffuse.r, e.diffuse.g, e.diffuse.b);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f %.3f %.3f", e.specular.r, e.specular.g, e.specular.b);
        }
        ImGui::EndTable();
    }
}

// The reference's 8-bit value beside the pixel drawn (null: not drawn at full size yet), and
// whether they agree within 1/255.
void referenceAgainstDrawn(EditorContext& c, const PointInspection& r, const std::uint8_t* drawn) {
    const Scene& scene = c.document.scene();
    const std::array<int, 3> expected = toEightBit(r.shown);
    ImGui::Text("reference %d %d %d (%s %s)", expected[0], expected[1], expected[2], toString(scene.view).data(),
                toString(scene.output).data());
    c.note("inspector.reference");
    if (!drawn) {
        ImGui::TextDisabled("drawn: not available until the viewport is drawn at full size");
        return;
    }
    ImGui::SameLine();
    ImGui::Text("   drawn %d %d %d", drawn[0], drawn[1], drawn[2]);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "The viewport's plain frame at this pixel: one sample at its centre, where the reference is\n"
            "taken. The image shown at rest averages 16 samples over the pixel, so at an edge it differs.");
    if (c.viewport.soloLight >= 0) {
        ImGui::TextDisabled("A light is solo: the drawn pixel shows it alone, the reference all of them.");
    } else if (agreesWithin1(expected, drawn)) {
        ImGui::TextDisabled("The reference and the drawn pixel agree within 1/255.");
        c.note("inspector.agrees");
    } else {
        ImGui::TextColored(kWarning,
                           scene.shading == ShadingModel::Gouraud
                               ? "They differ: Gouraud interpolates the vertices' colours, the reference is per point."
                               : "The reference and the drawn pixel differ by more than 1/255.");
        c.note("inspector.differs");
    }
}

} // namespace

void drawInspectorPanel(EditorContext& c) {
    InspectorState& s = c.inspector;
    int x = 0, y = 0, width = 0, height = 0;
    const bool hovering = pixelUnderMouse(c, x, y, width, height);
    if (hovering && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        s.pinned = true;
        s.x = x, s.y = y, s.width = width, s.height = height;
    }
    if (!hovering && !s.pinned) {
        ImGui::TextDisabled("Hover the viewport to read a pixel; click to pin it.");
        return;
    }
    // A pinned pixel stays in the panel while the pointer moves over the viewport: the hovered
    // one is read beside it (its drawn value), and a click pins that one instead.
    const int hoverX = x, hoverY = y, hoverWidth = width, hoverHeight = height;
    const bool showingPinned = s.pinned;
    if (showingPinned) x = s.x, y = s.y, width = s.width, height = s.height;
    probeIfChanged(c, x, y, width, height);
    if (showingPinned) drawPinMarker(c, x, y, height);
    ImGui::Text("%s pixel %d, %d", showingPinned ? "Pinned" : "Hovered", x, height - 1 - y);
    c.note("inspector.pixel");
    if (showingPinned) {
        ImGui::SameLine();
        if (ImGui::SmallButton("Unpin")) s.pinned = false;
        if (hovering) {
            std::uint8_t under[3] = {0, 0, 0};
            ImGui::SameLine();
            if (c.services->drawnViewportPixel(hoverX, hoverY, hoverWidth, hoverHeight, under))
                ImGui::TextDisabled("  hovered %d, %d: drawn %d %d %d (click to pin it)", hoverX,
                                    hoverHeight - 1 - hoverY, under[0], under[1], under[2]);
            c.note("inspector.hovered");
        }
    }
    std::uint8_t drawn[3] = {0, 0, 0};
    const bool haveDrawn = c.services->drawnViewportPixel(x, y, width, height, drawn);
    if (!s.surface.hit) {
        ImGui::TextDisabled("Background: no surface here.");
        return;
    }
    const Scene& scene = c.document.scene();
    const PointInspection& r = s.terms;
    const Material* shown = c.document.scene().findMaterial(r.materialId);
    PathBuffer label;
    ImGui::Text("part %s, material %s", s.partName.empty() ? "?" : s.partName.c_str(),
                shown ? label.materialLabel(r.materialId, *shown) : r.materialId.c_str());
    surfaceTable(r);
    const bool blinn = scene.shading == ShadingModel::BlinnPhong;
    lightsTable(c, r, blinn);
    referenceAgainstDrawn(c, r, haveDrawn ? drawn : nullptr);
}

} // namespace phong
