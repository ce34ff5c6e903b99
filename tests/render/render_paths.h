#pragma once
// For renderer tests that hold each way the renderer draws a frame to one reference: the
// deferred path (single-sampled), forward into 4x MSAA, and forward on request
// (DrawOptions::forward); and the camera ray through a pixel, to find what the reference sees there.
#include "gl_test.h"
#include "image.h"
#include "offscreen_target.h"
#include "phong_renderer.h"

#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <cmath>
#include <glm/trigonometric.hpp>
#include <memory>
#include <string>

namespace phong::test {

struct RenderPath {
    int samples;
    bool forward;
};

inline auto allRenderPaths() { return ::testing::Values(RenderPath{0, false}, RenderPath{4, false}, RenderPath{0, true}); }
inline std::string renderPathName(const ::testing::TestParamInfo<RenderPath>& p) {
    return p.param.forward ? "Forward" : p.param.samples ? "ForwardMsaa" : "Deferred";
}

// A size x size target on the test's path with `mesh` (already in world space) uploaded.
class RenderPathTest : public GlTest, public ::testing::WithParamInterface<RenderPath> {
protected:
    RenderPathTest(MeshData model, int size) : mesh(std::move(model)), size_(size) {}
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        renderer = std::make_unique<PhongRenderer>();
        target = std::make_unique<OffscreenTarget>(size_, size_, GetParam().samples);
        renderer->setMesh(mesh, glm::mat4(1.0f));
    }
    Image render(const Scene& scene) {
        DrawOptions options;
        options.forward = GetParam().forward;
        renderer->draw(scene, target->renderTarget(), options);
        Image image;
        target->read(image);
        return image;
    }
    MeshData mesh;
    std::unique_ptr<PhongRenderer> renderer;
    std::unique_ptr<OffscreenTarget> target;

private:
    int size_;
};

// The world-space unit ray from scene.camera's eye through the centre of pixel (px, py) of a
// size x size image (row 0 at the top).
inline glm::vec3 cameraRayThrough(const Scene& scene, int px, int py, int size) {
    const glm::mat4 inverseView = glm::inverse(scene.camera.view());
    const float tanHalf = std::tan(glm::radians(scene.camera.fovYDeg) * 0.5f);
    const float x = ((static_cast<float>(px) + 0.5f) / static_cast<float>(size)) * 2.0f - 1.0f;
    const float y = 1.0f - ((static_cast<float>(py) + 0.5f) / static_cast<float>(size)) * 2.0f;
    return glm::normalize(glm::vec3(inverseView * glm::vec4(x * tanHalf, y * tanHalf, -1.0f, 0.0f)));
}

} // namespace phong::test
