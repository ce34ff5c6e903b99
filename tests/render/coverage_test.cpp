// The rectangle the deferred path copies depth and lights in (RenderFrame::coverageOf): it holds
// every pixel the model can cover, in any view, jittered or not; it is the whole target where the
// model reaches behind the eye; and a deferred frame of a model off to one side, partly outside
// the target, lights exactly the pixels the forward path's frame covers; and it is made from the
// uploaded vertices, whatever bounds the mesh says it has.
#include "gl_test.h"
#include "image.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "render_frame.h"

#include "phong/core/mesh.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace phong;

namespace {

constexpr int kWidth = 200, kHeight = 150;

bool inside(const PixelRect& r, int x, int y) { return x >= r.x && y >= r.y && x < r.x + r.width && y < r.y + r.height; }

} // namespace

TEST(Coverage, TheRectangleHoldsTheImageOfEveryVertexInManyViews) {
    const MeshData torus = makePrimitive(Primitive::Torus);
    const RenderTarget target{0, 0, 0, kWidth, kHeight, 0};
    int views = 0, smaller = 0;
    for (float azimuth = 0.0f; azimuth < 360.0f; azimuth += 37.0f) {
        for (const float distance : {1.6f, 2.5f, 6.0f}) {
            for (const glm::vec3 aim : {glm::vec3(0.0f), glm::vec3(0.9f, -0.4f, 0.0f)}) {
                Scene scene;
                const float a = glm::radians(azimuth);
                scene.camera.eye = distance * glm::normalize(glm::vec3(std::sin(a), 0.5f, std::cos(a)));
                scene.camera.target = aim;
                scene.transform.rotateDeg = {azimuth * 0.5f, 20.0f, 0.0f};
                for (const glm::vec2 jitter : {glm::vec2(0.0f), glm::vec2(0.375f, -0.125f)}) {
                    RenderFrame f = RenderFrame::of(scene, target, glm::mat4(1.0f));
                    f.jitter(jitter);
                    const PixelRect r = f.coverageOf(torus.bounds);
                    ASSERT_TRUE(r.x >= 0 && r.y >= 0 && r.x + r.width <= kWidth && r.y + r.height <= kHeight);
                    for (const Vertex& v : torus.vertices) {
                        const glm::vec4 clip = f.projection * f.modelView * glm::vec4(v.position, 1.0f);
                        if (clip.w <= 0.0f) continue;
                        const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(kWidth, kHeight);
                        const int x = static_cast<int>(std::floor(pixel.x)), y = static_cast<int>(std::floor(pixel.y));
                        if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue; // outside the target: not drawn
                        ASSERT_TRUE(inside(r, x, y)) << "azimuth " << azimuth << ", distance " << distance << ": a vertex at ("
                                                     << x << ", " << y << ") outside " << r.x << "," << r.y << " " << r.width
                                                     << "x" << r.height;
                    }
                    ++views;
                    if (r.width * r.height < kWidth * kHeight / 2) ++smaller;
                }
            }
        }
    }
    // From far away the rectangle is a small part of the target: the saving is real.
    EXPECT_GT(smaller, views / 4);
}

TEST(Coverage, AModelReachingBehindTheEyeCoversTheWholeTarget) {
    Scene scene;
    scene.camera.eye = {0.0f, 0.0f, 0.3f}; // inside the torus's box, in its hole
    const RenderTarget target{0, 0, 0, kWidth, kHeight, 0};
    const PixelRect r = RenderFrame::of(scene, target, glm::mat4(1.0f)).coverageOf(makePrimitive(Primitive::Torus).bounds);
    EXPECT_EQ(r.x, 0);
    EXPECT_EQ(r.y, 0);
    EXPECT_EQ(r.width, kWidth);
    EXPECT_EQ(r.height, kHeight);
}

class CoverageDrawn : public phong::test::GlTest {};

TEST_F(CoverageDrawn, TheDeferredFrameLightsExactlyThePixelsTheForwardFrameCovers) {
    const MeshData torus = makePrimitive(Primitive::Torus);
    PhongRenderer renderer;
    renderer.setMesh(torus, glm::mat4(1.0f));
    const OffscreenTarget target(kWidth, kHeight, 0);
    Scene scene;
    scene.background = {1.0f, 0.0f, 1.0f}; // magenta: no lit pixel of the white torus is
    scene.lights.push_back(Light("key", {2.0f, 2.0f, 3.0f}, {0.8f, 0.8f, 0.8f}, {1.0f, 1.0f, 1.0f}));
    // Off to the upper right and partly outside the target, so the rectangle is a corner of it.
    scene.camera.eye = {0.0f, 0.0f, 3.0f};
    scene.camera.target = {-0.9f, -0.6f, 0.0f};
    scene.transform.rotateDeg = {60.0f, 10.0f, 0.0f};
    const auto drawn = [&](bool forward) {
        DrawOptions options;
        options.forward = forward;
        renderer.draw(scene, target.renderTarget(), options);
        EXPECT_EQ(renderer.lastDrawDeferred(), !forward);
        Image image;
        target.read(image);
        return image;
    };
    const Image deferred = drawn(false), forward = drawn(true);
    const RenderFrame f = RenderFrame::of(scene, target.renderTarget(), glm::mat4(1.0f));
    const PixelRect r = f.coverageOf(torus.bounds);
    ASSERT_LT(r.width * r.height, kWidth * kHeight * 3 / 4) << "the view should leave much of the target uncovered";
    ASSERT_GT(r.x, 0);
    ASSERT_GT(r.y, 0);
    const auto background = [](const Image& image, int x, int y) {
        const std::uint8_t* p = image.pixel(x, y);
        return p[0] == 255 && p[1] == 0 && p[2] == 255;
    };
    int covered = 0, differing = 0, atTheEdge = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const bool lit = !background(forward, x, y);
            covered += lit;
            differing += lit != !background(deferred, x, y);
            atTheEdge += lit && (x == 0 || y == 0 || x == kWidth - 1 || y == kHeight - 1);
        }
    }
    EXPECT_GT(covered, 2000);
    EXPECT_GT(atTheEdge, 0) << "the torus should run off the target";
    EXPECT_EQ(differing, 0) << "of " << covered << " covered pixels";
}

// The rectangle comes from the uploaded vertices, not from the bounds the MeshData's maker wrote:
// a mesh whose bounds were left unset (all zero) draws every pixel it covers.
TEST_F(CoverageDrawn, AMeshWhoseBoundsWereLeftUnsetDrawsAllOfItself) {
    const MeshData torus = makePrimitive(Primitive::Torus);
    MeshData unset = torus;
    unset.bounds = Bounds{};
    const OffscreenTarget target(kWidth, kHeight, 0);
    Scene scene;
    scene.lights.push_back(Light("key", {2.0f, 2.0f, 3.0f}, {0.8f, 0.8f, 0.8f}, {1.0f, 1.0f, 1.0f}));
    scene.transform.rotateDeg = {60.0f, 10.0f, 0.0f};
    const auto drawn = [&](const MeshData& mesh) {
        PhongRenderer renderer;
        renderer.setMesh(mesh, glm::mat4(1.0f));
        renderer.draw(scene, target.renderTarget(), DrawOptions{});
        EXPECT_TRUE(renderer.lastDrawDeferred());
        Image image;
        target.read(image);
        return image;
    };
    EXPECT_EQ(drawn(unset).rgb, drawn(torus).rgb);
}
