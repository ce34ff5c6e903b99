#pragma once
// Draws a core Scene with the Phong equation into whatever framebuffer is bound. Owns the GPU
// side only: programs (one per variant: shading, view, output, attenuation mode, enabled light
// count and path, compiled on first use and cached), the uploaded mesh, the light uniform buffer
// and the G-buffer. A material or light edit is a uniform update; turning a light on or off, or a
// new shading model, compiles at most once; the mesh is uploaded only by setMesh().
//
// Two paths compute the same equation with the same GLSL functions:
//   deferred, for single-sampled offscreen targets (headless, tests): normals and depth first,
//     then equation (7) once per covered pixel;
//   forward, for multisampled targets (the window's viewport, thumbnails, screenshots), for
//     Gouraud (per-vertex) shading and on request (DrawOptions::forward). A deferred pass over
//     4x MSAA was tried: on llvmpipe it cost twice the forward pass, as every sample is lit.
#include "g_buffer.h"
#include "gpu_mesh.h"
#include "shader_program.h"
#include "shader_source.h"

#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <array>
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <string>

namespace phong {

struct DrawOptions {
    bool lightMarkers = false; // a small sphere at each light (window default; off in headless)
    bool wireframe = false;    // triangle edges over the shaded model
    int highlightedLight = -1; // index of the light whose marker is drawn emphasised
    bool forward = false;      // one pass, the equation per fragment of every triangle: to compare the paths
};

class PhongRenderer {
public:
    // Compiles the default variant; RenderError when the GL context is not 3.3 core or a shader fails.
    explicit PhongRenderer(ShaderSource source = {});

    // Uploads the model's mesh; `normalization` is applied before the scene's model transform.
    void setMesh(const MeshData& mesh, const glm::mat4& normalization);
    // Draws into the bound framebuffer, viewport (0, 0, width, height).
    void draw(const Scene& scene, int width, int height, const DrawOptions& options = {});

    // Reads the GLSL files again (from disk when the source is a folder) and drops the cached
    // programs. On a compile error it throws RenderError and keeps drawing with the old ones.
    void reloadShaders();

    std::size_t triangleCount() const { return mesh_.indexCount() / 3u; }
    // How many programs have been compiled so far: tests use it to check that edits recompile nothing.
    std::size_t programsCompiled() const { return programsCompiled_; }
    // Whether the last draw() took the deferred path.
    bool lastDrawDeferred() const { return lastDrawDeferred_; }

private:
    // What selects a program: the #defines it is compiled with.
    struct Variant {
        ShadingModel shading;
        DebugView view;
        OutputEncoding output;
        AttenuationMode attenuation;
        int lightCount; // enabled lights, 0..kMaxLights
        bool deferred;  // the lighting pass of the deferred path
        int key() const;
    };
    // Uniform locations are -1 until looked up: GL ignores a glUniform* at -1, so a uniform a
    // variant does not use (optimised out, or absent from its files) is a no-op, never an error.
    struct LightingProgram {
        Variant variant;
        std::unique_ptr<ShaderProgram> program;
        GLint modelView = -1, projection = -1, normalMatrix = -1, eyeToWorld = -1, inverseProjection = -1,
              viewport = -1, ambient = -1, oa = -1, od = -1, os = -1, ka = -1, kd = -1, ks = -1, shininess = -1,
              fatt = -1, attenuationC = -1, normals = -1, depth = -1;
    };
    // The deferred path's first pass: geometry only, so only the transforms.
    struct GBufferProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint modelView = -1, projection = -1, normalMatrix = -1;
    };
    struct FlatProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint modelViewProjection = -1, colour = -1;
    };
    // std140 layout of shaders/lighting.glsl's Light.
    struct LightStd140 {
        float positionEye[4];
        float ld[4];
        float ls[4];
    };
    // Per-draw matrices shared by the passes.
    struct Frame {
        glm::mat4 view, projection, modelView, inverseProjection;
        glm::mat3 normalMatrix, eyeToWorld;
        int width, height, lightCount;
    };

    const LightingProgram& programFor(const Variant& variant);
    LightingProgram buildLightingProgram(const Variant& variant) const;
    GBufferProgram buildGBufferProgram() const;
    FlatProgram buildFlatProgram() const;
    void setLightingUniforms(const LightingProgram& p, const Scene& scene, const Frame& f) const;
    void drawForward(const Scene& scene, const Frame& f);
    void drawDeferred(const Scene& scene, const Frame& f, GLuint target);
    void setCulling(const Scene& scene) const;
    void drawMarkers(const Scene& scene, const glm::mat4& view, const glm::mat4& projection, int highlighted);
    void drawWireframe(const glm::mat4& modelViewProjection);

    ShaderSource source_;
    std::map<int, LightingProgram> programs_; // keyed by Variant::key(); filled once per variant used
    GBufferProgram gbufferProgram_;
    FlatProgram flat_;
    std::size_t programsCompiled_ = 0;
    gl::Buffer lightBuffer_;
    std::array<LightStd140, kMaxLights> lightData_{}; // staging, reused every frame
    gl::VertexArray emptyVertexArray_;                // for the full-screen triangle
    GBuffer gbuffer_;
    GpuMesh mesh_;
    GpuMesh markerMesh_;
    glm::mat4 normalization_{1.0f};
    bool cullBackFaces_ = false; // the mesh is closed and wound outward: its back faces never show
    bool lastDrawDeferred_ = false;
};

} // namespace phong
