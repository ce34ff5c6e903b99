#pragma once
// What is behind the model, drawn after the clear and before the model, where every later pass
// draws over it: the environment (Environment::background "image" or "blurred"), and the shadow
// catcher (Scene::shadowCatcher), an invisible ground at the model's lowest point that darkens
// what is behind it where shadows fall on it (shaders/background.frag). One full-screen
// triangle, or nothing where the clear's colour is all there is to show.
//
// The ground is drawn only while the eye is above it. Then it can never hide the model (every
// point of the model is above the ground, and so is the segment from the eye to it), so the
// model needs no depth test against it and the pass can stay before the model.
#include "drawn_model.h"
#include "environment_textures.h"
#include "render_frame.h"
#include "shader_program.h"
#include "shader_source.h"

#include <map>
#include <memory>

namespace phong {

class BackgroundPass {
public:
    explicit BackgroundPass(ShaderSource source) : source_(std::move(source)) {}

    // Draws what scene asks for behind the model into f's target: the environment (must then be
    // ready and bound, EnvironmentTextures::bind) and the shadow catcher (reading the lights'
    // block, and the shadow maps where f.shadowedLights, as bound by ShadowPass::bind).
    void draw(const Scene& scene, const RenderFrame& f, const DrawnModel& model);
    void reload();

private:
    struct Variant {
        bool srgb = false;
        bool image = false;   // the environment behind (ENVIRONMENT_BACKGROUND), else the scene's colour
        bool catcher = false; // the shadow catcher (SHADOW_CATCHER), with what its light needs:
        AttenuationMode attenuation = AttenuationMode::None;
        bool generalLights = false, shadows = false, environment = false;
        int key() const;
    };
    struct Program {
        Variant variant;
        std::unique_ptr<ShaderProgram> program;
        GLint inverseProjection = -1, viewport = -1, fromEye = -1, layer = -1, intensity = -1, exposureScale = -1,
              toneMap = -1, linearRadiance = -1, background = -1;
        // SHADOW_CATCHER
        GLint ground = -1, diffuseScale = -1, lightCount = -1, ambient = -1, fatt = -1, attenuationC = -1,
              environmentFromEye = -1, environmentFactor = -1;
    };
    Program build(const Variant& v) const;
    const Program& programFor(const Variant& v);

    ShaderSource source_;
    std::map<int, Program> programs_; // by Variant::key, each compiled on first use
    gl::VertexArray emptyVertexArray_ = gl::VertexArray::create();
};

} // namespace phong
