#pragma once
// Draws a core Scene with the Phong equation into the target it is given. It owns the GPU side
// only, and is the one place that sequences a frame's passes, each of which owns its programs,
// inputs and target:
//   DrawnModel     the uploaded mesh and its parts (index ranges of one vertex buffer);
//   SceneUniforms  the light and material uniform buffers (an edit is this upload, nothing more);
//   GBufferPass    the deferred path's geometry pass into the G-buffer;
//   LightingPass   equation (7), forward or over the G-buffer (programs per variant, cached);
//   PickPass       the part at a pixel;
//   OverlayPass    outline, wireframe and light markers;
//   ShadowPass     the shadow maps of the lights that cast shadows (none: nothing drawn);
//   MeasuredTextures  the tables of the measured materials (uploaded once per material named).
// A change of the light count compiles nothing (one program serves every count); a new shading
// model, view or kind of light compiles at most once; the mesh is uploaded
// only by setMesh(). Each part is drawn with its own material (Scene::materialIdForPart).
//
// Two paths compute the same equation with the same GLSL functions:
//   deferred, for single-sampled targets (headless, tests, the window's viewport): normals,
//     material index and depth first, then equation (7) once per covered pixel with that pixel's
//     material;
//   forward, for multisampled targets (thumbnails, screenshots), for Gouraud (per-vertex)
//     shading and on request (DrawOptions::forward). A deferred pass over 4x MSAA was tried: on
//     llvmpipe it cost twice the forward pass, as every sample is lit. A cost model that took the
//     forward path for one or two lights on images of 1024x1024 and more was dropped: measured
//     again it was 3x slower there (30 against 10.5 ms for the bunny at 1024x1024, one light), and
//     a light added or removed switched paths, which compiled a program (docs/speed.md).
#include "drawn_model.h"
#include "gbuffer_pass.h"
#include "lighting_pass.h"
#include "background_pass.h"
#include "environment_textures.h"
#include "measured_textures.h"
#include "overlay_pass.h"
#include "pick_pass.h"
#include "render_frame.h"
#include "render_target.h"
#include "scene_textures.h"
#include "scene_uniforms.h"
#include "shader_source.h"
#include "shadow_pass.h"

#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <optional>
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
    bool drawMaps = true;      // false: every material as if it had no texture maps (the Material panel's toggle)
    // A drag is in progress: a model with a simplified copy (setSimplifiedMesh) is drawn from it.
    bool interactive = false;
    int soloLight = -1;        // index of a light shown alone (its diffuse and specular, no ambient); -1: all
    // A sub-pixel shift of the whole view, in pixels (the viewport's accumulation at rest:
    // jitter_pattern.h). Zero: pixel centres, as every other draw.
    glm::vec2 jitter{0.0f, 0.0f};
    // The environment by importance sampling (environment_sampling.h), frame `sampleFrame` of a
    // sequence: the viewport's converged view (viewport_renderer.h). Off: the prefiltered chain
    // (a measured material samples it anyway, kMeasuredEnvironmentSets per pixel).
    bool sampleEnvironment = false;
    int sampleFrame = 0;
    // Sample sets per pixel when sampling (0: kConvergedEnvironmentSets, the converged view's per
    // frame); a measured material takes at least kMeasuredEnvironmentSets. A thumbnail, drawn once,
    // takes many.
    int environmentSets = 0;
    // Radiance written as it is (no exposure, tone map or encoding; the background colour with
    // alpha 0), into a float target, and no overlays: the converged view's samples, whose mean
    // show_radiance.frag displays.
    bool linearRadiance = false;

    bool operator==(const DrawOptions&) const = default;
};


class PhongRenderer {
public:
    // RenderError when the GL context is not 3.3 core. Programs are compiled when first used: a
    // shader that fails to compile is a RenderError from the draw that needs it.
    explicit PhongRenderer(ShaderSource source = {});

    // Uploads the model's mesh; `normalization` is applied before the scene's model transform.
    void setMesh(const MeshData& mesh, const glm::mat4& normalization);
    // The simplified copy of the current mesh (mesh_simplify.h) for interactive draws; ignored
    // when it was made for another mesh (its parts differ).
    void setSimplifiedMesh(const SimplifiedMesh& simplified);
    bool hasSimplifiedMesh() const { return model_.hasSimplified(); }
    // Clears the target's rectangle to the background and draws the scene into it. Leaves the
    // target's framebuffer bound.
    void draw(const Scene& scene, const RenderTarget& target, const DrawOptions& options = {});
    // The overlays alone (wireframe, outline, light markers) over what `target` holds, tested
    // against the depth it holds: for an image drawn without them (DrawOptions::linearRadiance).
    void drawOverlays(const Scene& scene, const RenderTarget& target, const DrawOptions& options);

    // The index of the mesh part seen at pixel (x, y) of a `width` x `height` view of the scene
    // (origin bottom left), or -1 where no part is. Drawn as draw() draws (single-sampled, the
    // same transforms), so it is exact at part edges. Uses its own target; binds no other after.
    int pickPart(const Scene& scene, int width, int height, int x, int y);
    const std::vector<MeshPart>& parts() const { return model_.parts(); }

    // The surface seen at pixel (x, y) of a `width` x `height` view (origin bottom left), as the
    // deferred path sees it: the world-space point from the depth buffer and the interpolated
    // normal from the G-buffer (unit, not yet turned toward the viewer), and the part. nullopt
    // where the pixel shows background. For the pixel inspector: the CPU reference evaluated
    // there is what the lighting pass computed for that pixel.
    // With `withMaps` (the window's draw-the-maps toggle) a textured scene's G-buffer holds the
    // texture coordinates too, and a cut-out's hole shows what is behind it, as draw() does.
    struct SurfaceProbe {
        glm::vec3 position;
        glm::vec3 normal;
        int part;
        std::optional<TexCoordSets> texcoords; // where the part's material has maps that are drawn: both sets
        std::optional<glm::vec3> vertexColour; // where the model has vertex colours: the pixel's, interpolated
    };
    std::optional<SurfaceProbe> probe(const Scene& scene, int width, int height, int x, int y, bool withMaps = true);
    // Every covered pixel of a `width` x `height` view at once, the same way: for fitting a
    // material to an image (material_fit.h). x and y count from the top left, as images do;
    // `material` is the renderer's material index (Scene::materialIndex) of the part seen there.
    struct SurfacePixel {
        int x, y;
        glm::vec3 position;
        glm::vec3 normal; // with the bump and normal maps applied
        int material;
        // The maps' values there (1 without maps): what a fit holds fixed (material_fit.h).
        glm::vec3 ambientMap{1.0f}, diffuseMap{1.0f}, specularMap{1.0f};
        float shininessMap = 1.0f;
    };
    std::vector<SurfacePixel> readSurfaces(const Scene& scene, int width, int height);

    // The images of the materials' maps, as the renderer reads them: for the CPU reference
    // (materialAt) to sample what the GPU samples.
    TextureLibrary& textures() { return textures_.library(); }
    // The scene's environment as the renderer draws it (read and prefiltered now if the file
    // changed since the last draw), for the CPU's readings of it: the inspector, the fit. Null
    // without one, or when it cannot be read (a problem then, as for a draw).
    std::shared_ptr<const EnvironmentLighting> environmentLighting(const Scene& scene) {
        environment_.update(scene);
        return scene.environment.on() ? environment_.lighting() : nullptr;
    }
    // Problems with texture maps found by draws since the last call (an image that cannot be
    // read, the memory cap, a model without texture coordinates), each once: for the message
    // bar and the terminal. The material is drawn without that map.
    // Measured materials that cannot be drawn (an unknown name, a broken .binary) are among them.
    std::vector<std::string> takeTextureProblems() {
        std::vector<std::string> problems = textures_.takeProblems();
        for (std::string& p : measured_.takeProblems()) problems.push_back(std::move(p));
        for (std::string& p : environment_.takeProblems()) problems.push_back(std::move(p));
        return problems;
    }
    // The measured BRDFs the renderer draws from (shared: the reference and the fit read the
    // same tables without tabulating them again).
    MeasuredLibrary& measuredLibrary() { return measured_.library(); }
    void useMeasuredLibrary(std::shared_ptr<MeasuredLibrary> library) { measured_.useLibrary(std::move(library)); }
    // The same for the environments' chains (EnvironmentLibrary).
    void useEnvironmentLibrary(std::shared_ptr<EnvironmentLibrary> library) { environment_.useLibrary(std::move(library)); }
    const std::shared_ptr<EnvironmentLibrary>& sharedEnvironmentLibrary() const { return environment_.sharedLibrary(); }
    const std::shared_ptr<MeasuredLibrary>& sharedMeasuredLibrary() const { return measured_.sharedLibrary(); }
    // What the renderer decided that is no problem, each once: a map_Bump drawn as a normal map,
    // lights asking for shadows past kMaxShadowedLights.
    std::vector<std::string> takeNotes() {
        std::vector<std::string> notes = textures_.takeNotes();
        for (std::string& n : shadows_.takeNotes()) notes.push_back(std::move(n));
        return notes;
    }
    std::uint64_t textureBytes() const { return textures_.bytesUsed(); }
    // The GPU texture of a map's image once a draw has used it (a thumbnail for the panels).
    SceneTextures::Uploaded mapTexture(const std::string& path, bool colour) const { return textures_.uploaded(path, colour); }
    bool mapUnavailable(const std::string& path) const { return textures_.unavailable(path); }

    // Reads the GLSL files again (from disk when the source is a folder) and drops the cached
    // programs. On a compile error it throws RenderError and keeps drawing with the old ones.
    void reloadShaders();

    std::size_t triangleCount() const { return static_cast<std::size_t>(model_.mesh().indexCount()) / 3u; }
    // How many programs have been compiled so far: tests use it to check that edits recompile nothing.
    std::size_t programsCompiled() const { return lighting_.programsCompiled(); }
    // Shadow map layers drawn so far (tests: an edit that moves no light and no model draws none).
    long shadowLayersDrawn() const { return shadows_.layersDrawn(); }
    // Counts what changes a drawing without changing the Scene: a mesh uploaded, shaders reloaded.
    // The viewport starts its accumulation over when it changes.
    std::uint64_t contentRevision() const { return contentRevision_; }
    // How many times draw() has run (tests: a converged viewport draws the scene no more).
    std::uint64_t drawsSoFar() const { return draws_; }
    // Whether the last draw() took the deferred path.
    bool lastDrawDeferred() const { return lastDrawDeferred_; }

private:
    // First member: the passes make GL objects, which a context older than 3.3 cannot.
    struct RequireGl33 {
        RequireGl33();
    };
    // Draws the simplified copy for one draw's camera passes, whatever that draw throws.
    struct ScopedSimplified {
        ScopedSimplified(DrawnModel& model, bool on) : model_(model) { model_.useSimplified(on); }
        ~ScopedSimplified() { model_.useSimplified(false); }
        ScopedSimplified(const ScopedSimplified&) = delete;
        ScopedSimplified& operator=(const ScopedSimplified&) = delete;
        DrawnModel& model_;
    };
    void drawOverlays(const Scene& scene, const RenderFrame& f, const DrawOptions& options);
    RenderFrame frameFor(const Scene& scene, const RenderTarget& target) const {
        return RenderFrame::of(scene, target, model_.normalization());
    }
    // The G-buffer pass alone for a width x height view, for reading surfaces back (probe,
    // readSurfaces); only `pixel` when given. Leaves the G-buffer bound.
    RenderFrame drawSurfaces(const Scene& scene, int width, int height, const int* pixel, bool textured = false);

    RequireGl33 requireGl33_;
    ShaderSource source_;
    DrawnModel model_;
    SceneUniforms uniforms_;
    SceneTextures textures_;
    MeasuredTextures measured_;
    EnvironmentTextures environment_;
    GBufferPass gbufferPass_;
    LightingPass lighting_;
    PickPass pick_;
    OverlayPass overlays_;
    ShadowPass shadows_;
    BackgroundPass background_;
    bool lastDrawDeferred_ = false;
    std::uint64_t contentRevision_ = 0;
    std::uint64_t draws_ = 0;
    std::vector<int> blendedOrder_; // the blended parts of a draw, back to front; reserved by setMesh
};

} // namespace phong
