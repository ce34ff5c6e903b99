// The window's viewport path (viewport_renderer.h): the scene drawn single-sampled, then FXAA at
// its edges. Away from edges the image is the renderer's to the bit; along a silhouette the
// staircase is smoothed into intermediate values; and it writes only its destination rectangle.
#include "gl_test.h"
#include "image.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "viewport_renderer.h"

#include "phong/core/mesh.h"

#include <algorithm>
#include <cstdlib>

using namespace phong;

namespace {

constexpr int kWidth = 160, kHeight = 120;

class Viewport : public phong::test::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        renderer = std::make_unique<PhongRenderer>(ShaderSource(PHONG_SHADER_SOURCE_DIR));
        viewport = std::make_unique<ViewportRenderer>(ShaderSource(PHONG_SHADER_SOURCE_DIR));
        // A cube turned so its silhouette edges are slanted: staircases for FXAA to smooth.
        renderer->setMesh(makePrimitive(Primitive::Cube), glm::mat4(1.0f));
        scene.transform.rotateDeg = {25.0f, 35.0f, 10.0f};
        scene.camera.eye = {0.0f, 0.0f, 4.5f};
    }
    // The viewport path's image, and the renderer's own (single-sampled, no antialiasing).
    void draw(Image& antialiased, Image& plain, int x = 0, int y = 0, int width = kWidth, int height = kHeight,
              float resolutionScale = 1.0f) {
        OffscreenTarget destination(width, height, 0);
        destination.bind();
        glClearColor(1.0f, 0.0f, 1.0f, 1.0f); // magenta: whatever the viewport does not write
        glClear(GL_COLOR_BUFFER_BIT);
        RenderTarget rect = destination.renderTarget();
        rect.x = x, rect.y = y, rect.width = width - x, rect.height = height - y;
        viewport->draw(*renderer, scene, DrawOptions{}, rect, resolutionScale);
        destination.read(antialiased);
        viewport->sceneTarget()->read(plain);
    }
    std::unique_ptr<PhongRenderer> renderer;
    std::unique_ptr<ViewportRenderer> viewport;
    Scene scene = defaultScene();
};

int channelDifference(const std::uint8_t* a, const std::uint8_t* b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// As shaders/fxaa.frag measures edges.
float luma(const std::uint8_t* p) {
    return 0.5f * ((0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]) + std::max({p[0], p[1], p[2]})) / 255.0f;
}

} // namespace

TEST_F(Viewport, AwayFromEdgesItIsTheRenderersImageAndAlongThemItIsSmoothed) {
    Image antialiased, plain;
    draw(antialiased, plain);
    const std::uint8_t* background = plain.pixel(0, 0);
    int changed = 0, edgePixels = 0, between = 0;
    for (int y = 1; y < kHeight - 1; ++y)
        for (int x = 1; x < kWidth - 1; ++x) {
            // Away from an edge: the luma of the pixel and its diagonal neighbours spans less than
            // 10/255, under FXAA's least threshold (1/24), with a margin for the GPU's rounding.
            float lo = 1.0f, hi = 0.0f;
            for (const auto& [dx, dy] : {std::pair{0, 0}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}}) {
                const float l = luma(plain.pixel(x + dx, y + dy));
                lo = std::min(lo, l), hi = std::max(hi, l);
            }
            const bool edge = hi - lo >= 10.0f / 255.0f;
            const int d = channelDifference(antialiased.pixel(x, y), plain.pixel(x, y));
            if (!edge) {
                ASSERT_EQ(d, 0) << "pixel " << x << "," << y << " is away from any edge and was changed";
                continue;
            }
            ++edgePixels;
            if (d > 0) ++changed;
            // Between the background and the cube: a blend the single-sampled image cannot have.
            const bool isBackground = channelDifference(plain.pixel(x, y), background) == 0;
            if (!isBackground && channelDifference(antialiased.pixel(x, y), background) > 8 &&
                channelDifference(antialiased.pixel(x, y), plain.pixel(x, y)) > 8)
                ++between;
        }
    EXPECT_GT(edgePixels, 100);
    EXPECT_GT(changed, edgePixels / 4); // the silhouette is smoothed, not copied
    EXPECT_GT(between, 20);
}

TEST_F(Viewport, ItWritesOnlyItsDestinationRectangle) {
    Image antialiased, plain;
    draw(antialiased, plain, 30, 20);
    // Image rows start at the top; GL's y at the bottom: the rectangle is x >= 30, y < height - 20.
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const bool inside = x >= 30 && y < kHeight - 20;
            const std::uint8_t* p = antialiased.pixel(x, y);
            const bool magenta = p[0] == 255 && p[1] == 0 && p[2] == 255;
            ASSERT_EQ(magenta, !inside) << x << "," << y;
        }
}

// While the user drags, the window may draw at half resolution (interactive_resolution.h): the
// whole rectangle is still covered, the image is the scene's, stretched; and the frame after the
// drag is the full-quality one, bit for bit.
TEST_F(Viewport, AReducedFrameCoversTheRectangleAndTheFullFrameAfterItIsUnchanged) {
    Image full, plain, reduced, reducedPlain, after, afterPlain;
    draw(full, plain);
    draw(reduced, reducedPlain, 30, 20, kWidth, kHeight, 0.5f);
    int differing = 0, farFromFull = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const bool inside = x >= 30 && y < kHeight - 20;
            const std::uint8_t* p = reduced.pixel(x, y);
            const bool magenta = p[0] == 255 && p[1] == 0 && p[2] == 255;
            ASSERT_EQ(magenta, !inside) << x << "," << y;
        }
    // Drawn over the whole target, the reduced frame is the full one at a quarter of the pixels:
    // close everywhere but along edges, and not the same image.
    draw(reduced, reducedPlain, 0, 0, kWidth, kHeight, 0.5f);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const int d = channelDifference(reduced.pixel(x, y), full.pixel(x, y));
            if (d > 0) ++differing;
            if (d > 64) ++farFromFull;
        }
    EXPECT_GT(differing, 100);
    EXPECT_LT(farFromFull, kWidth * kHeight / 50);
    draw(after, afterPlain);
    ASSERT_EQ(after.rgb, full.rgb) << "the frame after a reduced one is not the full-quality image";
}

TEST_F(Viewport, TheCostModelTakesTheForwardPathForFewLightsOnALargeImageOnly) {
    EXPECT_TRUE(PhongRenderer::forwardIsCheaper(1, 1024, 1024));
    EXPECT_TRUE(PhongRenderer::forwardIsCheaper(2, 2048, 2048));
    EXPECT_FALSE(PhongRenderer::forwardIsCheaper(3, 2048, 2048));
    EXPECT_FALSE(PhongRenderer::forwardIsCheaper(1, 512, 512));
    const OffscreenTarget large(1024, 1024, 0);
    scene.lights.resize(1);
    renderer->draw(scene, large.renderTarget(), DrawOptions{});
    EXPECT_FALSE(renderer->lastDrawDeferred());
    scene.lights = defaultScene().lights;
    scene.lights.push_back(Light{"third", {0, 3, 3}, {0.2f, 0.2f, 0.2f}, {0.2f, 0.2f, 0.2f}, true});
    renderer->draw(scene, large.renderTarget(), DrawOptions{});
    EXPECT_TRUE(renderer->lastDrawDeferred());
}

TEST_F(Viewport, IdleTimeCompilesTheProgramsOneLightMoreOrLessWillNeed) {
    const OffscreenTarget target(kWidth, kHeight, 0);
    renderer->draw(scene, target.renderTarget(), DrawOptions{}); // two lights: the 2-slot program
    const std::size_t before = renderer->programsCompiled();
    EXPECT_TRUE(renderer->compileANeighbourOfTheLastDraw()); // 3 lights: 4 slots
    EXPECT_TRUE(renderer->compileANeighbourOfTheLastDraw()); // 1 light: 1 slot
    EXPECT_FALSE(renderer->compileANeighbourOfTheLastDraw());
    EXPECT_EQ(renderer->programsCompiled(), before + 2);
    for (const int count : {3, 1}) { // either step now draws without compiling
        Scene changed = scene;
        changed.lights.resize(static_cast<std::size_t>(count), Light{"extra", {1, 2, 3}});
        renderer->draw(changed, target.renderTarget(), DrawOptions{});
    }
    EXPECT_EQ(renderer->programsCompiled(), before + 2);
}
