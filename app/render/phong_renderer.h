#pragma once
// Draws a core Scene with the Phong equation into the target it is given. Owns the GPU side only:
// programs (one per variant: shading, view, output, attenuation mode, light slots and path,
// compiled on first use and cached), the uploaded mesh with its parts (index ranges of one
// vertex buffer), the light and material uniform buffers, and the G-buffer. A material or light
// edit is a uniform-buffer update; turning a light on or off, or a new shading model, compiles at
// most once; the mesh is uploaded only by setMesh(). Each part is drawn with its own material
// (Scene::materialIdForPart).
//
// Two paths compute the same equation with the same GLSL functions:
//   deferred, for single-sampled targets (headless, tests, the window's viewport): normals,
//     material index and depth first, then equation (7) once per covered pixel with that pixel's
//     material;
//   forward, for multisampled targets (thumbnails, screenshots), for Gouraud (per-vertex)
//     shading, on request (DrawOptions::forward), and where the cost model says it is cheaper
//     (forwardIsCheaper: one or two lights on a large image). A deferred pass over 4x MSAA was
//     tried: on llvmpipe it cost twice the forward pass, as every sample is lit.
#include "g_buffer.h"
#include "gpu_mesh.h"
#include "offscreen_target.h"
#include "render_target.h"
#include "shader_program.h"
#include "shader_source.h"

#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <array>
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phong {

struct DrawOptions {
    bool lightMarkers = false; // a small sphere at each light (window default; off in headless)
    bool wireframe = false;    // triangle edges over the shaded model
    int highlightedLight = -1; // index of the light whose marker is drawn emphasised (the selection)
    int hoveredLight = -1;     // index of the light whose marker is under the mouse, drawn larger and lighter
    int outlinedPart = -1;     // index of the mesh part drawn with an outline (the selection)
    float outlineWidth = 2.0f; // in pixels
    bool forward = false;      // one pass, the equation per fragment of every triangle: to compare the paths
    int soloLight = -1;        // index of a light shown alone (its diffuse and specular, no ambient); -1: all
};


class PhongRenderer {
public:
    // RenderError when the GL context is not 3.3 core. Programs are compiled when first used: a
    // shader that fails to compile is a RenderError from the draw that needs it.
    explicit PhongRenderer(ShaderSource source = {});

    // Uploads the model's mesh; `normalization` is applied before the scene's model transform.
    void setMesh(const MeshData& mesh, const glm::mat4& normalization);
    // Clears the target's rectangle to the background and draws the scene into it. Leaves the
    // target's framebuffer bound.
    void draw(const Scene& scene, const RenderTarget& target, const DrawOptions& options = {});

    // The index of the mesh part seen at pixel (x, y) of a `width` x `height` view of the scene
    // (origin bottom left), or -1 where no part is. Drawn as draw() draws (single-sampled, the
    // same transforms), so it is exact at part edges. Uses its own target; binds no other after.
    int pickPart(const Scene& scene, int width, int height, int x, int y);
    const std::vector<MeshPart>& parts() const { return parts_; }

    // The surface seen at pixel (x, y) of a `width` x `height` view (origin bottom left), as the
    // deferred path sees it: the world-space point from the depth buffer and the interpolated
    // normal from the G-buffer (unit, not yet turned toward the viewer), and the part. nullopt
    // where the pixel shows background. For the pixel inspector: the CPU reference evaluated
    // there is what the lighting pass computed for that pixel.
    struct SurfaceProbe {
        glm::vec3 position;
        glm::vec3 normal;
        int part;
    };
    std::optional<SurfaceProbe> probe(const Scene& scene, int width, int height, int x, int y);
    // Every covered pixel of a `width` x `height` view at once, the same way: for fitting a
    // material to an image (material_fit.h). x and y count from the top left, as images do;
    // `material` is the renderer's material index (Scene::materialIndex) of the part seen there.
    struct SurfacePixel {
        int x, y;
        glm::vec3 position;
        glm::vec3 normal;
        int material;
    };
    std::vector<SurfacePixel> readSurfaces(const Scene& scene, int width, int height);

    // Reads the GLSL files again (from disk when the source is a folder) and drops the cached
    // programs. On a compile error it throws RenderError and keeps drawing with the old ones.
    void reloadShaders();

    std::size_t triangleCount() const { return mesh_.indexCount() / 3u; }
    // How many programs have been compiled so far: tests use it to check that edits recompile nothing.
    std::size_t programsCompiled() const { return programsCompiled_; }
    // Whether the last draw() took the deferred path.
    bool lastDrawDeferred() const { return lastDrawDeferred_; }
    // For idle moments: compiles one program the next edit may need and the last draw did not
    // have, the last draw's variant with one light more or one less (adding a light then draws at
    // once instead of freezing the window for a compile). Returns false when both are compiled.
    bool compileANeighbourOfTheLastDraw();

    // The lights a program is compiled for, for `enabled` lights: the next of 0, 1, 2, 4, ... 64.
    // The slots past the enabled lights hold dark lights (ld = ls = 0, which add exactly 0), so a
    // change of the light count recompiles only when it crosses a power of two.
    static int lightSlots(int enabled);
    // The cost model that picks the single-sampled path, from tests/bench/scale_report.sh on
    // glmark2's bunny: the deferred path pays per pixel (the G-buffer written and read), the
    // forward one per light per triangle. Forward won only with one or two lights from 1024x1024
    // pixels on (11.8 against 13.1 ms at 1024x1024, 22.7 against 29.3 at 2048x2048, one light).
    static bool forwardIsCheaper(int enabledLights, int width, int height);

private:
    // What selects a program: the #defines it is compiled with.
    struct Variant {
        ShadingModel shading;
        DebugView view;
        OutputEncoding output;
        AttenuationMode attenuation;
        int lightSlots; // lights the program reads: lightSlots(enabled lights)
        bool deferred;  // the lighting pass of the deferred path
        int key() const;
    };
    // Uniform locations are -1 until looked up: GL ignores a glUniform* at -1, so a uniform a
    // variant does not use (optimised out, or absent from its files) is a no-op, never an error.
    struct LightingProgram {
        Variant variant;
        std::unique_ptr<ShaderProgram> program;
        GLint modelView = -1, projection = -1, normalMatrix = -1, eyeToWorld = -1, inverseProjection = -1,
              viewport = -1, ambient = -1, materialIndex = -1, fatt = -1, attenuationC = -1, normals = -1, depth = -1;
    };
    // The deferred path's first pass: geometry only, so only the transforms.
    struct GBufferProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint modelView = -1, projection = -1, normalMatrix = -1, materialIndex = -1;
    };
    struct FlatProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint modelViewProjection = -1, colour = -1;
    };
    struct PartIdProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint modelViewProjection = -1, part = -1;
    };
    struct OutlineProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint viewport = -1, radius = -1, colour = -1, mask = -1;
    };
    // std140 layout of shaders/lighting.glsl's Material.
    struct MaterialStd140 {
        float ambient[4]; // Oa, ka
        float diffuse[4]; // Od, kd
        float specular[4]; // Os, ks
        float shininess[4]; // n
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
        RenderTarget target;
        int lightCount; // enabled
        int lightSlots; // read by the program: the enabled lights, then dark ones (lightSlots())
        int soloLight;  // the scene index of the light drawn alone, or -1
    };
    // A target of the size of the view, single-sampled: the picking pass's integer colour or the
    // outline's mask, with depth. Reallocated only when the size changes.
    struct PassTarget {
        gl::Framebuffer framebuffer;
        gl::Texture colour;
        gl::Renderbuffer depth;
        int width = 0, height = 0;
    };

    const LightingProgram& programFor(const Variant& variant);
    LightingProgram buildLightingProgram(const Variant& variant) const;
    GBufferProgram buildGBufferProgram() const;
    FlatProgram buildFlatProgram() const;
    PartIdProgram buildPartIdProgram() const;
    OutlineProgram buildOutlineProgram() const;
    // Each built on first use: a command compiles only the programs it draws with (--render: the
    // G-buffer and one lighting program; markers, picking and outlines only in the window).
    const GBufferProgram& gbufferProgram();
    const FlatProgram& flatProgram();
    const PartIdProgram& partIdProgram();
    const OutlineProgram& outlineProgram();
    Frame frameFor(const Scene& scene, const RenderTarget& target) const;
    void uploadLights(const Scene& scene, Frame& f);
    void uploadMaterials(const Scene& scene);
    void setLightingUniforms(const LightingProgram& p, const Scene& scene, const Frame& f) const;
    // Draws every part's range, setting `materialIndexUniform` to its material first.
    void drawParts(GLint materialIndexUniform) const;
    void drawForward(const Scene& scene, const Frame& f);
    void drawDeferred(const Scene& scene, const Frame& f);
    // The deferred path's first pass, into the bound G-buffer: its program, the transforms, every part.
    void drawGBuffer(const Frame& f);
    // That pass alone, for reading surfaces back (probe, readSurfaces): a width x height view,
    // rasterising only `pixel` (x, y from the bottom left) when given. Leaves the G-buffer bound.
    Frame drawSurfaces(const Scene& scene, int width, int height, const int* pixel);
    // The world-space point at pixel (x, y) of f's view whose depth buffer holds `depth` there, as
    // shaders/fragment_common.glsl's eyePosition() does at the pixel's centre.
    static glm::vec3 worldPointAt(const Frame& f, const glm::mat4& worldFromEye, int x, int y, float depth);
    void drawOutline(const Frame& f, int part, float width);
    static void ensurePassTarget(PassTarget& target, int width, int height, GLenum internalFormat);
    void setCulling(const Scene& scene) const;
    void drawMarkers(const Scene& scene, const glm::mat4& view, const glm::mat4& projection, int highlighted, int hovered);
    void drawWireframe(const glm::mat4& modelViewProjection);

    ShaderSource source_;
    std::map<int, LightingProgram> programs_; // keyed by Variant::key(); filled once per variant used
    GBufferProgram gbufferProgram_;
    FlatProgram flat_;
    PartIdProgram partId_;
    OutlineProgram outline_;
    std::size_t programsCompiled_ = 0;
    gl::Buffer lightBuffer_;
    std::array<LightStd140, kMaxLights> lightData_{}; // staging, reused every frame
    gl::Buffer materialBuffer_;
    std::array<MaterialStd140, kMaxMaterials> materialData_{}; // staging, reused every frame
    std::vector<MeshPart> parts_;       // of the uploaded mesh
    std::vector<GLint> partMaterial_;   // each part's material index, refreshed every draw (no allocation)
    PassTarget pickTarget_, maskTarget_;
    gl::VertexArray emptyVertexArray_;                // for the full-screen triangle
    GBuffer gbuffer_;
    GpuMesh mesh_;
    GpuMesh markerMesh_;
    glm::mat4 normalization_{1.0f};
    bool cullBackFaces_ = false; // the mesh is closed and wound outward: its back faces never show
    bool lastDrawDeferred_ = false;
    std::optional<Variant> lastVariant_; // the lighting program the last draw used
    std::unique_ptr<OffscreenTarget> warmUpTarget_; // 4x4: where a precompiled program draws once
    void warmUp(const LightingProgram& p);
    int lastEnabledLights_ = 0;
};

} // namespace phong
