#pragma once
// The deferred path's first pass: the geometry alone (normals, material index and depth of the
// nearest surface at every pixel) into the G-buffer, which the lighting pass then reads once per
// covered pixel, and which the probe and readSurfaces() read back.
#include "drawn_model.h"
#include "g_buffer.h"
#include "program_pair.h"
#include "render_frame.h"
#include "scene_textures.h"
#include "shader_program.h"
#include "shader_source.h"

#include <memory>

namespace phong {

class GBufferPass {
public:
    explicit GBufferPass(ShaderSource source) : source_(std::move(source)) {}

    // Into the G-buffer, sized to f.target and bound, depth cleared first. Leaves it bound.
    // With `pixel` (x, y from the bottom left), only that pixel is rasterised (a probe). With
    // `textures` (a textured scene), each part's maps are sampled into the map targets.
    // Blended parts (textures.blended) are not in it: they are drawn over the lit opaque ones.
    void draw(const Scene& scene, const RenderFrame& f, const DrawnModel& model, const SceneTextures& textures,
              bool textured, const int* pixel = nullptr);
    const GBuffer& gbuffer() const { return gbuffer_; }
    void reload();

private:
    struct Program {
        std::unique_ptr<ShaderProgram> program;
        GLint modelView = -1, projection = -1, normalMatrix = -1, materialIndex = -1;
        MapUniforms maps;
    };
    Program build(bool textured) const;
    const Program& program(bool textured); // each built on first use

    ShaderSource source_;
    ProgramPair<Program> programs_;
    GBuffer gbuffer_;
};

} // namespace phong
