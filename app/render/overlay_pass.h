#pragma once
// What the window draws over the lit scene: the selected part's outline, the wireframe and the
// light markers (a sphere per handle, and a directional light's arrow and a spot's cone as lines:
// scene.h's lightGuideLines). Each program is built the first time it is drawn with (headless
// renders none).
#include "drawn_model.h"
#include "gpu_mesh.h"
#include "pass_target.h"
#include "render_frame.h"
#include "shader_program.h"
#include "shader_source.h"

#include <glm/vec3.hpp>
#include <memory>
#include <vector>

namespace phong {

class OverlayPass {
public:
    explicit OverlayPass(ShaderSource source);

    // A band `width` pixels wide around the part's silhouette, over everything in f.target.
    void drawOutline(const RenderFrame& f, const DrawnModel& model, int part, float width);
    void drawWireframe(const RenderFrame& f, const DrawnModel& model);
    void drawMarkers(const Scene& scene, const RenderFrame& f, int highlighted, int hovered);
    void reload();

private:
    struct FlatProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint modelViewProjection = -1, colour = -1;
    };
    struct OutlineProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint viewport = -1, radius = -1, colour = -1, mask = -1;
    };
    FlatProgram buildFlat() const;
    OutlineProgram buildOutline() const;
    const FlatProgram& flat();
    const OutlineProgram& outline();

    ShaderSource source_;
    FlatProgram flat_;
    OutlineProgram outline_;
    PassTarget mask_;
    GpuMesh markerMesh_;
    gl::VertexArray emptyVertexArray_; // for the full-screen triangle
    // The guide lines of every light, rewritten each frame into a buffer made once for the most
    // lights a scene holds (no allocation per frame).
    std::vector<glm::vec3> lineEnds_;
    gl::Buffer lineBuffer_;
    gl::VertexArray lineVertexArray_;
};

} // namespace phong
