// Texture maps against the CPU reference, pixel by pixel: the plane primitive (texture
// coordinates (0,0) at its corner (-1,-1), (1,1) at (1,1)) seen close up, so every texel covers
// many pixels (the base level is sampled, bilinearly, on the GPU and in the reference), with maps
// made at test time. Every path: deferred (the maps' values through the G-buffer), forward on a
// 4x MSAA target and forward on request. Minified texels (mipmaps) are checked against the
// texels' mean instead (MinifiedTexelsAverage).
#include "gl_test.h"
#include "plane_scene.h"
#include "image.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "support/allocation_counter.h"

#include "phong/core/display.h"
#include "phong/core/gltf_materials.h"
#include "phong/core/map_views.h"
#include "phong/core/mesh.h"
#include "phong/core/normal_maps.h"
#include "phong/core/inspection.h"
#include "phong/core/reference.h"
#include "phong/core/texture_image.h"

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>
#include <sstream>

using namespace phong;

namespace {

constexpr int kSize = 96;
const std::string kChecker = "/test-made/checker.png";

// A w x h image from f(x, y) -> RGBA, row 0 at the bottom (v = 0), as TextureImage keeps it.
template <typename F>
TextureImage makeImage(int w, int h, int channels, F f) {
    TextureImage image;
    image.width = w;
    image.height = h;
    image.channels = channels;
    image.rgba.resize(static_cast<std::size_t>(w * h * 4));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::u8vec4 c = f(x, y);
            for (int k = 0; k < 4; ++k) image.rgba[static_cast<std::size_t>((y * w + x) * 4 + k)] = c[k];
        }
    return image;
}

// Four texels across, four up, each a different colour and grey.
TextureImage colourful() {
    return makeImage(4, 4, 4, [](int x, int y) {
        return glm::u8vec4(static_cast<std::uint8_t>(40 + 60 * x), static_cast<std::uint8_t>(230 - 50 * y),
                           static_cast<std::uint8_t>((x + y) % 2 ? 250 : 20), static_cast<std::uint8_t>(255));
    });
}

// The lit plane, its material near white and its ambient brighter, so that the maps' colours show.
Scene planeScene() {
    Scene s = test::litPlaneScene();
    s.material().Od = {0.9f, 0.8f, 0.9f};
    s.material().ka = 0.5f;
    s.ambient = {0.4f, 0.35f, 0.3f};
    return s;
}

TextureMap mapOf(const std::string& path) {
    TextureMap m;
    m.path = path;
    return m;
}

struct PathParam {
    int samples;
    bool forward;
};

class Textured : public phong::test::GlTest, public ::testing::WithParamInterface<PathParam> {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        renderer = std::make_unique<PhongRenderer>();
        target = std::make_unique<OffscreenTarget>(kSize, kSize, GetParam().samples);
        renderer->setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
        renderer->textures().put(kChecker, colourful());
    }
    Image render(const Scene& scene) {
        DrawOptions options;
        options.forward = GetParam().forward;
        renderer->draw(scene, target->renderTarget(), options);
        Image image;
        target->read(image);
        return image;
    }
    // Where the centre ray of pixel (px, py) meets the plane z = 0.
    static glm::vec3 hitAt(const Scene& scene, int px, int py) {
        const glm::mat4 inverseView = glm::inverse(scene.camera.view());
        const float tanHalf = std::tan(glm::radians(scene.camera.fovYDeg) * 0.5f);
        const float x = ((static_cast<float>(px) + 0.5f) / kSize) * 2.0f - 1.0f;
        const float y = 1.0f - ((static_cast<float>(py) + 0.5f) / kSize) * 2.0f;
        const glm::vec3 direction = glm::vec3(inverseView * glm::vec4(x * tanHalf, y * tanHalf, -1.0f, 0.0f));
        return scene.camera.eye + (-scene.camera.eye.z / direction.z) * direction;
    }
    // The worst pixel over `tolerance` against `expectedAt(hit, uv)` (a colour in [0,1], or
    // nullopt to skip the pixel) over the pixels whose centre ray meets the plane away from its
    // edges, or "" when none is; `compared` counts the pixels checked.
    using ExpectedAt = std::function<std::optional<glm::vec3>(glm::vec3 hit, glm::vec2 uv)>;
    std::string compareWith(const Scene& scene, const Image& image, int tolerance, int* compared, const ExpectedAt& expectedAt) {
        int worst = 0;
        std::string text;
        *compared = 0;
        for (int py = 0; py < kSize; ++py)
            for (int px = 0; px < kSize; ++px) {
                const glm::vec3 hit = hitAt(scene, px, py);
                if (std::abs(hit.x) > 0.97f || std::abs(hit.y) > 0.97f) continue;
                const std::optional<glm::vec3> colour = expectedAt(hit, glm::vec2((hit.x + 1.0f) * 0.5f, (hit.y + 1.0f) * 0.5f));
                if (!colour) continue;
                const glm::vec3 expected = *colour * 255.0f;
                ++*compared;
                for (int c = 0; c < 3; ++c) {
                    const int d = std::abs(int(image.pixel(px, py)[c]) - int(std::lround(expected[c])));
                    if (d > worst) {
                        worst = d;
                        std::ostringstream s;
                        s << "pixel (" << px << "," << py << ") channel " << c << ": rendered " << int(image.pixel(px, py)[c])
                          << ", reference " << expected[c];
                        text = s.str();
                    }
                }
            }
        return worst > tolerance ? text : "";
    }
    // compareWith the reference with the maps sampled bilinearly by the core (materialAt).
    // `normalAt(uv)`, where given, is the normal the reference uses (an analytic one); else the
    // core's perturbedNormal of the material's bump and normal maps.
    std::string compare(const Scene& scene, const Image& image, int tolerance, int* compared,
                        const std::function<glm::vec3(glm::vec2)>& normalAt = {}) {
        return compareWith(scene, image, tolerance, compared, [&](glm::vec3 hit, glm::vec2 uv) -> std::optional<glm::vec3> {
            const Material m = materialAt(scene.material(), uv, renderer->textures(), TextureFilter::Bilinear);
            // The plane's tangent frame: T along +x (u), B along +y (v), N +z.
            const glm::vec3 N = normalAt ? normalAt(uv)
                                         : perturbedNormal(scene.material(), {0, 0, 1}, {1, 0, 0, 1}, uv, renderer->textures(),
                                                           TextureFilter::Bilinear);
            return shadeReference(scene, m, hit, N, scene.camera.eye, nullptr, nullptr,
                                  occlusionAt(scene.material(), uv, renderer->textures(), TextureFilter::Bilinear));
        });
    }
    std::unique_ptr<PhongRenderer> renderer;
    std::unique_ptr<OffscreenTarget> target;
};

// The GPU's bilinear weights have 8 bits of fraction (llvmpipe), the reference's 24: texels that
// differ by 230 levels may then differ by one level more than the untextured tests allow.
constexpr int kTolerance = 3;

} // namespace

TEST_P(Textured, EachMapMultipliesItsTermAsTheReferenceDoes) {
    for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Diffuse, MapSlot::Specular, MapSlot::Shininess}) {
        for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular}) {
            Scene scene = planeScene();
            scene.view = view;
            scene.material().maps[slot] = mapOf(kChecker);
            int compared = 0;
            EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared), "")
                << mapSlotInfo(slot).key << ", view " << toString(view);
            EXPECT_GT(compared, kSize * kSize / 2);
        }
    }
    Scene all = planeScene();
    for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Diffuse, MapSlot::Specular, MapSlot::Shininess})
        all.material().maps[slot] = mapOf(kChecker);
    all.output = OutputEncoding::Srgb;
    int compared = 0;
    EXPECT_EQ(compare(all, render(all), kTolerance, &compared), "") << "every map at once";
}

// glTF's TEXCOORD_1: a map whose texCoord is 1 reads the mesh's second set, the others the
// first, in every path, the probe giving both. The plane's second set is its first mirrored in u
// and squeezed in v, so a map read on the wrong set shows another texel.
TEST_P(Textured, MapsOnTheSecondTextureCoordinatesReadThatSet) {
    const auto secondSet = [](glm::vec2 uv) { return glm::vec2(1.0f - uv.x, 0.25f + 0.5f * uv.y); };
    MeshData plane = makePrimitive(Primitive::Plane);
    for (const Vertex& v : plane.vertices) plane.texCoords1.push_back(secondSet(v.uv));
    renderer->setMesh(plane, glm::mat4(1.0f));
    renderer->textures().put("/test-made/occlusion.png", makeImage(4, 4, 1, [](int x, int y) {
        const auto g = static_cast<std::uint8_t>(60 + 50 * ((x + 2 * y) % 4));
        return glm::u8vec4(g, g, g, 255);
    }));
    Scene scene = planeScene();
    TextureMap onSecond = mapOf(kChecker);
    onSecond.texCoord = 1;
    scene.material().maps[MapSlot::Diffuse] = onSecond;
    scene.material().maps[MapSlot::Specular] = mapOf(kChecker); // the first set, beside it
    TextureMap occlusion = mapOf("/test-made/occlusion.png");
    occlusion.texCoord = 1;
    scene.material().maps[MapSlot::Occlusion] = occlusion;
    for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular}) {
        scene.view = view;
        int compared = 0;
        EXPECT_EQ(compareWith(scene, render(scene), kTolerance, &compared,
                              [&](glm::vec3 hit, glm::vec2 uv) -> std::optional<glm::vec3> {
                                  const TexCoordSets both(uv, secondSet(uv));
                                  const Material m = materialAt(scene.material(), both, renderer->textures(), TextureFilter::Bilinear);
                                  return shadeReference(scene, m, hit, {0, 0, 1}, scene.camera.eye, nullptr, nullptr,
                                                        occlusionAt(scene.material(), both, renderer->textures(), TextureFilter::Bilinear));
                              }),
                  "")
            << "view " << toString(view);
        EXPECT_GT(compared, kSize * kSize / 2);
    }
    const auto probe = renderer->probe(scene, kSize, kSize, 30, kSize - 1 - 40);
    ASSERT_TRUE(probe && probe->texcoords);
    const glm::vec3 hit = hitAt(scene, 30, 40);
    const glm::vec2 uv((hit.x + 1.0f) * 0.5f, (hit.y + 1.0f) * 0.5f);
    EXPECT_NEAR(probe->texcoords->first.x, uv.x, 2e-3f);
    EXPECT_NEAR(probe->texcoords->second.x, secondSet(uv).x, 2e-3f);
    EXPECT_NEAR(probe->texcoords->second.y, secondSet(uv).y, 2e-3f);
}

TEST_P(Textured, ColourMapsAreDecodedFromSrgbAndScalarMapsAreNot) {
    // One grey of 128 everywhere: as a colour it is sRGB 128, linear 0.2158605; as data it is 0.50196.
    renderer->textures().put("/test-made/grey.png", makeImage(2, 2, 3, [](int, int) { return glm::u8vec4(128, 128, 128, 255); }));
    Scene scene = planeScene();
    scene.view = DebugView::Ambient; // ka Oa map_Ka la, the same at every pixel
    scene.material().maps[MapSlot::Ambient] = mapOf("/test-made/grey.png");
    const Image ambient = render(scene);
    const float expected = 0.5f * 0.9f * 0.2158605f * 0.4f * 255.0f;
    EXPECT_NEAR(ambient.pixel(kSize / 2, kSize / 2)[0], expected, 1.0f) << "map_Ka read as sRGB";
    // The shininess map as data: n = 24 * 0.50196 = 12.05 (as sRGB it would be 5.18).
    Scene shiny = planeScene();
    shiny.view = DebugView::Specular;
    shiny.material().maps[MapSlot::Shininess] = mapOf("/test-made/grey.png");
    Scene halfN = planeScene();
    halfN.view = DebugView::Specular;
    halfN.material().n = 24.0f * 128.0f / 255.0f;
    const Image a = render(shiny), b = render(halfN);
    int differing = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) differing += std::abs(int(a.rgb[i]) - int(b.rgb[i])) > 1;
    EXPECT_EQ(differing, 0) << "map_Ns scales n linearly";
}

TEST_P(Textured, ImfchanPicksTheChannelOfAScalarMap) {
    // Red 255, green 0, blue 128, alpha 64: each channel gives n a different factor.
    renderer->textures().put("/test-made/channels.png", makeImage(2, 2, 4, [](int, int) { return glm::u8vec4(255, 0, 128, 64); }));
    for (const MapChannel channel : {MapChannel::Red, MapChannel::Green, MapChannel::Blue, MapChannel::Matte,
                                     MapChannel::Luminance, MapChannel::Default}) {
        Scene scene = planeScene();
        scene.view = DebugView::Specular;
        TextureMap map = mapOf("/test-made/channels.png");
        map.channel = channel;
        scene.material().maps[MapSlot::Shininess] = map;
        int compared = 0;
        EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared), "")
            << "-imfchan " << kMapChannelNames[static_cast<std::size_t>(channel)];
    }
    // Green is 0: n falls to its least, a broad dim lobe; red is 1: n as it is.
    Scene red = planeScene(), green = planeScene();
    red.view = green.view = DebugView::Specular;
    TextureMap r = mapOf("/test-made/channels.png"), g = r;
    r.channel = MapChannel::Red;
    g.channel = MapChannel::Green;
    red.material().maps[MapSlot::Shininess] = r;
    green.material().maps[MapSlot::Shininess] = g;
    Scene plain = planeScene();
    plain.view = DebugView::Specular;
    EXPECT_EQ(render(red).rgb, render(plain).rgb);
    EXPECT_NE(render(green).rgb, render(plain).rgb);
}

// A colour map given an -imfchan reads that one channel as a grey (glTF's specularTexture is
// map_Ks -imfchan m): r, g, b decoded from sRGB as the colour is, alpha linear, in every view.
TEST_P(Textured, ImfchanOnAColourMapReadsThatChannelAsAGrey) {
    // Alpha across the image: 0 on the left to 255 on the right; rgb the checker's colours.
    renderer->textures().put("/test-made/alpha.png", makeImage(4, 4, 4, [](int x, int y) {
        return glm::u8vec4(static_cast<std::uint8_t>(40 + 60 * x), static_cast<std::uint8_t>(230 - 50 * y), 120,
                           static_cast<std::uint8_t>(85 * x));
    }));
    for (const MapChannel channel : {MapChannel::Matte, MapChannel::Green, MapChannel::Luminance}) {
        for (const DebugView view : {DebugView::Full, DebugView::Specular}) {
            Scene scene = planeScene();
            scene.view = view;
            TextureMap map = mapOf("/test-made/alpha.png");
            map.channel = channel;
            scene.material().maps[MapSlot::Specular] = map;
            int compared = 0;
            EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared), "")
                << "-imfchan " << kMapChannelNames[static_cast<std::size_t>(channel)] << ", view " << toString(view);
            EXPECT_GT(compared, kSize * kSize / 2);
        }
    }
    // The alpha's grey: the left of the map_Ks view black, its right white; no colour.
    Scene scene = planeScene();
    scene.view = DebugView::MapKs;
    TextureMap map = mapOf("/test-made/alpha.png");
    map.channel = MapChannel::Matte;
    map.clamp = true;
    scene.material().maps[MapSlot::Specular] = map;
    const Image image = render(scene);
    const auto left = image.pixel(kSize / 10, kSize / 2), right = image.pixel(9 * kSize / 10, kSize / 2);
    EXPECT_LT(int(left[1]), 40);
    EXPECT_GT(int(right[1]), 215);
    EXPECT_EQ(right[0], right[1]);
    EXPECT_EQ(right[1], right[2]);
}

TEST_P(Textured, OffsetScaleClampAndRangeOptionsMatchTheReference) {
    TextureMap scaled = mapOf(kChecker);
    scaled.scale = {2.5f, 1.5f};
    scaled.offset = {0.3f, -0.2f};
    TextureMap clamped = scaled;
    clamped.clamp = true;
    TextureMap range = mapOf(kChecker);
    range.base = 0.2f;
    range.gain = 0.5f;
    TextureMap rotated = scaled; // glTF's KHR_texture_transform rotation, between -s and -o
    rotated.rotationDeg = 30.0f;
    for (const TextureMap& map : {scaled, clamped, range, rotated}) {
        Scene scene = planeScene();
        scene.material().maps[MapSlot::Diffuse] = map;
        int compared = 0;
        EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared), "")
            << "-s " << map.scale.x << " -o " << map.offset.x << (map.clamp ? " -clamp on" : "") << " -mm " << map.base
            << " rotated " << map.rotationDeg;
    }
    // Clamped and wrapped differ where the scaled coordinates leave [0,1].
    Scene a = planeScene(), b = planeScene();
    a.material().maps[MapSlot::Diffuse] = scaled;
    b.material().maps[MapSlot::Diffuse] = clamped;
    EXPECT_NE(render(a).rgb, render(b).rgb);
}

TEST_P(Textured, ACutOutShowsTheBackgroundThroughItsHoles) {
    // map_d: the left half 0, the right half 1.
    renderer->textures().put("/test-made/cutout.png", makeImage(2, 1, 1, [](int x, int) {
                                 const std::uint8_t v = x == 0 ? 0 : 255;
                                 return glm::u8vec4(v, v, v, 255);
                             }));
    Scene scene = planeScene();
    TextureMap cut = mapOf("/test-made/cutout.png");
    cut.clamp = true;
    scene.material().maps[MapSlot::Dissolve] = cut;
    const Image image = render(scene);
    const glm::vec3 background = encodeOutput(scene.output, scene.background) * 255.0f;
    int holes = 0, solid = 0;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const glm::vec3 hit = hitAt(scene, px, py);
            if (std::abs(hit.x) > 0.97f || std::abs(hit.y) > 0.97f || std::abs(hit.x) < 0.1f) continue;
            const bool isBackground = std::abs(image.pixel(px, py)[0] - background.r) <= 1 &&
                                      std::abs(image.pixel(px, py)[2] - background.b) <= 1;
            if (hit.x < 0.0f) {
                EXPECT_TRUE(isBackground) << "a hole at (" << px << "," << py << ") shows the plane";
                holes += isBackground;
            } else {
                EXPECT_FALSE(isBackground) << "(" << px << "," << py << ") should be the plane";
                solid += !isBackground;
            }
            if (HasFailure()) return;
        }
    EXPECT_GT(holes, 100);
    EXPECT_GT(solid, 100);
    // A click through a hole picks what is behind it (here nothing); on the solid half, the plane.
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, kSize / 4, kSize / 2), -1);
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, 3 * kSize / 4, kSize / 2), 0);
    EXPECT_FALSE(renderer->probe(scene, kSize, kSize, kSize / 4, kSize / 2)) << "the probe sees through the hole too";
}

TEST_P(Textured, AMissingImageIsAProblemOnceAndTheMaterialIsDrawnWithoutIt) {
    Scene plain = planeScene();
    const Image expected = render(plain);
    Scene scene = planeScene();
    scene.material().maps[MapSlot::Diffuse] = mapOf("/no/such/folder/wall.png");
    EXPECT_EQ(render(scene).rgb, expected.rgb);
    const std::vector<std::string> problems = renderer->takeTextureProblems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("map_Kd"), std::string::npos) << problems[0];
    EXPECT_NE(problems[0].find("/no/such/folder/wall.png"), std::string::npos) << problems[0];
    EXPECT_NE(problems[0].find("default"), std::string::npos) << "names the material: " << problems[0];
    render(scene);
    EXPECT_TRUE(renderer->takeTextureProblems().empty()) << "said once";
}

TEST_P(Textured, AModelWithoutTextureCoordinatesDrawsNoMapsAndSaysSo) {
    MeshData mesh = makePrimitive(Primitive::Plane);
    mesh.hasTexCoords = false;
    renderer->setMesh(mesh, glm::mat4(1.0f));
    Scene plain = planeScene();
    const Image expected = render(plain);
    Scene scene = planeScene();
    scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
    EXPECT_EQ(render(scene).rgb, expected.rgb);
    const std::vector<std::string> problems = renderer->takeTextureProblems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("texture coordinates"), std::string::npos) << problems[0];
}

TEST_P(Textured, AnImageSeveralMaterialsNameIsUploadedOnceAndATexturedFrameAllocatesNothing) {
    Scene scene = planeScene();
    scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
    scene.material().maps[MapSlot::Ambient] = mapOf(kChecker); // the same sRGB texture
    Material other = scene.material();
    scene.materials.emplace("other", other);
    render(scene);
    const std::uint64_t once = renderer->textureBytes();
    EXPECT_EQ(once, 4u * 4u * 4u * 4u / 3u);
    scene.material().maps[MapSlot::Shininess] = mapOf(kChecker); // linear: a second texture
    render(scene);
    EXPECT_EQ(renderer->textureBytes(), 2 * once);
    if (!test::allocationCountingAvailable()) return; // AddressSanitizer owns operator new
    DrawOptions options;
    options.forward = GetParam().forward;
    const test::AllocationCount count;
    renderer->draw(scene, target->renderTarget(), options);
    EXPECT_EQ(count.count(), 0u) << "a textured frame allocated";
}

TEST_P(Textured, MinifiedTexelsAverage) {
    // A 256x256 checker of single texels seen whole on a 96-pixel target: each pixel covers
    // several texels, and the mipmapped sample is their mean, grey, not black or white.
    renderer->textures().put("/test-made/fine.png", makeImage(256, 256, 3, [](int x, int y) {
                                 const std::uint8_t v = (x + y) % 2 ? 255 : 0;
                                 return glm::u8vec4(v, v, v, 255);
                             }));
    Scene scene = planeScene();
    scene.view = DebugView::Ambient;
    scene.output = OutputEncoding::Srgb;
    scene.material().Oa = glm::vec3(1.0f);
    scene.material().ka = 1.0f;
    scene.ambient = glm::vec3(1.0f);
    scene.material().maps[MapSlot::Ambient] = mapOf("/test-made/fine.png");
    const Image image = render(scene);
    // sRGB texels 0 and 255 are linear 0 and 1: their mean is linear 0.5, sRGB-encoded 188.
    for (const int p : {kSize / 3, kSize / 2, 2 * kSize / 3})
        EXPECT_NEAR(image.pixel(p, p)[0], 188, 6) << "pixel (" << p << "," << p << ")";
}

// One tangent-space vector in every texel, encoded as bakers write it: rgb = v * 0.5 + 0.5.
TextureImage constantNormalMap(glm::vec3 v) {
    const glm::vec3 unit = glm::normalize(v);
    const glm::u8vec4 texel(glm::u8vec3(glm::round((unit * 0.5f + 0.5f) * 255.0f)), 255);
    return makeImage(4, 4, 3, [&](int, int) { return texel; });
}

// The normal a texel of a constantNormalMap decodes to, as the shaders read it back.
glm::vec3 decodedNormal(glm::vec3 v) {
    const glm::vec3 unit = glm::normalize(v);
    return glm::normalize(glm::round((unit * 0.5f + 0.5f) * 255.0f) / 255.0f * 2.0f - 1.0f);
}

TEST_P(Textured, ANormalMapGivesItsAnalyticNormal) {
    // Tilted toward +u and -v: in the plane's frame (T = +x, B = +y, N = +z) the normal is
    // (0.45, -0.3, 0.84), whatever the tangent frame's convention would do with a flat map.
    const glm::vec3 tilt(0.45f, -0.3f, 0.84f);
    renderer->textures().put("/test-made/tilt.png", constantNormalMap(tilt));
    for (const DebugView view : {DebugView::Full, DebugView::Diffuse, DebugView::Specular, DebugView::Normals}) {
        Scene scene = planeScene();
        scene.view = view;
        scene.material().maps[MapSlot::Normal] = mapOf("/test-made/tilt.png");
        int compared = 0;
        EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared, [&](glm::vec2) { return decodedNormal(tilt); }), "")
            << "norm, view " << toString(view);
        EXPECT_GT(compared, kSize * kSize / 2);
    }
    // -bm scales the tangent-space x and y.
    Scene scaled = planeScene();
    TextureMap half = mapOf("/test-made/tilt.png");
    half.bumpMultiplier = 0.5f;
    scaled.material().maps[MapSlot::Normal] = half;
    const glm::vec3 d = decodedNormal(tilt);
    int compared = 0;
    EXPECT_EQ(compare(scaled, render(scaled), kTolerance, &compared,
                      [&](glm::vec2) { return glm::normalize(glm::vec3(0.5f * d.x, 0.5f * d.y, d.z)); }),
              "")
        << "norm -bm 0.5";
    // A quarter turn of the image turns its x axis to the surface's -v: the tilt's x and y swap.
    Scene turned = planeScene();
    TextureMap quarter = mapOf("/test-made/tilt.png");
    quarter.rotationDeg = 90.0f;
    turned.material().maps[MapSlot::Normal] = quarter;
    EXPECT_EQ(compare(turned, render(turned), kTolerance, &compared,
                      [&](glm::vec2) { return glm::normalize(glm::vec3(d.y, -d.x, d.z)); }),
              "")
        << "norm turned a quarter";
    // A varying map (a different tilt in each texel, each within 45 degrees of +z) against the
    // core's rule, texel by texel.
    renderer->textures().put("/test-made/tilts.png", makeImage(4, 4, 3, [](int x, int y) {
                                 const glm::vec3 v = glm::normalize(glm::vec3(0.25f * float(x) - 0.4f, 0.3f - 0.2f * float(y), 1.0f));
                                 return glm::u8vec4(glm::u8vec3(glm::round((v * 0.5f + 0.5f) * 255.0f)), 255);
                             }));
    Scene varying = planeScene();
    varying.material().maps[MapSlot::Normal] = mapOf("/test-made/tilts.png");
    // Bilinear weights of 8 bits (llvmpipe) between texels 0.2 apart tilt the normal by up to
    // 0.001 against the reference, which the highlight's power of 24 makes up to 5 levels.
    EXPECT_EQ(compare(varying, render(varying), 5, &compared), "") << "a varying normal map";
    varying.view = DebugView::Diffuse;
    EXPECT_EQ(compare(varying, render(varying), kTolerance, &compared), "") << "a varying normal map, diffuse";
}

TEST_P(Textured, ABumpMapTiltsTheNormalByItsSlopeTimesBm) {
    // Heights rising 30 levels a texel along u: the slope by central differences is 30/255 a
    // texel; with -bm 2 the normal is normalize((0,0,1) - 2 (30/255) T) away from the edges.
    renderer->textures().put("/test-made/ramp.png", makeImage(8, 8, 1, [](int x, int) {
                                 const auto h = static_cast<std::uint8_t>(20 + 30 * x);
                                 return glm::u8vec4(h, h, h, 255);
                             }));
    Scene scene = planeScene();
    TextureMap bump = mapOf("/test-made/ramp.png");
    bump.bumpMultiplier = 2.0f;
    bump.clamp = true;
    scene.material().maps[MapSlot::Bump] = bump;
    const Image image = render(scene);
    int compared = 0;
    EXPECT_EQ(compare(scene, image, kTolerance, &compared), "") << "against the core's rule everywhere";
    // The analytic normal where every texel read has both neighbours inside the ramp.
    const glm::vec3 analytic = glm::normalize(glm::vec3(-2.0f * 30.0f / 255.0f, 0.0f, 1.0f));
    const std::string inside = compare(scene, image, kTolerance, &compared, [&](glm::vec2 uv) {
        return uv.x > 2.0f / 8.0f && uv.x < 6.0f / 8.0f ? analytic
                                                       : perturbedNormal(scene.material(), {0, 0, 1}, {1, 0, 0, 1}, uv,
                                                                         renderer->textures(), TextureFilter::Bilinear);
    });
    EXPECT_EQ(inside, "") << "the analytic slope";
    // Heights along v tilt along the bitangent; a flat height map tilts nothing.
    Scene flat = planeScene();
    renderer->textures().put("/test-made/flat.png", makeImage(4, 4, 1, [](int, int) { return glm::u8vec4(90, 90, 90, 255); }));
    flat.material().maps[MapSlot::Bump] = mapOf("/test-made/flat.png");
    Scene plain = planeScene();
    const Image flatImage = render(flat), plainImage = render(plain);
    int worst = 0;
    for (std::size_t i = 0; i < flatImage.rgb.size(); ++i) worst = std::max(worst, std::abs(int(flatImage.rgb[i]) - int(plainImage.rgb[i])));
    EXPECT_LE(worst, 1) << "a flat bump map (one level: the G-buffer's normal is rounded once more)";
    EXPECT_NE(image.rgb, render(plain).rgb);
}

TEST_P(Textured, AMapBumpHoldingANormalMapIsDrawnAsOneAndSaysSo) {
    renderer->textures().put("/test-made/tilt.png", constantNormalMap({0.45f, -0.3f, 0.84f}));
    Scene asBump = planeScene(), asNorm = planeScene();
    asBump.material().maps[MapSlot::Bump] = mapOf("/test-made/tilt.png");
    asNorm.material().maps[MapSlot::Normal] = mapOf("/test-made/tilt.png");
    renderer->takeNotes();
    EXPECT_EQ(render(asBump).rgb, render(asNorm).rgb);
    const std::vector<std::string> notes = renderer->takeNotes();
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("holds a normal map"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("drawn as norm"), std::string::npos) << notes[0];
    EXPECT_TRUE(renderer->takeTextureProblems().empty()) << "a note, not a warning";
    render(asBump);
    EXPECT_TRUE(renderer->takeNotes().empty()) << "said once";
}

TEST_P(Textured, TheTexcoordsAndMapViewsShowWhatTheReferenceSays) {
    renderer->textures().put("/test-made/tilts.png", makeImage(4, 4, 3, [](int x, int y) {
                                 const glm::vec3 v = glm::normalize(glm::vec3(0.25f * float(x) - 0.4f, 0.3f - 0.2f * float(y), 1.0f));
                                 return glm::u8vec4(glm::u8vec3(glm::round((v * 0.5f + 0.5f) * 255.0f)), 255);
                             }));
    renderer->textures().put("/test-made/heights.png", makeImage(4, 4, 1, [](int x, int y) {
                                 return glm::u8vec4(glm::u8vec3(static_cast<std::uint8_t>(30 + 50 * x + 5 * y)), 255);
                             }));
    Scene scene = planeScene();
    for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Diffuse, MapSlot::Specular, MapSlot::Shininess, MapSlot::Dissolve})
        scene.material().maps[slot] = mapOf(kChecker);
    TextureMap scaled = mapOf(kChecker);
    scaled.scale = {1.5f, 2.0f};
    scene.material().maps[MapSlot::Diffuse] = scaled;
    scene.material().maps[MapSlot::Bump] = mapOf("/test-made/heights.png");
    scene.material().maps[MapSlot::Normal] = mapOf("/test-made/tilts.png");
    for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb}) {
        scene.output = output;
        for (int v = static_cast<int>(DebugView::TexCoords); v < kDebugViewCount; ++v) {
            scene.view = static_cast<DebugView>(v);
            int compared = 0;
            EXPECT_EQ(compareWith(scene, render(scene), kTolerance, &compared,
                                  [&](glm::vec3, glm::vec2 uv) -> std::optional<glm::vec3> {
                                      return mapViewColour(scene.view, output, scene.material(), uv, true, renderer->textures(),
                                                           TextureFilter::Bilinear);
                                  }),
                      "")
                << toString(scene.view) << " " << toString(output);
            EXPECT_GT(compared, kSize * kSize / 2);
        }
    }
    // Without a map in the slot, its view shows what no map means: white, a height of 0, the flat normal.
    Scene bare = planeScene();
    for (const auto& [view, colour] : {std::pair{DebugView::MapKd, glm::u8vec3(255)}, std::pair{DebugView::MapBump, glm::u8vec3(0)},
                                       std::pair{DebugView::MapNorm, glm::u8vec3(128, 128, 255)}}) {
        bare.view = view;
        const Image image = render(bare);
        const glm::u8vec3 centre(image.pixel(kSize / 2, kSize / 2)[0], image.pixel(kSize / 2, kSize / 2)[1],
                                 image.pixel(kSize / 2, kSize / 2)[2]);
        EXPECT_LE(glm::length(glm::vec3(centre) - glm::vec3(colour)), 1.0f) << toString(view);
    }
    // Coordinates past 1 repeat their colours: a plane whose texture coordinates run to 2.5.
    MeshData tiled = makePrimitive(Primitive::Plane);
    for (Vertex& v : tiled.vertices) v.uv *= 2.5f;
    renderer->setMesh(tiled, glm::mat4(1.0f));
    bare.view = DebugView::TexCoords;
    const Image image = render(bare);
    int worst = 0;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const glm::vec3 hit = hitAt(bare, px, py);
            const glm::vec2 uv = (glm::vec2(hit) + 1.0f) * 0.5f * 2.5f;
            // Away from the seams, where a pixel's centre and its neighbours' straddle a whole number.
            if (std::abs(hit.x) > 0.97f || std::abs(hit.y) > 0.97f || glm::any(glm::lessThan(glm::abs(uv - glm::round(uv)), glm::vec2(0.03f))))
                continue;
            for (int c = 0; c < 2; ++c)
                worst = std::max(worst, std::abs(int(image.pixel(px, py)[c]) - int(std::lround(glm::fract(uv[c]) * 255.0f))));
        }
    EXPECT_LE(worst, 2) << "texcoords past 1";
}

TEST_P(Textured, GouraudMultipliesTheInterpolatedLightByTheMapsPerFragment) {
    // Gouraud with maps: the light sums are evaluated at the vertices and interpolated, and the
    // maps' colours multiply them per fragment (fixed-function GL's modulate), so the reference
    // is the Gouraud one with the material the maps make at the fragment. The plane's triangles:
    // (-1,-1) (1,-1) (1,1) below the diagonal, (-1,-1) (1,1) (-1,1) above it.
    Scene scene = planeScene();
    scene.shading = ShadingModel::Gouraud;
    for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Diffuse, MapSlot::Specular}) scene.material().maps[slot] = mapOf(kChecker);
    const Image image = render(scene);
    int compared = 0;
    EXPECT_EQ(compareWith(scene, image, kTolerance, &compared,
                          [&](glm::vec3 hit, glm::vec2 uv) -> std::optional<glm::vec3> {
                              if (std::abs(hit.x - hit.y) < 0.04f) return std::nullopt; // the diagonal between the triangles
                              const bool below = hit.y < hit.x;
                              const std::array<glm::vec3, 3> P =
                                  below ? std::array<glm::vec3, 3>{glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0)}
                                        : std::array<glm::vec3, 3>{glm::vec3(-1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)};
                              // Barycentric weights in the plane (the GPU's perspective-correct interpolation).
                              const glm::vec2 a(P[0]), b(P[1]), c(P[2]), p(hit);
                              const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
                              const float wb = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / area;
                              const float wc = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / area;
                              const Material m = materialAt(scene.material(), uv, renderer->textures(), TextureFilter::Bilinear);
                              const glm::vec3 N(0, 0, 1);
                              return shadeGouraudReference(scene, m, P, {N, N, N}, {1.0f - wb - wc, wb, wc}, scene.camera.eye);
                          }),
              "");
    EXPECT_GT(compared, kSize * kSize / 2);
    // And it is not the per-fragment image: the near light's highlight falls between vertices.
    Scene phong = scene;
    phong.shading = ShadingModel::Phong;
    EXPECT_NE(render(phong).rgb, image.rgb);
}

TEST_P(Textured, AMappedNormalTurnedAwayFromTheViewerIsLitAsItIsNotTurnedAround) {
    // A normal map tilted almost into the plane, along +u: where the viewer sees the plane from
    // the -x side, the mapped normal faces away from it (a bump's rim). Lighting is two-sided by
    // the side of the surface the viewer sees, not by the mapped normal's own direction, so those
    // pixels are lit with that normal as it is (darker), not turned around and lit from behind.
    const glm::vec3 tilt(0.97f, 0.0f, 0.25f);
    renderer->textures().put("/test-made/grazing.png", constantNormalMap(tilt));
    Scene scene = planeScene();
    scene.camera.eye = {-1.2f, 0.0f, 0.9f}; // looking across the plane from -x
    scene.material().maps[MapSlot::Normal] = mapOf("/test-made/grazing.png");
    const Image image = render(scene);
    const glm::vec3 N = decodedNormal(tilt);
    int away = 0;
    EXPECT_EQ(compareWith(scene, image, kTolerance, &away,
                          [&](glm::vec3 hit, glm::vec2) -> std::optional<glm::vec3> {
                              const glm::vec3 V = glm::normalize(scene.camera.eye - hit);
                              if (glm::dot(N, V) > -0.05f) return std::nullopt; // only where the mapped normal faces away
                              LightingTerms terms;
                              terms.ambient = scene.material().ka * scene.material().Oa * scene.ambient;
                              for (const Light& light : scene.lights) {
                                  const LightTerms t = evaluateLight(scene, scene.material(), light, hit, N, V);
                                  terms.diffuse += t.diffuse, terms.specular += t.specular;
                              }
                              return encodeOutput(scene.output, terms.sum());
                          }),
              "");
    EXPECT_GT(away, kSize * kSize / 10) << "the view has pixels where the mapped normal faces away";
}

INSTANTIATE_TEST_SUITE_P(Paths, Textured,
                         ::testing::Values(PathParam{0, false}, PathParam{4, false}, PathParam{0, true}),
                         [](const ::testing::TestParamInfo<PathParam>& p) {
                             return p.param.forward ? "Forward" : p.param.samples ? "ForwardMsaa" : "Deferred";
                         });

TEST_P(Textured, TheProbeGivesTheTextureCoordinatesAndTheInspectorsTermsMatchThePixel) {
    Scene scene = planeScene();
    scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
    scene.material().maps[MapSlot::Shininess] = mapOf(kChecker);
    const Image image = render(scene);
    int agreeing = 0;
    for (const auto& [px, py] : {std::pair{30, 40}, std::pair{50, 50}, std::pair{70, 25}, std::pair{20, 75}}) {
        const auto probe = renderer->probe(scene, kSize, kSize, px, kSize - 1 - py);
        ASSERT_TRUE(probe);
        ASSERT_TRUE(probe->texcoords) << "a textured part's probe has its texture coordinates";
        const glm::vec3 hit = hitAt(scene, px, py);
        EXPECT_NEAR(probe->texcoords->first.x, (hit.x + 1.0f) * 0.5f, 2e-3f);
        EXPECT_NEAR(probe->texcoords->first.y, (hit.y + 1.0f) * 0.5f, 2e-3f);
        const PointInspection r = inspectPoint(scene, kDefaultMaterialId, probe->position, probe->normal, probe->texcoords,
                                               &renderer->textures());
        ASSERT_EQ(r.maps.size(), 2u);
        EXPECT_EQ(r.maps[0].slot, MapSlot::Diffuse);
        const std::array<int, 3> expected = toEightBit(r.shown);
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(expected[static_cast<std::size_t>(c)] - int(image.pixel(px, py)[c])));
        EXPECT_LE(worst, kTolerance) << "pixel (" << px << "," << py << ")";
        agreeing += worst <= kTolerance;
        const Json j = inspectionJson(px, py, &r, "plane", image.pixel(px, py));
        EXPECT_TRUE(j.contains("texcoords"));
        EXPECT_TRUE(j["maps"].contains("map_Kd"));
        EXPECT_TRUE(j["maps"].contains("map_Ns"));
    }
    EXPECT_EQ(agreeing, 4);
    // Without maps drawn (the window's toggle), no texture coordinates.
    const auto plain = renderer->probe(scene, kSize, kSize, 50, 50, false);
    ASSERT_TRUE(plain);
    EXPECT_FALSE(plain->texcoords);
}

namespace {

// Two parts facing the camera: "back" at z = -0.5 and "front" at z = 0.5, each 2 x 2 with the
// plane's texture coordinates, drawn with the materials of those names.
MeshData twoQuads() {
    MeshData mesh;
    for (const float z : {-0.5f, 0.5f}) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back({{-1, -1, z}, {0, 0, 1}, {0, 0}});
        mesh.vertices.push_back({{1, -1, z}, {0, 0, 1}, {1, 0}});
        mesh.vertices.push_back({{1, 1, z}, {0, 0, 1}, {1, 1}});
        mesh.vertices.push_back({{-1, 1, z}, {0, 0, 1}, {0, 1}});
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    mesh.parts = {MeshPart{"back", "back", 0, 6}, MeshPart{"front", "front", 6, 6}};
    mesh.hasTexCoords = true;
    mesh.bounds = computeBounds(mesh.vertices);
    return mesh;
}

// The two quads seen head on: "back" (green) at z -0.5 behind "front" (red) at z 0.5.
Scene twoQuadsScene() {
    Scene scene = planeScene();
    scene.camera.eye = {0.0f, 0.0f, 3.0f};
    Material back = scene.material(), front = scene.material();
    back.Od = {0.1f, 0.9f, 0.2f};
    front.Od = {0.9f, 0.1f, 0.3f};
    scene.materials.emplace("back", back);
    scene.materials.emplace("front", front);
    return scene;
}

} // namespace

TEST_P(Textured, ABlendedPartInFrontOfAnOpaqueOneMixesByItsOpacity) {
    renderer->setMesh(twoQuads(), glm::mat4(1.0f));
    Scene scene = twoQuadsScene();
    const Material& back = scene.materials.at("back");
    Material& front = scene.materials.at("front");
    front.d = 0.4f;
    const Image image = render(scene);
    // In the middle both quads cover the pixel: 0.4 front over 0.6 back (linear output, so the
    // blend in the target is the blend of the encoded colours, as the GL does it).
    int compared = 0, worst = 0;
    for (int py = kSize / 3; py < 2 * kSize / 3; py += 3)
        for (int px = kSize / 3; px < 2 * kSize / 3; px += 3) {
            const glm::vec3 eye = scene.camera.eye;
            const glm::vec3 hitFront = hitAt(scene, px, py); // z = 0 plane: move to each quad's depth
            const glm::vec3 dir = glm::normalize(hitFront - eye);
            const glm::vec3 atBack = eye + dir * ((-0.5f - eye.z) / dir.z), atFront = eye + dir * ((0.5f - eye.z) / dir.z);
            const glm::vec3 expected = (0.4f * shadeReference(scene, front, atFront, {0, 0, 1}, eye) +
                                        0.6f * shadeReference(scene, back, atBack, {0, 0, 1}, eye)) *
                                       255.0f;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(image.pixel(px, py)[c]) - int(std::lround(expected[c]))));
            ++compared;
        }
    EXPECT_GT(compared, 50);
    EXPECT_LE(worst, kTolerance) << "the blend differs from the reference's";
    // Opaque again (d 1): the front quad alone.
    scene.materials["front"].d = 1.0f;
    const Image opaque = render(scene);
    EXPECT_NE(opaque.rgb, image.rgb);
    const glm::vec3 eye = scene.camera.eye;
    const glm::vec3 dir = glm::normalize(hitAt(scene, kSize / 2, kSize / 2) - eye);
    const glm::vec3 frontOnly = shadeReference(scene, scene.materials["front"], eye + dir * ((0.5f - eye.z) / dir.z), {0, 0, 1}, eye) * 255.0f;
    EXPECT_NEAR(opaque.pixel(kSize / 2, kSize / 2)[0], frontOnly.r, kTolerance);
}

TEST_P(Textured, AGreyMapDIsBlendedAndABinaryOneIsACutOut) {
    renderer->setMesh(twoQuads(), glm::mat4(1.0f));
    renderer->textures().put("/test-made/half.png", makeImage(1, 1, 1, [](int, int) { return glm::u8vec4(128, 128, 128, 255); }));
    renderer->textures().put("/test-made/holes.png", makeImage(2, 1, 1, [](int x, int) {
                                 const std::uint8_t v = x == 0 ? 0 : 255;
                                 return glm::u8vec4(v, v, v, 255);
                             }));
    Scene scene = twoQuadsScene();
    const Material& back = scene.materials.at("back");
    Material& front = scene.materials.at("front");
    front.maps[MapSlot::Dissolve] = mapOf("/test-made/half.png");
    const Image grey = render(scene);
    const glm::vec3 eye = scene.camera.eye;
    const glm::vec3 dir = glm::normalize(hitAt(scene, kSize / 2, kSize / 2) - eye);
    const glm::vec3 atBack = eye + dir * ((-0.5f - eye.z) / dir.z), atFront = eye + dir * ((0.5f - eye.z) / dir.z);
    const float a = 128.0f / 255.0f;
    const glm::vec3 mixed = (a * shadeReference(scene, front, atFront, {0, 0, 1}, eye) +
                             (1.0f - a) * shadeReference(scene, back, atBack, {0, 0, 1}, eye)) * 255.0f;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(grey.pixel(kSize / 2, kSize / 2)[c], mixed[c], kTolerance) << "channel " << c;
    // Only 0 and 1: a cut-out, so where it is 1 the front is opaque, where 0 the back shows whole.
    scene.materials["front"].maps[MapSlot::Dissolve] = mapOf("/test-made/holes.png");
    scene.materials["front"].maps[MapSlot::Dissolve]->clamp = true;
    const Image cut = render(scene);
    const auto at = [&](int px) {
        const glm::vec3 d = glm::normalize(hitAt(scene, px, kSize / 2) - eye);
        return std::pair{eye + d * ((-0.5f - eye.z) / d.z), eye + d * ((0.5f - eye.z) / d.z)};
    };
    const auto [leftBack, leftFront] = at(kSize / 2 - 8);
    const auto [rightBack, rightFront] = at(kSize / 2 + 8);
    (void)leftFront, (void)rightBack;
    const glm::vec3 showsBack = shadeReference(scene, back, leftBack, {0, 0, 1}, eye) * 255.0f;
    const glm::vec3 showsFront = shadeReference(scene, front, rightFront, {0, 0, 1}, eye) * 255.0f;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(cut.pixel(kSize / 2 - 8, kSize / 2)[c], showsBack[c], kTolerance) << "the hole shows the back, channel " << c;
        EXPECT_NEAR(cut.pixel(kSize / 2 + 8, kSize / 2)[c], showsFront[c], kTolerance) << "the solid half is opaque, channel " << c;
    }
}

// An alpha cutoff (glTF alphaMode MASK): the part is opaque where d map_d reaches the cutoff and
// not drawn (nor picked) where it does not, whatever values map_d holds between 0 and 1; without
// a map_d the whole part is drawn or not by d alone. A cutoff of 0 blends as before.
TEST_P(Textured, AnAlphaCutoffDrawsOpaqueWhereDTimesMapDReachesItAndNothingElsewhere) {
    renderer->setMesh(twoQuads(), glm::mat4(1.0f));
    // Texel values 64 and 192 (left, right): with d 0.8, d map_d is 0.2 and 0.6.
    renderer->textures().put("/test-made/quarters.png", makeImage(2, 1, 1, [](int x, int) {
                                 const std::uint8_t v = x == 0 ? 64 : 192;
                                 return glm::u8vec4(v, v, v, 255);
                             }));
    Scene scene = twoQuadsScene();
    const Material& back = scene.materials.at("back");
    Material& front = scene.materials.at("front");
    front.d = 0.8f;
    front.alphaCutoff = 0.4f;
    front.maps[MapSlot::Dissolve] = mapOf("/test-made/quarters.png");
    front.maps[MapSlot::Dissolve]->clamp = true;
    const glm::vec3 eye = scene.camera.eye;
    const auto at = [&](int px, float z) {
        const glm::vec3 d = glm::normalize(hitAt(scene, px, kSize / 2) - eye);
        return eye + d * ((z - eye.z) / d.z);
    };
    // Pixels where the front quad's texture coordinate is past its texel's centre (u 0.22 and 0.78).
    const int left = kSize / 2 - 15, right = kSize / 2 + 15;
    const glm::vec3 backOnLeft = shadeReference(scene, back, at(left, -0.5f), {0, 0, 1}, eye) * 255.0f;
    const glm::vec3 frontOnRight = shadeReference(scene, front, at(right, 0.5f), {0, 0, 1}, eye) * 255.0f;
    const glm::vec3 backOnRight = shadeReference(scene, back, at(right, -0.5f), {0, 0, 1}, eye) * 255.0f;
    const Image masked = render(scene);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(masked.pixel(left, kSize / 2)[c], backOnLeft[c], kTolerance) << "0.2 is under the cutoff: the back shows, channel " << c;
        EXPECT_NEAR(masked.pixel(right, kSize / 2)[c], frontOnRight[c], kTolerance) << "0.6 reaches it: the front, opaque, channel " << c;
    }
    const int frontPart = 1, backPart = 0;
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, left, kSize / 2), backPart) << "a click through the cut picks the back";
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, right, kSize / 2), frontPart);

    // Over 0.6 the right half goes too; at 0 the front is blended by d map_d again.
    scene.materials["front"].alphaCutoff = 0.7f;
    const Image higher = render(scene);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(higher.pixel(right, kSize / 2)[c], backOnRight[c], kTolerance) << "channel " << c;
    scene.materials["front"].alphaCutoff = 0.0f;
    const Image blended = render(scene);
    const glm::vec3 mixed = 0.6f * frontOnRight + 0.4f * backOnRight;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(blended.pixel(right, kSize / 2)[c], mixed[c], kTolerance + 1) << "channel " << c;

    // No map_d: d alone against the cutoff, over the whole part.
    scene.materials["front"].maps[MapSlot::Dissolve].reset();
    scene.materials["front"].alphaCutoff = 0.9f;
    const Image hidden = render(scene);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(hidden.pixel(right, kSize / 2)[c], backOnRight[c], kTolerance) << "channel " << c;
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, right, kSize / 2), backPart) << "a part not drawn is not picked";
    scene.materials["front"].alphaCutoff = 0.5f;
    const Image whole = render(scene);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(whole.pixel(right, kSize / 2)[c], frontOnRight[c], kTolerance) << "channel " << c;
}

// The vertex colours' alpha (glTF COLOR_0 under BLEND and MASK) is part of the opacity: a part
// whose alpha is below 1 is blended by d map_d alpha though d is 1, and with an alpha cutoff it is
// cut where d map_d alpha is below the cutoff. The front quad's alpha runs from 0.2 at its left
// edge to 1 at its right.
TEST_P(Textured, TheVertexColoursAlphaIsPartOfTheOpacity) {
    MeshData mesh = twoQuads();
    mesh.colours.assign(mesh.vertices.size(), glm::vec4(1.0f));
    for (std::size_t v = 4; v < 8; ++v) mesh.colours[v].a = mesh.vertices[v].position.x < 0.0f ? 0.2f : 1.0f;
    renderer->setMesh(mesh, glm::mat4(1.0f));
    Scene scene = twoQuadsScene();
    const Material& back = scene.materials.at("back");
    Material& front = scene.materials.at("front");
    const glm::vec3 eye = scene.camera.eye;
    const auto at = [&](int px, float z) {
        const glm::vec3 d = glm::normalize(hitAt(scene, px, kSize / 2) - eye);
        return eye + d * ((z - eye.z) / d.z);
    };
    const int left = kSize / 2 - 15, right = kSize / 2 + 15;
    const auto alphaAt = [&](int px) { return 0.2f + 0.8f * (at(px, 0.5f).x + 1.0f) * 0.5f; };
    const auto frontAt = [&](int px) { return shadeReference(scene, front, at(px, 0.5f), {0, 0, 1}, eye) * 255.0f; };
    const auto backAt = [&](int px) { return shadeReference(scene, back, at(px, -0.5f), {0, 0, 1}, eye) * 255.0f; };
    const Image blended = render(scene);
    for (const int px : {left, right}) {
        const glm::vec3 mixed = alphaAt(px) * frontAt(px) + (1.0f - alphaAt(px)) * backAt(px);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(blended.pixel(px, kSize / 2)[c], mixed[c], kTolerance + 1) << "alpha " << alphaAt(px) << ", channel " << c;
    }
    scene.materials["front"].alphaCutoff = 0.5f;
    const Image cut = render(scene);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(cut.pixel(left, kSize / 2)[c], backAt(left)[c], kTolerance) << "alpha " << alphaAt(left) << ": cut, channel " << c;
        EXPECT_NEAR(cut.pixel(right, kSize / 2)[c], frontAt(right)[c], kTolerance) << "alpha " << alphaAt(right) << ": opaque, channel " << c;
    }
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, left, kSize / 2), 0) << "a click through the cut picks the back";
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, right, kSize / 2), 1);
}

// glTF's metallicRoughnessTexture as map_Pm (B) and map_Pr (G): the Khronos conversion per texel,
// against the reference's materialAt, with and without energy normalisation (whose specular scale
// follows each texel's own n) and in Blinn-Phong. The image's texels run from dielectric (B 20)
// to nearly all metal (B 250) and from rough to smooth (G 230 down to 80, n 5.7 to 1,500).
TEST_P(Textured, TheMetalRoughnessMapsConvertPerTexelAsTheReferenceDoes) {
    Scene base = planeScene();
    Material& m = base.material();
    m.Od = {0.9f, 0.6f, 0.2f}; // the base colour, gold-ish
    m.kd = 1.0f;
    m.Os = glm::vec3(1.0f); // F0 0.04, the dielectric's
    m.ks = 0.04f;
    m.Oa = m.Od;
    m.ka = 1.0f;
    TextureMap metalness = mapOf(kChecker), roughness = mapOf(kChecker);
    metalness.channel = MapChannel::Blue;
    roughness.channel = MapChannel::Green;
    roughness.gain = 0.9f;
    m.maps[MapSlot::Metalness] = metalness;
    m.maps[MapSlot::Roughness] = roughness;
    m.maps[MapSlot::Diffuse] = mapOf(kChecker); // a metal's highlight takes the texture's colour too
    for (const bool normalised : {false, true}) {
        for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
            for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular}) {
                Scene scene = base;
                scene.normalizeEnergy = normalised;
                scene.shading = shading;
                scene.view = view;
                int compared = 0;
                EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared), "")
                    << (normalised ? "normalised, " : "") << toString(shading) << ", view " << toString(view);
                EXPECT_GT(compared, kSize * kSize / 2);
            }
        }
    }
    // The maps matter: without them the material is one dielectric with the material's n.
    Scene plain = base;
    plain.material().maps[MapSlot::Metalness].reset();
    plain.material().maps[MapSlot::Roughness].reset();
    EXPECT_NE(render(plain).rgb, render(base).rgb);
    // And so does each alone, and the reference agrees with each alone.
    for (const MapSlot slot : {MapSlot::Metalness, MapSlot::Roughness}) {
        Scene one = base;
        one.material().maps[slot == MapSlot::Metalness ? MapSlot::Roughness : MapSlot::Metalness].reset();
        const Image image = render(one);
        EXPECT_NE(image.rgb, render(plain).rgb) << mapSlotInfo(slot).key;
        int compared = 0;
        EXPECT_EQ(compare(one, image, kTolerance, &compared), "") << mapSlotInfo(slot).key << " alone";
    }
}

// A roughness near 0 is a shininess of hundreds of thousands, past what a half float holds: the
// G-buffer carries the roughness, and n is made where it is used. Normalised, the lobe's peak grows
// with n, so the centre pixel, where a directional light's mirror direction meets the eye, is as
// bright as n = 408,000 makes it (an n held at 65,504 would be a sixth of that). The rest of the
// image against the reference: TheMetalRoughnessMapsConvertPerTexelAsTheReferenceDoes.
TEST_P(Textured, ASmoothTexelsShininessKeepsItsWholeRange) {
    renderer->textures().put("/test-made/smooth.png", makeImage(2, 2, 3, [](int, int) { return glm::u8vec4(0, 12, 0, 255); }));
    Scene scene = planeScene();
    scene.view = DebugView::Specular;
    scene.normalizeEnergy = true;
    const glm::vec3 V = glm::normalize(scene.camera.eye - hitAt(scene, kSize / 2, kSize / 2));
    Light sun("sun");
    sun.kind = LightKind::Directional;
    sun.direction = -(2.0f * V.z * glm::vec3(0, 0, 1) - V); // from the light: -L, L the mirror of V
    const float n = shininessFromRoughness(12.0f / 255.0f); // r = 12/255: n = 2 / r^4 - 2
    ASSERT_GT(n, 400000.0f);
    sun.ls = glm::vec3(0.85f * 2.0f * 3.14159265f / ((n + 2.0f) * scene.material().ks)); // a peak of about 0.85
    scene.lights = {sun};
    TextureMap roughness = mapOf("/test-made/smooth.png");
    roughness.channel = MapChannel::Green;
    scene.material().maps[MapSlot::Roughness] = roughness;
    const Image image = render(scene);
    const Material at = materialAt(scene.material(), {0.5f, 0.5f}, renderer->textures(), TextureFilter::Bilinear);
    EXPECT_NEAR(at.n, n, 1.0f);
    const glm::vec3 peak = shadeReference(scene, at, hitAt(scene, kSize / 2, kSize / 2), {0, 0, 1}, scene.camera.eye) * 255.0f;
    ASSERT_GT(peak.r, 200.0f);
    // So narrow a lobe (half its height 0.1 degrees off the mirror direction) turns a thousandth of
    // a radian between the GPU's fragment and the reference's ray into a tenth of its height.
    EXPECT_NEAR(image.pixel(kSize / 2, kSize / 2)[0], peak.r, 0.15f * peak.r);
}

// Vertex colours (glTF's COLOR_0) multiply Od and Oa as map_Kd and map_Ka do, in every path,
// with or without maps, and not Os; interpolated across each triangle.
TEST_P(Textured, VertexColoursMultiplyTheSurfaceColoursAsTheReferenceSays) {
    const glm::vec4 tint(0.2f, 0.9f, 0.5f, 1.0f);
    MeshData plane = makePrimitive(Primitive::Plane);
    plane.colours.assign(plane.vertices.size(), tint);
    renderer->setMesh(plane, glm::mat4(1.0f));
    for (const bool withMap : {false, true}) {
        Scene scene = planeScene();
        if (withMap) scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
        Scene tinted = scene; // the reference's material: Od and Oa times the colour
        tinted.material().Od *= glm::vec3(tint);
        tinted.material().Oa *= glm::vec3(tint);
        const Image image = render(scene);
        int compared = 0;
        EXPECT_EQ(compareWith(scene, image, kTolerance, &compared,
                              [&](glm::vec3 hit, glm::vec2 uv) -> std::optional<glm::vec3> {
                                  const Material m = materialAt(tinted.material(), uv, renderer->textures(), TextureFilter::Bilinear);
                                  return shadeReference(tinted, m, hit, {0, 0, 1}, scene.camera.eye);
                              }),
                  "")
            << (withMap ? "with map_Kd" : "without maps");
        EXPECT_GT(compared, kSize * kSize / 2);
    }
    // Red on the left edge, green on the right: the left of the image is the redder.
    for (std::size_t i = 0; i < plane.vertices.size(); ++i)
        plane.colours[i] = plane.vertices[i].position.x < 0.0f ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 1, 0, 1);
    renderer->setMesh(plane, glm::mat4(1.0f));
    Scene scene = planeScene();
    scene.view = DebugView::Diffuse;
    const Image image = render(scene);
    const auto left = image.pixel(kSize / 4, kSize / 2), right = image.pixel(3 * kSize / 4, kSize / 2);
    EXPECT_GT(int(left[0]), int(left[1]) + 40) << "left red";
    EXPECT_GT(int(right[1]), int(right[0]) + 40) << "right green";
    // And a mesh without colours drawn by the textured programs (a map) reads white ones.
    renderer->setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
    scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
    int compared = 0;
    EXPECT_EQ(compare(scene, render(scene), kTolerance, &compared), "");
}

// The probe reads the pixel's vertex colour back, and the inspector's reference multiplies it in
// as the renderer does, with and without maps (it was left out: on a vertex-coloured part the
// inspector disagreed with the pixel it named). Each corner of the plane has its own colour.
TEST_P(Textured, TheProbeGivesTheVertexColourAndTheInspectorAgreesWithThePixel) {
    MeshData plane = makePrimitive(Primitive::Plane);
    plane.colours.resize(plane.vertices.size());
    for (std::size_t i = 0; i < plane.vertices.size(); ++i) {
        const glm::vec3 p = plane.vertices[i].position;
        plane.colours[i] = glm::vec4(p.x < 0.0f ? 1.0f : 0.2f, p.y < 0.0f ? 0.9f : 0.3f, 0.5f, 1.0f);
    }
    renderer->setMesh(plane, glm::mat4(1.0f));
    for (const bool withMap : {false, true}) {
        Scene scene = planeScene();
        if (withMap) scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
        const Image image = render(scene);
        for (const auto& [px, py] : {std::pair{30, 40}, std::pair{50, 50}, std::pair{70, 25}, std::pair{20, 75}}) {
            const auto probe = renderer->probe(scene, kSize, kSize, px, kSize - 1 - py);
            ASSERT_TRUE(probe);
            ASSERT_TRUE(probe->vertexColour) << "a model with vertex colours gives the pixel's";
            const glm::vec2 uv = (glm::vec2(hitAt(scene, px, py)) + 1.0f) * 0.5f; // the corners' colours, bilinearly
            const glm::vec3 colour(glm::mix(1.0f, 0.2f, uv.x), glm::mix(0.9f, 0.3f, uv.y), 0.5f);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR((*probe->vertexColour)[c], colour[c], 4e-3f) << "channel " << c;
            const PointInspection r = inspectPoint(scene, kDefaultMaterialId, probe->position, probe->normal, probe->texcoords,
                                                   &renderer->textures(), nullptr, nullptr, probe->vertexColour);
            const std::array<int, 3> expected = toEightBit(r.shown);
            int worst = 0;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(expected[static_cast<std::size_t>(c)] - int(image.pixel(px, py)[c])));
            EXPECT_LE(worst, kTolerance) << "pixel (" << px << "," << py << ")" << (withMap ? " with map_Kd" : "");
            EXPECT_TRUE(inspectionJson(px, py, &r, "plane", image.pixel(px, py)).contains("vertex_colour"));
        }
    }
    renderer->setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
    Scene scene = planeScene();
    scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
    render(scene);
    const auto uncoloured = renderer->probe(scene, kSize, kSize, 50, 50);
    ASSERT_TRUE(uncoloured);
    EXPECT_FALSE(uncoloured->vertexColour) << "a model without vertex colours has none to give";
}

// Emission (Ke map_Ke, our extension of equation (7)): added after the lights in the full view,
// in none of the terms' views, lit by nothing: with no light and no ambient it is the image.
TEST_P(Textured, EmissionIsAddedAfterTheLightsAndLitByNothing) {
    for (const bool lit : {false, true}) {
        for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular}) {
            Scene scene = planeScene();
            if (!lit) {
                scene.lights.clear();
                scene.ambient = glm::vec3(0.0f);
            }
            scene.view = view;
            scene.material().Ke = {0.3f, 0.5f, 0.2f};
            scene.material().maps[MapSlot::Emission] = mapOf(kChecker);
            const Image image = render(scene);
            int compared = 0;
            EXPECT_EQ(compare(scene, image, kTolerance, &compared), "") << (lit ? "lit, " : "dark, ") << toString(view);
            if (!lit && view == DebugView::Full) {
                // The checker's texels times Ke, nothing else: not black.
                int bright = 0;
                for (std::size_t i = 0; i < image.rgb.size(); ++i) bright += image.rgb[i] > 20;
                EXPECT_GT(bright, kSize * kSize / 2) << "the emission shows in the dark";
            }
        }
    }
    // Without maps (the untextured programs, Gouraud's per-vertex one included) too.
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::Gouraud}) {
        Scene scene = planeScene();
        scene.shading = shading;
        scene.material().Ke = {0.6f, 0.1f, 0.3f};
        Scene dark = scene;
        dark.material().Ke = glm::vec3(0.0f);
        const Image withKe = render(scene), without = render(dark);
        const auto centre = withKe.pixel(kSize / 2, kSize / 2), before = without.pixel(kSize / 2, kSize / 2);
        EXPECT_GT(int(centre[0]), int(before[0]) + 30) << toString(shading);
        if (shading == ShadingModel::Phong) {
            int compared = 0;
            EXPECT_EQ(compare(scene, withKe, kTolerance, &compared), "");
        }
    }
}

// An unlit material (KHR_materials_unlit, MTL illum 0) is its colour kd Od times map_Kd and the
// vertex colour, whatever the lights, the ambient light, the environment and Ke are; the terms'
// views show nothing of it. In every path, the untextured and per-vertex programs included.
TEST_P(Textured, AnUnlitMaterialIsItsColourAloneWhateverLightsIt) {
    const auto unlit = [](Scene scene) {
        scene.material().unlit = true;
        scene.material().Ke = {0.4f, 0.0f, 0.0f}; // ignored, as the specification has it
        scene.environment.file = "studio";
        return scene;
    };
    const glm::vec4 tint(0.3f, 0.9f, 0.6f, 1.0f);
    MeshData plane = makePrimitive(Primitive::Plane);
    plane.colours.assign(plane.vertices.size(), tint);
    renderer->setMesh(plane, glm::mat4(1.0f));
    for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular}) {
        Scene scene = unlit(planeScene());
        scene.view = view;
        scene.material().maps[MapSlot::Diffuse] = mapOf(kChecker);
        const Image image = render(scene);
        int compared = 0;
        EXPECT_EQ(compareWith(scene, image, kTolerance, &compared,
                              [&](glm::vec3 hit, glm::vec2 uv) -> std::optional<glm::vec3> {
                                  Material m = materialAt(scene.material(), uv, renderer->textures(), TextureFilter::Bilinear);
                                  m.Od *= glm::vec3(tint);
                                  return shadeReference(scene, m, hit, {0, 0, 1}, scene.camera.eye);
                              }),
                  "")
            << toString(view);
        EXPECT_GT(compared, kSize * kSize / 2);
        if (view == DebugView::Full) {
            // The same image with the lights off and no environment: nothing lights it.
            Scene dark = scene;
            dark.lights.clear();
            dark.ambient = glm::vec3(0.0f);
            dark.environment.file.clear();
            EXPECT_EQ(render(dark).rgb, image.rgb) << "an unlit material is lit by nothing";
            const auto centre = image.pixel(kSize / 2, kSize / 2);
            EXPECT_GT(int(centre[1]), 40) << "not black";
        }
    }
    // Untextured, per fragment and per vertex: kd Od alone.
    renderer->setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::Gouraud}) {
        Scene scene = unlit(planeScene());
        scene.shading = shading;
        scene.environment.file.clear();
        const Image image = render(scene);
        const glm::vec3 expected = displayLight(scene, scene.material().kd * scene.material().Od);
        const auto centre = image.pixel(kSize / 2, kSize / 2);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(int(centre[static_cast<std::size_t>(c)]), int(std::lround(255.0f * expected[c])), 1) << toString(shading) << " channel " << c;
    }
}

// The occlusion map (glTF's occlusionTexture) darkens the indirect light only: the ambient term
// and the environment's diffuse light, never a light's diffuse or specular.
TEST_P(Textured, OcclusionDarkensTheAmbientAndTheEnvironmentsDiffuseLightOnly) {
    renderer->textures().put("/test-made/half.png", makeImage(2, 2, 1, [](int, int) { return glm::u8vec4(128, 128, 128, 255); }));
    const auto occluded = [&](Scene scene) {
        TextureMap map = mapOf("/test-made/half.png");
        scene.material().maps[MapSlot::Occlusion] = map;
        return scene;
    };
    // Lights and ambient: the ambient view halves, the diffuse and specular views do not change.
    for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular}) {
        Scene scene = planeScene();
        scene.view = view;
        const Scene withMap = occluded(scene);
        int compared = 0;
        const Image image = render(withMap);
        EXPECT_EQ(compare(withMap, image, kTolerance, &compared), "") << toString(view);
        if (view == DebugView::Diffuse || view == DebugView::Specular) {
            // (The textured programs' normal is rounded apart from the plain ones' by a level.)
            const Image plain = render(scene);
            int worst = 0;
            for (std::size_t i = 0; i < image.rgb.size(); ++i) worst = std::max(worst, std::abs(int(image.rgb[i]) - int(plain.rgb[i])));
            EXPECT_LE(worst, 1) << toString(view) << ": the lights' terms are not occluded";
        }
    }
    Scene ambient = planeScene();
    ambient.view = DebugView::Ambient;
    const int open = render(ambient).pixel(kSize / 2, kSize / 2)[0], half = render(occluded(ambient)).pixel(kSize / 2, kSize / 2)[0];
    EXPECT_NEAR(static_cast<float>(half), static_cast<float>(open) * 128.0f / 255.0f, 1.5f);
    // Under an environment alone (no light, no ambient), linear output: the diffuse view is the
    // environment's diffuse light, halved; its specular view is not.
    Scene lit = planeScene();
    lit.lights.clear();
    lit.ambient = glm::vec3(0.0f);
    lit.environment.file = "studio";
    lit.output = OutputEncoding::Linear;
    lit.toneMap = ToneMap::None;
    for (const DebugView view : {DebugView::Diffuse, DebugView::Specular}) {
        lit.view = view;
        const Image a = render(lit), b = render(occluded(lit));
        const int before = a.pixel(kSize / 2, kSize / 2)[0], after = b.pixel(kSize / 2, kSize / 2)[0];
        ASSERT_GT(before, 20) << toString(view);
        if (view == DebugView::Diffuse) {
            EXPECT_NEAR(static_cast<float>(after), static_cast<float>(before) * 128.0f / 255.0f, 1.5f);
        } else {
            EXPECT_EQ(a.rgb, b.rgb) << "the environment's specular light is not occluded";
        }
    }
}
