// The window's viewport path (viewport_renderer.h): the plain single-sampled frame while anything
// changes; once the view is still, jittered frames averaged until the image is the 4x4
// supersampled one, and then no more drawing; an edit starts over from the plain frame; and it
// writes only its destination rectangle.
#include "gl_test.h"
#include "image.h"
#include "jitter_pattern.h"
#include "model_upload.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "thumbnail_cache.h"
#include "viewport_renderer.h"

#include "phong/core/mesh.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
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
        // A cube turned so its silhouette edges are slanted: staircases for the refinement to smooth.
        renderer->setMesh(makePrimitive(Primitive::Cube), glm::mat4(1.0f));
        scene.transform.rotateDeg = {25.0f, 35.0f, 10.0f};
        scene.camera.eye = {0.0f, 0.0f, 4.5f};
    }
    // One frame of the viewport path into `destination`'s rectangle from (x, y) on.
    void drawInto(const OffscreenTarget& destination, int x = 0, int y = 0, float resolutionScale = 1.0f) {
        RenderTarget rect = destination.renderTarget();
        rect.x = x, rect.y = y, rect.width = destination.width() - x, rect.height = destination.height() - y;
        viewport->draw(*renderer, scene, DrawOptions{}, rect, resolutionScale);
    }
    // One frame into a new magenta target (magenta: whatever the viewport does not write).
    void draw(Image& image, int x = 0, int y = 0, int width = kWidth, int height = kHeight, float resolutionScale = 1.0f) {
        OffscreenTarget destination(width, height, 0);
        destination.bind();
        glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        drawInto(destination, x, y, resolutionScale);
        destination.read(image);
    }
    // The renderer's own single-sampled image of the scene, at `scale` times the size.
    Image rendered(int scale = 1) {
        const OffscreenTarget target(kWidth * scale, kHeight * scale, 0);
        renderer->draw(scene, target.renderTarget(), DrawOptions{});
        Image image;
        target.read(image);
        return image;
    }
    std::unique_ptr<PhongRenderer> renderer;
    std::unique_ptr<ViewportRenderer> viewport;
    Scene scene = defaultScene();
};

int channelDifference(const std::uint8_t* a, const std::uint8_t* b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

} // namespace

// A 4x4 supersampled render box-filtered down, rounded as the GL rounds to 8 bits.
Image boxFiltered(const Image& large, int factor) {
    Image small(large.width / factor, large.height / factor);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x)
            for (int c = 0; c < 3; ++c) {
                int sum = 0;
                for (int j = 0; j < factor; ++j)
                    for (int i = 0; i < factor; ++i) sum += large.pixel(x * factor + i, y * factor + j)[c];
                small.pixel(x, y)[c] = static_cast<std::uint8_t>(std::lround(static_cast<double>(sum) / (factor * factor)));
            }
    return small;
}

TEST_F(Viewport, AStillViewConvergesToTheSupersampledImageAndThenDrawsNoMore) {
    const OffscreenTarget destination(kWidth, kHeight, 0);
    drawInto(destination);
    Image plain;
    destination.read(plain);
    ASSERT_EQ(plain.rgb, rendered().rgb) << "the first frame is not the renderer's plain frame";
    int frames = 1;
    while (viewport->refining() && frames < 100) {
        drawInto(destination);
        ++frames;
    }
    EXPECT_EQ(frames, 1 + kAccumulationSamples);
    EXPECT_EQ(viewport->samplesAccumulated(), kAccumulationSamples);
    Image converged;
    destination.read(converged);

    const Image supersampled = boxFiltered(rendered(4), 4);
    int over = 0, smoothed = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            if (channelDifference(converged.pixel(x, y), supersampled.pixel(x, y)) > 1) ++over;
            if (channelDifference(converged.pixel(x, y), plain.pixel(x, y)) > 8) ++smoothed;
        }
    EXPECT_LE(over, kWidth * kHeight / 1000) << "pixels more than 1/255 from the 16x supersampled image";
    EXPECT_GT(smoothed, 100) << "the silhouette's staircase is still there";

    // Converged: more frames of the same view show the same image and draw no scene.
    const std::uint64_t draws = renderer->drawsSoFar();
    for (int i = 0; i < 3; ++i) drawInto(destination);
    EXPECT_EQ(renderer->drawsSoFar(), draws);
    Image again;
    destination.read(again);
    EXPECT_EQ(again.rgb, converged.rgb);
}

TEST_F(Viewport, AnEditWhileRefiningStartsOverFromThePlainFrame) {
    const OffscreenTarget destination(kWidth, kHeight, 0);
    for (int i = 0; i < 6; ++i) drawInto(destination);
    ASSERT_EQ(viewport->samplesAccumulated(), 5);
    scene.material().kd = 0.3f;
    drawInto(destination);
    EXPECT_EQ(viewport->samplesAccumulated(), 0);
    EXPECT_TRUE(viewport->refining());
    Image afterEdit;
    destination.read(afterEdit);
    EXPECT_EQ(afterEdit.rgb, rendered().rgb) << "the frame after an edit is not the plain frame of the edited scene";
    drawInto(destination);
    EXPECT_EQ(viewport->samplesAccumulated(), 1);
    // Off, every frame is the plain one and nothing refines.
    viewport->setRefinement(false);
    for (int i = 0; i < 5; ++i) drawInto(destination);
    EXPECT_FALSE(viewport->refining());
    EXPECT_EQ(viewport->samplesAccumulated(), 0);
    destination.read(afterEdit);
    EXPECT_EQ(afterEdit.rgb, rendered().rgb);
}

// Image rows start at the top; GL's y at the bottom: a rectangle from (30, 20) is x >= 30, y < height - 20.
void expectOnlyTheRectangleWritten(const Image& image) {
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const bool inside = x >= 30 && y < kHeight - 20;
            const std::uint8_t* p = image.pixel(x, y);
            const bool magenta = p[0] == 255 && p[1] == 0 && p[2] == 255;
            ASSERT_EQ(magenta, !inside) << x << "," << y;
        }
}

TEST_F(Viewport, ItWritesOnlyItsDestinationRectangle) {
    const OffscreenTarget destination(kWidth, kHeight, 0);
    destination.bind();
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    Image image;
    drawInto(destination, 30, 20); // the plain frame
    destination.read(image);
    expectOnlyTheRectangleWritten(image);
    while (viewport->refining()) drawInto(destination, 30, 20); // and the converged one
    destination.read(image);
    expectOnlyTheRectangleWritten(image);
}

// While the user drags, the window may draw at half resolution (interactive_resolution.h): the
// whole rectangle is still covered, the image is the scene's, stretched; and the frame after the
// drag is the plain full-size one, bit for bit.
TEST_F(Viewport, AReducedFrameCoversTheRectangleAndTheFullFrameAfterItIsUnchanged) {
    Image full, reduced, after;
    draw(full);
    draw(reduced, 30, 20, kWidth, kHeight, 0.5f);
    expectOnlyTheRectangleWritten(reduced);
    // Drawn over the whole target, the reduced frame is the full one at a quarter of the pixels:
    // close everywhere but along edges, and not the same image.
    draw(reduced, 0, 0, kWidth, kHeight, 0.5f);
    int differing = 0, farFromFull = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const int d = channelDifference(reduced.pixel(x, y), full.pixel(x, y));
            if (d > 0) ++differing;
            if (d > 64) ++farFromFull;
        }
    EXPECT_GT(differing, 100);
    EXPECT_LT(farFromFull, kWidth * kHeight / 50);
    draw(after);
    ASSERT_EQ(after.rgb, full.rgb) << "the frame after a reduced one is not the full-quality image";
    EXPECT_EQ(viewport->samplesAccumulated(), 0);
}

// Single-sampled draws take the deferred path whatever the light count and size, so that a
// light added or removed never switches programs (the cost model that once chose the forward
// path for one or two lights on large images compiled one when it did).
TEST_F(Viewport, SingleSampledDrawsAreDeferredAtAnyLightCountAndSize) {
    const OffscreenTarget large(1100, 1000, 0);
    for (const int lights : {0, 1, 2, 3}) {
        scene.lights.resize(static_cast<std::size_t>(lights), Light{"l", {0, 3, 3}, {0.2f, 0.2f, 0.2f}, {0.2f, 0.2f, 0.2f}, true});
        renderer->draw(scene, large.renderTarget(), DrawOptions{});
        EXPECT_TRUE(renderer->lastDrawDeferred()) << lights << " lights";
    }
    const std::size_t compiled = renderer->programsCompiled();
    scene.lights.resize(1);
    renderer->draw(scene, large.renderTarget(), DrawOptions{});
    EXPECT_EQ(renderer->programsCompiled(), compiled);
}

// While the user drags, a large model is drawn from its simplified copy (mesh_simplify.h), made
// in the background by the window's ModelUpload; the frame after the drag is the full mesh, bit
// for bit, and a drag held still is not refined.
TEST_F(Viewport, ADragDrawsTheSimplifiedCopyAndTheFrameAfterItIsTheFullMeshBitForBit) {
    MeshCache cache;
    const ModelSource sphere{Primitive::Sphere, ""};
    const std::size_t triangles = cache.get(sphere)->triangleCount();
    ModelUpload upload(/*simplifyLargeModels=*/true, /*aboveTriangles=*/triangles / 2, /*targetTriangles=*/triangles / 8);
    upload.sync(*renderer, cache, sphere);
    // A sphere simplifies in a moment: the sync that started the copy may already find it done
    // (on a loaded machine, as often as not), and hand it over then.
    const bool handedAtOnce = renderer->hasSimplifiedMesh();
    scene.transform.rotateDeg = {0.0f, 0.0f, 0.0f};
    scene.camera.eye = {0.0f, 0.0f, 2.2f}; // the sphere's outline across most of the image
    const Image full = rendered();
    for (int i = 0; i < 500 && upload.simplifying(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_FALSE(upload.simplifying());
    EXPECT_EQ(renderer->hasSimplifiedMesh(), handedAtOnce) << "handed over between syncs, by the thread";
    upload.sync(*renderer, cache, sphere);
    ASSERT_TRUE(renderer->hasSimplifiedMesh());
    EXPECT_EQ(rendered().rgb, full.rgb) << "a still frame draws the full mesh";

    const OffscreenTarget destination(kWidth, kHeight, 0);
    DrawOptions dragging;
    dragging.interactive = true;
    Image drawn;
    for (int i = 0; i < 3; ++i) viewport->draw(*renderer, scene, dragging, destination.renderTarget());
    EXPECT_FALSE(viewport->refining()) << "a drag held still is refined";
    EXPECT_EQ(viewport->samplesAccumulated(), 0);
    destination.read(drawn);
    int differing = 0;
    for (std::size_t i = 0; i < full.rgb.size(); i += 3)
        if (channelDifference(&drawn.rgb[i], &full.rgb[i]) > 0) ++differing;
    EXPECT_GT(differing, 50) << "the drag's frame is the full mesh";

    viewport->draw(*renderer, scene, DrawOptions{}, destination.renderTarget()); // the drag ends
    destination.read(drawn);
    EXPECT_EQ(drawn.rgb, full.rgb) << "the frame after the drag is not the full mesh";
    EXPECT_TRUE(viewport->refining());
}

// The wireframe overlay follows the surface: during a drag it draws the simplified copy's
// triangles (the full mesh's lines would cost what the copy saves), at rest the full mesh's.
// Counted by GL_PRIMITIVES_GENERATED: a frame with the overlay less the same frame without it.
TEST_F(Viewport, TheWireframeOfADragIsTheSimplifiedCopysAndAtRestTheFullMeshs) {
    MeshCache cache;
    const ModelSource sphere{Primitive::Sphere, ""};
    const GLuint triangles = static_cast<GLuint>(cache.get(sphere)->triangleCount());
    ModelUpload upload(/*simplifyLargeModels=*/true, /*aboveTriangles=*/triangles / 2, /*targetTriangles=*/triangles / 8);
    upload.sync(*renderer, cache, sphere);
    for (int i = 0; i < 500 && upload.simplifying(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    upload.sync(*renderer, cache, sphere);
    ASSERT_TRUE(renderer->hasSimplifiedMesh());
    const OffscreenTarget target(kWidth, kHeight, 0);
    const auto primitives = [&](bool interactive, bool wireframe) {
        DrawOptions options;
        options.interactive = interactive;
        options.wireframe = wireframe;
        GLuint query = 0, count = 0;
        glGenQueries(1, &query);
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        renderer->draw(scene, target.renderTarget(), options);
        glEndQuery(GL_PRIMITIVES_GENERATED);
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &count);
        glDeleteQueries(1, &query);
        return count;
    };
    const GLuint dragged = primitives(true, true) - primitives(true, false);
    EXPECT_GT(dragged, 0u);
    EXPECT_LT(dragged, triangles / 2) << "a drag's wireframe draws the full mesh";
    EXPECT_EQ(primitives(false, true) - primitives(false, false), triangles) << "at rest the wireframe is the full mesh's";
}

// Preset thumbnails are drawn under the built-in studio, as a new scene is: a mirror-like metal
// (no diffuse term) shows the room in it, not a black ball with two dots.
// The converged environment view (viewport_renderer.h) keeps what the plain frame shows around
// the model: the background colour only encoded (never exposed or tone-mapped, as the clear is),
// the environment behind it through the same display transform, and the overlays, drawn over the
// displayed mean and not averaged into it.
TEST_F(Viewport, TheConvergedViewKeepsTheBackgroundAndTheOverlays) {
    scene.environment.file = "studio";
    scene.exposure = 1.5f;
    scene.toneMap = ToneMap::Aces;
    scene.output = OutputEncoding::Srgb;
    scene.background = {0.2f, 0.4f, 0.1f};
    DrawOptions options;
    options.sampleEnvironment = true;
    options.outlinedPart = 0;
    const auto frames = [&](int count) {
        OffscreenTarget destination(kWidth, kHeight, 0);
        for (int i = 0; i < count; ++i) viewport->draw(*renderer, scene, options, destination.renderTarget());
        Image image;
        destination.read(image);
        return image;
    };
    // The colour, the colour under a shadow catcher's ground (drawn by the background pass), the image.
    for (const auto& [background, catcher] : {std::pair{EnvironmentBackground::Color, false}, std::pair{EnvironmentBackground::Color, true},
                                              std::pair{EnvironmentBackground::Image, false}}) {
        scene.environment.background = background;
        scene.shadowCatcher = catcher;
        const Image plain = frames(1);
        const Image converged = frames(kConvergedFrames + 1);
        EXPECT_TRUE(viewport->convergingRadiance());
        EXPECT_FALSE(viewport->refining());
        // The corners are background: the same as the plain frame's, to the environment's noise.
        for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kWidth - 1, 0}, std::pair{0, kHeight - 1}, std::pair{kWidth - 1, kHeight - 1}})
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(converged.pixel(x, y)[c], plain.pixel(x, y)[c], background == EnvironmentBackground::Color ? 0 : 2)
                    << toString(background) << (catcher ? ", catcher" : "") << " corner " << x << "," << y;
        // The outline: where the plain frame differs from the same frame without it.
        options.outlinedPart = -1;
        const Image withoutOutline = frames(1);
        options.outlinedPart = 0;
        int outlinePixels = 0, kept = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const std::uint8_t *p = plain.pixel(x, y), *q = withoutOutline.pixel(x, y), *r = converged.pixel(x, y);
                if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) continue; // not the outline
                ++outlinePixels;
                kept += r[0] == p[0] && r[1] == p[1] && r[2] == p[2];
            }
        ASSERT_GT(outlinePixels, 100);
        EXPECT_GT(kept, outlinePixels * 8 / 10) << toString(background) << ": the outline's pixels";
    }
}

class Thumbnails : public phong::test::GlTest {};

TEST_F(Thumbnails, AMetalReflectsTheStudio) {
    ThumbnailCache cache(48);
    Material chrome;
    chrome.kd = 0.0f;
    chrome.ka = 0.0f;
    chrome.ks = 1.0f;
    chrome.Os = glm::vec3(0.9f);
    chrome.n = 200.0f;
    const GLuint texture = cache.texture("chrome", chrome, ShadingModel::Phong, true);
    std::vector<std::uint8_t> rgba(48 * 48 * 4);
    glBindTexture(GL_TEXTURE_2D, texture);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    // The disc's pixels (inside the sphere's outline at the tile's centre): how many are lit.
    int inside = 0, lit = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const float dx = static_cast<float>(x) - 23.5f, dy = static_cast<float>(y) - 23.5f;
            if (dx * dx + dy * dy > 14.0f * 14.0f) continue;
            ++inside;
            const std::uint8_t* p = &rgba[static_cast<std::size_t>(y * 48 + x) * 4];
            lit += std::max({p[0], p[1], p[2]}) > 60;
        }
    ASSERT_GT(inside, 400);
    // Measured: 128 of 615 under the studio, 31 (the two highlights) without it.
    EXPECT_GT(lit, inside / 6) << "a metal with nothing to reflect is black but for its highlights";
}

// A measured material's tile samples the studio (it has no prefiltered lobe to read), with the
// sets a converged view spreads over its frames: lit by it, and smooth, not the noise of a few
// samples per pixel.
TEST_F(Thumbnails, AMeasuredMaterialsTileIsLitByTheStudioWithoutNoise) {
    ThumbnailCache cache(48);
    Material paint;
    paint.measured = "blue-metallic-paint";
    const auto tile = [&](const char* key, const Material& m) {
        const GLuint texture = cache.texture(key, m, ShadingModel::Phong, true);
        std::vector<std::uint8_t> rgba(48 * 48 * 4);
        glBindTexture(GL_TEXTURE_2D, texture);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        glBindTexture(GL_TEXTURE_2D, 0);
        return rgba;
    };
    const std::vector<std::uint8_t> rgba = tile("paint", paint);
    // Inside the disc: the mean brightness, and the mean second difference across each pixel
    // and its two neighbours (a smooth shading's is near 0; noise's is about twice its amplitude).
    double brightness = 0.0, step = 0.0;
    int count = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 1; x < 47; ++x) {
            const float dx = static_cast<float>(x) - 23.5f, dy = static_cast<float>(y) - 23.5f;
            if (dx * dx + dy * dy > 12.0f * 12.0f) continue;
            const std::uint8_t* p = &rgba[static_cast<std::size_t>(y * 48 + x) * 4];
            for (int c = 0; c < 3; ++c) {
                brightness += p[c];
                step += std::abs(2 * static_cast<int>(p[c]) - static_cast<int>(p[c - 4]) - static_cast<int>(p[c + 4]));
            }
            count += 3;
        }
    ASSERT_GT(count, 1000);
    // Measured: 39.7 with the studio, 34.7 without it; the second difference 2.1 from 128 sets
    // (2.2 without the studio), 5.6 from the 4 a plain frame takes.
    EXPECT_GT(brightness / count, 37.0) << "the studio adds nothing to the paint's tile";
    EXPECT_LT(step / count, 3.0) << "the tile is noisy";
}

