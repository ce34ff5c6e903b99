#pragma once
// Cameras that frame the model: for --render, the editor's "Frame model" (F) and opening a
// model. The default is a three-quarter view from above, azimuth 30 and elevation 25 degrees, so
// a model lying in a plane (a floor in XZ, a quad in XY) is never seen exactly edge-on.
#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <array>
#include <optional>
#include <string_view>

namespace phong {

enum class CameraView { Front, ThreeQuarter, Top };

struct CameraViewInfo {
    CameraView view;
    std::string_view name; // on the command line: --camera NAME
    float azimuthDeg;      // about +Y, from +Z towards +X
    float elevationDeg;    // above the XZ plane
};

inline constexpr std::array<CameraViewInfo, 3> kCameraViews{{
    {CameraView::Front, "front", 0.0f, 0.0f},
    {CameraView::ThreeQuarter, "three-quarter", 30.0f, 25.0f},
    {CameraView::Top, "top", 0.0f, 90.0f},
}};

std::optional<CameraView> cameraViewFromString(std::string_view name);
// The unit direction from the model's centre towards the eye.
glm::vec3 viewDirection(CameraView view);

// The model's bounding sphere in the scene (after normalization and the model transform).
struct BoundingSphere {
    glm::vec3 centre;
    float radius;
};
BoundingSphere modelSphere(const Scene& scene, const MeshData& mesh);

// The scene's camera (its field of view, its up where it can) moved to look at the model's
// centre from `direction`, near enough that the bounding sphere just fits the view of this
// aspect (width / height) in both directions.
Camera framingCamera(const Scene& scene, const MeshData& mesh, glm::vec3 direction, float aspect);
// The same for a bounding sphere in the scene, from `camera`'s field of view and up.
Camera framingCamera(const Camera& camera, BoundingSphere sphere, glm::vec3 direction, float aspect);

// The direction from the model's centre that shows it best. A glTF model: the three-quarter view
// from +Z, the side glTF says faces the viewer. An OBJ: the three-quarter view, turned about +Y
// in steps of 45 degrees to the side with the largest net facing area (the sum of each
// triangle's area times its normal's cosine to the view: toward the eye minus away from it) when
// that beats the three-quarter view's by over 15 % of the area facing that side. A closed model
// faces as much away as toward from every side (net 0) and keeps the three-quarter view, however
// elongated (the cow is not seen from its back); the Cornell box, open at its front, is seen from
// the front and not from its closed back.
glm::vec3 showingDirection(const Scene& scene, const MeshData& mesh);

// Moves the lights with the view: each keeps its place relative to the camera, the distances
// scaled by the ratio of the eye-to-target distances, so lights in view stay in view.
void moveLightsWithView(std::vector<Light>& lights, const Camera& from, const Camera& to);

// What opening a model, File > New and --render do to a scene for its model: the camera frames
// the model from showingDirection() at `aspect`, and the lights move with the view, unless they
// came with the model (a glTF file's, placed by it: LightsFollow::No). One function, so a still
// made headless and the window show the same scene.
enum class LightsFollow { Yes, No };
void frameScene(Scene& scene, const MeshData& mesh, float aspect, LightsFollow lights = LightsFollow::Yes);

} // namespace phong
