#pragma once
// The environment as the background (Environment::background "image" or "blurred"): one
// full-screen triangle after the clear, before the model, where every later pass draws over it.
#include "environment_textures.h"
#include "program_pair.h"
#include "render_frame.h"
#include "shader_program.h"
#include "shader_source.h"

#include <memory>

namespace phong {

class BackgroundPass {
public:
    explicit BackgroundPass(ShaderSource source) : source_(std::move(source)) {}

    // Draws scene.environment behind everything into f's target; `environment` must be ready
    // and bound (EnvironmentTextures::bind).
    void draw(const Scene& scene, const RenderFrame& f);
    void reload();

private:
    struct Program {
        std::unique_ptr<ShaderProgram> program;
        GLint inverseProjection = -1, viewport = -1, fromEye = -1, layer = -1, intensity = -1, exposureScale = -1,
              toneMap = -1;
    };
    Program build(bool srgb) const;

    ShaderSource source_;
    ProgramPair<Program> programs_; // by output: linear, sRGB
    gl::VertexArray emptyVertexArray_ = gl::VertexArray::create();
};

} // namespace phong
