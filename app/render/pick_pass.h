#pragma once
// Which part is at a pixel: the parts drawn with their index as an integer colour into a target
// of the view's size, only the asked-for pixel rasterised, as the lighting passes rasterise it.
#include "drawn_model.h"
#include "pass_target.h"
#include "program_pair.h"
#include "render_frame.h"
#include "scene_textures.h"
#include "shader_program.h"
#include "shader_source.h"

#include <memory>

namespace phong {

class PickPass {
public:
    explicit PickPass(ShaderSource source) : source_(std::move(source)) {}

    // The part index at (x, y) of f's view (origin bottom left), or -1. Binds framebuffer 0 after.
    // Parts `textures` hides (an alpha cutoff above d) are not picked; with `textured` (a scene
    // drawn with maps), cut-outs' holes let the pick through too.
    int pick(const Scene& scene, const RenderFrame& f, const DrawnModel& model, int x, int y, const SceneTextures& textures,
             bool textured);
    void reload();

private:
    struct Program {
        std::unique_ptr<ShaderProgram> program;
        GLint modelViewProjection = -1, part = -1;
        GLint modelView = -1, projection = -1, normalMatrix = -1; // the textured program's
        MapUniforms maps;
    };
    Program build(bool textured) const;
    const Program& program(bool textured);

    ShaderSource source_;
    ProgramPair<Program> programs_;
    PassTarget target_;
};

} // namespace phong
