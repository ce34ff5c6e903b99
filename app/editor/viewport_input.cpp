#include "viewport_input.h"

#include "panels.h"

#include "phong/core/field_schema.h"
#include "phong/core/framing.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>

namespace phong {
namespace {

constexpr float kPickRadiusPixels = 14.0f;
constexpr float kClickSlopPixels = 3.0f; // a press that moves less is a click
constexpr float kSplitGrabPixels = 5.0f; // how near the A/B split line a press takes it

bool nearSplit(const EditorContext& c, ImVec2 mouse) {
    if (!c.compare.holding || c.compare.difference) return false;
    const UiRect& r = c.viewportRect;
    return std::abs(mouse.x - (r.x + c.compare.split * r.w)) <= kSplitGrabPixels * std::max(1.0f, uiScale());
}

// Everything below is in the viewport's rectangle, where the scene is drawn.
float aspectOf(const UiRect& r) { return r.w / std::max(r.h, 1.0f); }

// The world-space point under the mouse at eye-space depth `depth` (negative in front).
glm::vec3 unproject(const Camera& camera, const UiRect& r, ImVec2 mouse, float depth) {
    const float x = (mouse.x - r.x) / r.w * 2.0f - 1.0f, y = 1.0f - (mouse.y - r.y) / r.h * 2.0f;
    const float tanHalf = std::tan(glm::radians(camera.fovYDeg) * 0.5f);
    const glm::vec4 eyePoint{x * tanHalf * aspectOf(r) * -depth, y * tanHalf * -depth, depth, 1.0f};
    return glm::vec3(glm::inverse(camera.view()) * eyePoint);
}

// The light handle under the mouse: a light's marker, or a spot's aim handle (scene.h).
struct LightPick {
    int light = -1; // -1: none
    bool aim = false;
};

// The handle under the mouse: within the disc it is drawn as (a near light's is large), and never
// less than kPickRadiusPixels (a far one's is a dot). Where handles overlap, the `preferred`
// light's (the selected one) win when under the mouse; then the nearest on screen.
LightPick pickLightHandle(const Scene& scene, const UiRect& r, ImVec2 mouse, int preferred = -1) {
    const glm::mat4 viewProjection = scene.camera.projection(aspectOf(r)) * scene.camera.view();
    const float tanHalf = std::tan(glm::radians(scene.camera.fovYDeg) * 0.5f);
    LightPick best;
    float bestDistance = std::numeric_limits<float>::max();
    bool bestPreferred = false;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!hasViewportMarker(light)) continue;
        for (const bool aim : {false, true}) {
            if (aim && light.kind != LightKind::Spot) break;
            const glm::vec3 at = aim ? spotAimPosition(light, scene.camera) : lightMarkerPosition(light, scene.camera);
            const glm::vec4 clip = viewProjection * glm::vec4(at, 1.0f);
            if (clip.w <= 0.0f) continue;
            const float sx = r.x + (clip.x / clip.w * 0.5f + 0.5f) * r.w;
            const float sy = r.y + (0.5f - clip.y / clip.w * 0.5f) * r.h;
            const float d = std::hypot(sx - mouse.x, sy - mouse.y);
            // clip.w is the eye-space depth: the disc's radius in pixels follows from the projection.
            const float disc = kLightMarkerEmphasisedRadius / (clip.w * tanHalf) * 0.5f * r.h;
            if (d >= std::max(disc, kPickRadiusPixels * std::max(1.0f, uiScale()))) continue;
            const bool isPreferred = static_cast<int>(i) == preferred;
            if ((isPreferred && !bestPreferred) || (isPreferred == bestPreferred && d < bestDistance)) {
                best = {static_cast<int>(i), aim};
                bestDistance = d;
                bestPreferred = isPreferred;
            }
        }
    }
    return best;
}

void setCamera(EditorContext& c, const Camera& camera) {
    c.execute(std::make_unique<SetPropertyCommand>("camera", toJson(camera)), EditMode::Continue);
}

void dropMaterialOnModel(EditorContext& c); // below, with the picking it shares

} // namespace

Camera ViewportInput::framed(const Scene& scene, const MeshData& mesh, float aspect) {
    return framingCamera(scene, mesh, viewDirection(CameraView::ThreeQuarter), aspect);
}

void ViewportInput::update(EditorContext& c) {
    const ImGuiIO& io = ImGui::GetIO();
    dropMaterialOnModel(c);
    if (drag_ != Drag::None) {
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) drag(c, io.MouseDelta);
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
            !ImGui::IsMouseDown(ImGuiMouseButton_Middle))
            end(c);
        return;
    }
    const bool overViewport = !io.WantCaptureMouse && c.viewportRect.contains(io.MousePos);
    c.viewport.hoveredLight =
        overViewport && c.viewport.lightMarkers ? pickLightHandle(c.document.scene(), c.viewportRect, io.MousePos, c.selectedLight).light : -1;
    if (!overViewport) return;
    if (nearSplit(c, io.MousePos)) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    for (int button : {ImGuiMouseButton_Left, ImGuiMouseButton_Right, ImGuiMouseButton_Middle})
        if (ImGui::IsMouseClicked(button)) begin(c, button);
    if (io.MouseWheel != 0.0f) wheel(c, io.MouseWheel); // the zoom step stays open until a click
}

void ViewportInput::begin(EditorContext& c, int button) {
    const ImGuiIO& io = ImGui::GetIO();
    if (wheelOpen_) {
        c.document.endEdit();
        wheelOpen_ = false;
    }
    pressedAt_ = io.MousePos;
    moved_ = false;
    if (button != ImGuiMouseButton_Left) {
        drag_ = Drag::Pan;
        return;
    }
    if (nearSplit(c, io.MousePos)) {
        drag_ = Drag::Split;
        return;
    }
    if (io.KeyShift) {
        drag_ = Drag::MoveModel;
        return;
    }
    if (io.KeyCtrl) {
        drag_ = Drag::RotateModel;
        return;
    }
    const Scene& scene = c.document.scene();
    const LightPick picked = c.viewport.lightMarkers ? pickLightHandle(scene, c.viewportRect, io.MousePos, c.selectedLight) : LightPick{};
    if (picked.light >= 0) {
        const Light& light = scene.lights[static_cast<std::size_t>(picked.light)];
        c.selectedLight = picked.light;
        c.workspace.reveal(PanelId::Lighting); // where its fields are
        lightId_ = light.id;
        const glm::vec3 handle = picked.aim ? spotAimPosition(light, scene.camera) : lightMarkerPosition(light, scene.camera);
        lightDepth_ = (scene.camera.view() * glm::vec4(handle, 1.0f)).z;
        lightOffset_ = ImVec2(0.0f, 0.0f);
        drag_ = picked.aim ? Drag::AimSpot : Drag::MoveLight;
        return;
    }
    // Alt+drag away from a light turns the environment about +Y, as Blender's and Marmoset's
    // viewports turn their HDRI: the reflections slide over the model while the camera stays.
    drag_ = io.KeyAlt && scene.environment.on() ? Drag::TurnEnvironment : Drag::Orbit;
}

void ViewportInput::drag(EditorContext& c, ImVec2 delta) {
    const ImGuiIO& io = ImGui::GetIO();
    // A click is a press that barely moves: it picks instead of orbiting.
    if (drag_ == Drag::Orbit && !moved_ &&
        std::hypot(io.MousePos.x - pressedAt_.x, io.MousePos.y - pressedAt_.y) < kClickSlopPixels)
        return;
    moved_ = true;
    const Scene& scene = c.document.scene();
    const Camera& cam = scene.camera;
    const glm::vec3 offset = cam.eye - cam.target;
    const float distance = glm::length(offset);
    const glm::vec3 forward = -offset / distance;
    const glm::vec3 right = glm::normalize(glm::cross(forward, cam.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float pixelsToWorld = 2.0f * distance * std::tan(glm::radians(cam.fovYDeg) * 0.5f) / c.viewportRect.h;

    switch (drag_) {
    case Drag::Orbit: {
        const float yaw = -delta.x * 0.008f, pitch = -delta.y * 0.008f;
        const glm::vec3 worldUp = glm::normalize(cam.up);
        // Yaw about the up axis, pitch about the right axis, stopping short of the poles.
        glm::vec3 o = offset * std::cos(yaw) + glm::cross(worldUp, offset) * std::sin(yaw) +
                      worldUp * glm::dot(worldUp, offset) * (1.0f - std::cos(yaw));
        const glm::vec3 r = glm::normalize(glm::cross(-o, worldUp));
        const glm::vec3 pitched = o * std::cos(pitch) + glm::cross(r, o) * std::sin(pitch);
        if (std::abs(glm::dot(glm::normalize(pitched), worldUp)) < 0.995f) o = pitched;
        Camera next = cam;
        next.eye = cam.target + o;
        setCamera(c, next);
        break;
    }
    case Drag::Pan: {
        const glm::vec3 shift = (-right * delta.x + up * delta.y) * pixelsToWorld;
        Camera next = cam;
        next.eye += shift;
        next.target += shift;
        setCamera(c, next);
        break;
    }
    case Drag::MoveModel: {
        const glm::vec3 t = scene.transform.translate + (right * delta.x - up * delta.y) * pixelsToWorld;
        c.execute(std::make_unique<SetPropertyCommand>("transform.translate", toJson(t)), EditMode::Continue);
        break;
    }
    case Drag::RotateModel: {
        glm::vec3 r = scene.transform.rotateDeg + glm::vec3(delta.y, delta.x, 0.0f) * 0.5f;
        r = glm::mod(r + 180.0f, 360.0f) - 180.0f;
        c.execute(std::make_unique<SetPropertyCommand>("transform.rotate_deg", toJson(r)), EditMode::Continue);
        break;
    }
    case Drag::MoveLight:
    case Drag::AimSpot: {
        // A point or spot light moves with the mouse; a directional one turns toward it (its marker
        // is its arrow's head); a spot's aim handle turns the spot toward it. With Alt, a point or
        // spot light moves along the view instead, nearer as the mouse goes down, farther as it
        // goes up, staying where it is on screen: the depth a screen-plane drag cannot reach.
        const Light* light = scene.findLight(lightId_);
        if (!light) break;
        if (io.KeyAlt && drag_ == Drag::MoveLight && light->kind != LightKind::Directional) {
            const float nearest = -cam.near * 2.0f;
            lightDepth_ = std::min(lightDepth_ + delta.y * pixelsToWorld, nearest);
            lightOffset_.x -= delta.x;
            lightOffset_.y -= delta.y;
        }
        const glm::vec3 p =
            unproject(cam, c.viewportRect, ImVec2(io.MousePos.x + lightOffset_.x, io.MousePos.y + lightOffset_.y), lightDepth_);
        const LightMarkerEdit e = drag_ == Drag::AimSpot ? spotAimDraggedTo(*light, cam, p) : lightMarkerDraggedTo(*light, cam, p);
        c.execute(std::make_unique<SetPropertyCommand>("lights." + lightId_ + "." + std::string(e.field), toJson(e.value)),
                  EditMode::Continue);
        break;
    }
    case Drag::TurnEnvironment: { // half a degree a pixel, one undo step a drag
        const FieldSpec& range = fieldSpec(environmentFields(), "rotation_deg");
        float turned = std::fmod(scene.environment.rotationDeg + delta.x * 0.5f + 180.0f, 360.0f);
        turned = std::clamp((turned < 0.0f ? turned + 360.0f : turned) - 180.0f, range.min, range.max);
        c.execute(std::make_unique<SetPropertyCommand>("environment.rotation_deg", turned), EditMode::Continue);
        break;
    }
    case Drag::Split: // a view setting: no command, no undo step
        c.compare.split = std::clamp((io.MousePos.x - c.viewportRect.x) / c.viewportRect.w, 0.0f, 1.0f);
        break;
    case Drag::None: break;
    }
}

void ViewportInput::end(EditorContext& c) {
    c.document.endEdit();
    if (drag_ == Drag::Orbit && !moved_) pick(c);
    drag_ = Drag::None;
}

namespace {

// The part drawn at `at` (UI pixels), or nullptr.
const MeshPart* partAt(EditorContext& c, ImVec2 at) {
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 scale = io.DisplayFramebufferScale;
    const UiRect& r = c.viewportRect;
    const int width = static_cast<int>(r.w * scale.x), height = static_cast<int>(r.h * scale.y);
    // Framebuffer pixels of the viewport, origin bottom left.
    const int x = static_cast<int>((at.x - r.x) * scale.x);
    const int y = height - 1 - static_cast<int>((at.y - r.y) * scale.y);
    const int part = c.services->pickPart(x, y, width, height);
    const std::span<const MeshPart> parts = c.parts();
    return part >= 0 && static_cast<std::size_t>(part) < parts.size() ? &parts[static_cast<std::size_t>(part)] : nullptr;
}

} // namespace

void ViewportInput::pick(EditorContext& c) {
    // Nothing under the cursor keeps the selection: a click beside the model is an orbit that did not move.
    if (const MeshPart* part = partAt(c, pressedAt_)) c.selectPart(part->name);
}

namespace {

// A material dragged from the list and let go over the model: the part under the cursor gets it,
// as dropping it on the part's row does (one undo step).
void dropMaterialOnModel(EditorContext& c) {
    const ImGuiPayload* payload = ImGui::GetDragDropPayload();
    const ImGuiIO& io = ImGui::GetIO();
    if (!payload || !payload->IsDataType(kMaterialPayload) || !ImGui::IsMouseReleased(ImGuiMouseButton_Left)) return;
    if (!c.viewportRect.contains(io.MousePos) || ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow)) return;
    const std::string id(static_cast<const char*>(payload->Data), static_cast<std::size_t>(payload->DataSize));
    if (const MeshPart* part = partAt(c, io.MousePos)) {
        if (c.execute(std::make_unique<SetPropertyCommand>(assignPath(part->name), id))) {
            c.selectedMaterial = id;
            c.selectedPart = part->name;
        }
    }
}

} // namespace

void ViewportInput::wheel(EditorContext& c, float amount) {
    const ImGuiIO& io = ImGui::GetIO();
    const Scene& scene = c.document.scene();
    if (io.KeyCtrl) {
        const FieldSpec& range = fieldSpec(transformFields(), "scale");
        const float s = std::clamp(scene.transform.scale * std::pow(1.1f, amount), range.min, range.max);
        c.execute(std::make_unique<SetPropertyCommand>("transform.scale", s), EditMode::Continue);
    } else {
        Camera next = scene.camera;
        const glm::vec3 offset = (next.eye - next.target) * std::pow(0.88f, amount);
        if (glm::length(offset) > next.near * 2.0f) next.eye = next.target + offset;
        setCamera(c, next);
    }
    wheelOpen_ = true;
}

} // namespace phong
