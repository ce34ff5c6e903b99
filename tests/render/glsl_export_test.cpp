// The exported GLSL shader (glsl_export.h) compiled in a real GL context and drawn: a plane facing
// the camera lit by two point lights gives what the CPU reference says at every pixel, for each
// shading model, output encoding, energy setting and attenuation mode. So the file a user copies
// computes equation (7), not merely compiles (glslangValidator checks that in tests/cli).
#include "gl_test.h"
#include "plane_scene.h"
#include "gpu_mesh.h"
#include "image.h"
#include "offscreen_target.h"
#include "shader_program.h"

#include "phong/core/glsl_export.h"
#include "phong/core/mesh.h"
#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <sstream>

using namespace phong;

namespace {

constexpr int kSize = 96;

// The vertex stage a user pairs it with: eye-space position, the normal through the normal matrix.
const char* const kVertexStage = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
out vec3 vPositionEye;
out vec3 vNormalEye;
void main() {
    vec4 p = uModelView * vec4(aPosition, 1.0);
    vPositionEye = p.xyz;
    vNormalEye = uNormalMatrix * aNormal;
    gl_Position = uProjection * p;
}
)";

// The lit plane, its material translucent (the exported shader writes d as the output's alpha).
Scene planeScene() {
    Scene s = test::litPlaneScene();
    s.material().name = "Exported";
    s.material().d = 0.8f;
    return s;
}

class GlslExport : public phong::test::GlTest {
protected:
    // Draws the plane with the exported program, its uniforms set as the shader's comments say.
    Image draw(const Scene& scene) {
        const std::string fragment = materialToGlsl(scene.material(), scene);
        ShaderProgram program("exported program", kVertexStage, fragment, {"user.vert"}, {"exported.frag"});
        OffscreenTarget target(kSize, kSize);
        target.bind();
        glViewport(0, 0, kSize, kSize);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        program.use();
        const glm::mat4 view = scene.camera.view(), projection = scene.camera.projection(1.0f);
        glUniformMatrix4fv(program.uniform("uModelView"), 1, GL_FALSE, glm::value_ptr(view));
        glUniformMatrix4fv(program.uniform("uProjection"), 1, GL_FALSE, glm::value_ptr(projection));
        const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(view));
        glUniformMatrix3fv(program.uniform("uNormalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
        glUniform1i(program.uniform("uLightCount"), static_cast<GLint>(scene.lights.size()));
        glUniform3fv(program.uniform("uAmbient"), 1, glm::value_ptr(scene.ambient));
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& l = scene.lights[i];
            const auto at = [&](const char* name) { return program.uniform((std::string(name) + "[" + std::to_string(i) + "]").c_str()); };
            const glm::vec3 eye = glm::vec3(view * glm::vec4(l.position, 1.0f));
            glUniform3fv(at("uLightPositionEye"), 1, glm::value_ptr(eye));
            glUniform3fv(at("uLd"), 1, glm::value_ptr(l.ld));
            glUniform3fv(at("uLs"), 1, glm::value_ptr(l.ls));
            const Attenuation a = attenuationOf(l, scene.attenuation);
            const glm::vec4 falloff = a.mode == AttenuationMode::Distance   ? glm::vec4(a.c0, a.c1, a.c2, 1.0f)
                                      : a.mode == AttenuationMode::Constant ? glm::vec4(0.0f, 0.0f, 0.0f, a.Fatt)
                                                                            : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            glUniform4fv(at("uFalloff"), 1, glm::value_ptr(falloff));
        }
        const GpuMesh plane(makePrimitive(Primitive::Plane));
        plane.draw();
        glUseProgram(0);
        Image image;
        target.read(image);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return image;
    }
};

// The worst pixel of the plane (away from its edges) against the reference, or "" within 2/255.
std::string compareWithReference(const Scene& scene, const Image& image, int* compared) {
    const glm::mat4 inverseView = glm::inverse(scene.camera.view());
    const float tanHalf = std::tan(glm::radians(scene.camera.fovYDeg) * 0.5f);
    int worst = 0;
    std::string text;
    *compared = 0;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const float x = ((static_cast<float>(px) + 0.5f) / kSize) * 2.0f - 1.0f;
            const float y = 1.0f - ((static_cast<float>(py) + 0.5f) / kSize) * 2.0f;
            const glm::vec3 d = glm::vec3(inverseView * glm::vec4(x * tanHalf, y * tanHalf, -1.0f, 0.0f));
            const glm::vec3 hit = scene.camera.eye + (-scene.camera.eye.z / d.z) * d;
            if (std::abs(hit.x) > 0.97f || std::abs(hit.y) > 0.97f) continue;
            const glm::vec3 expected = shadeReference(scene, hit, {0, 0, 1}, scene.camera.eye) * 255.0f;
            ++*compared;
            for (int c = 0; c < 3; ++c) {
                const int difference = std::abs(int(image.pixel(px, py)[c]) - int(std::lround(expected[c])));
                if (difference <= worst) continue;
                worst = difference;
                std::ostringstream s;
                s << "pixel (" << px << "," << py << ") channel " << c << ": drawn " << int(image.pixel(px, py)[c])
                  << ", reference " << expected[c];
                text = s.str();
            }
        }
    return worst > 2 ? text : "";
}

} // namespace

TEST_F(GlslExport, TheExportedShaderDrawsWhatTheReferenceSays) {
    int cases = 0;
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong})
        for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb})
            for (const bool normalize : {false, true})
                for (const Attenuation& attenuation : {Attenuation{AttenuationMode::None}, Attenuation{AttenuationMode::Constant, 0.6f},
                                                       Attenuation{AttenuationMode::Distance, 1.0f, 0.2f, 1.5f, 3.0f}}) {
                    Scene scene = planeScene();
                    scene.shading = shading;
                    scene.output = output;
                    scene.normalizeEnergy = normalize;
                    scene.attenuation = attenuation;
                    int compared = 0;
                    EXPECT_EQ(compareWithReference(scene, draw(scene), &compared), "")
                        << toString(shading) << ", " << toString(output) << (normalize ? ", normalised" : "") << ", attenuation "
                        << toString(attenuation.mode);
                    EXPECT_GT(compared, kSize * kSize / 3);
                    ++cases;
                }
    EXPECT_EQ(cases, 24);
}

// Issue 37: the emission Ke is added after the lights, and an unlit material is kd Od alone, in
// the exported shader as in the renderer (they were left out: an emissive or unlit material
// exported as a lit one).
TEST_F(GlslExport, EmissionAndUnlitAreExportedAsTheyAreDrawn) {
    for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb}) {
        Scene glowing = planeScene();
        glowing.output = output;
        glowing.material().Ke = {0.2f, 0.05f, 0.1f};
        int compared = 0;
        EXPECT_EQ(compareWithReference(glowing, draw(glowing), &compared), "") << "Ke, " << toString(output);
        EXPECT_GT(compared, kSize * kSize / 3);
        Scene unlit = planeScene();
        unlit.output = output;
        unlit.normalizeEnergy = true;
        unlit.material().unlit = true;
        unlit.material().Ke = {0.5f, 0.5f, 0.5f}; // unlit: not added
        EXPECT_EQ(compareWithReference(unlit, draw(unlit), &compared), "") << "unlit, " << toString(output);
        EXPECT_GT(compared, kSize * kSize / 3);
    }
}

// An alpha cutoff (glTF's MASK): the exported shader draws the part opaque where d reaches the
// cutoff and discards it where d is below (it was exported with d as the output's alpha).
TEST_F(GlslExport, AnAlphaCutoffIsExportedAsTheRendererDrawsIt) {
    Scene scene = planeScene();
    scene.material().d = 0.6f;
    scene.material().alphaCutoff = 0.5f;
    EXPECT_NE(materialToGlsl(scene.material(), scene).find("const float d = 1.0;"), std::string::npos)
        << materialToGlsl(scene.material(), scene);
    int compared = 0;
    EXPECT_EQ(compareWithReference(scene, draw(scene), &compared), "");
    EXPECT_GT(compared, kSize * kSize / 3);
    scene.material().alphaCutoff = 0.7f;
    const Image none = draw(scene);
    EXPECT_EQ(std::count(none.rgb.begin(), none.rgb.end(), std::uint8_t{0}), static_cast<std::ptrdiff_t>(none.rgb.size()))
        << "d below the cutoff: nothing is drawn";
}
