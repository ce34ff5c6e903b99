#pragma once
// Equation (7), the pass that lights the scene: every lighting program (one per variant: shading,
// view, output, attenuation mode and path, compiled on first use and cached; one serves every light count), and
// the two ways of drawing with them: forward (each fragment of every part's triangles) and the
// deferred path's second half (once per covered pixel, from the G-buffer). The same GLSL
// functions in both (shaders/lighting.glsl), so the paths agree.
#include "drawn_model.h"
#include "g_buffer.h"
#include "offscreen_target.h"
#include "render_frame.h"
#include "scene_textures.h"
#include "shader_program.h"
#include "shader_source.h"

#include "phong/core/scene.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phong {

// The #defines that say which lights lighting.glsl reads and how: the capacities, the scene's
// attenuation (without general lights), GENERAL_LIGHTS, SHADOWS with its sizes, ENVIRONMENT.
// Every program that calls its light functions is built with them (the lighting programs, the
// shadow catcher's background_pass.h).
std::vector<std::string> lightSourceDefines(AttenuationMode attenuation, bool generalLights, bool shadows, bool environment);

class LightingPass {
public:
    explicit LightingPass(ShaderSource source) : source_(std::move(source)) {}

    // Into the bound target, with depth testing as set: every part, lit per fragment (or per
    // vertex); with `textures` (a textured scene) each part with its maps.
    // Blended parts (textures.blended) are left for drawBlended.
    void drawForward(const Scene& scene, const RenderFrame& f, const DrawnModel& model, const SceneTextures& textures,
                     bool textured);
    // The blended parts, in `backToFront` order (part indices), over the target's colour, tested
    // against its depth and not writing it: colour = alpha * part + (1 - alpha) * behind.
    void drawBlended(const Scene& scene, const RenderFrame& f, const DrawnModel& model, const SceneTextures& textures,
                     bool textured, const std::vector<int>& backToFront);
    // Into f.target, whose depth holds the scene's (blitted from the G-buffer): each covered pixel
    // once; `textured`: the G-buffer holds the maps' values too.
    void drawDeferred(const Scene& scene, const RenderFrame& f, const GBuffer& gbuffer, bool textured);

    // Rebuilds every cached program from the source; on a compile error throws RenderError and
    // keeps the old ones.
    void reload();
    std::size_t programsCompiled() const { return programsCompiled_; }

private:
    // What selects a program: the #defines it is compiled with.
    struct Variant {
        ShadingModel shading;
        DebugView view;
        OutputEncoding output;
        AttenuationMode attenuation;
        bool deferred;  // the lighting pass of the deferred path
        bool textured;  // a scene with texture maps (texture_maps.glsl)
        bool generalLights = false; // directional or spot lights, or a light's own attenuation (GENERAL_LIGHTS)
        bool shadows = false;       // some light casts shadows (SHADOWS: shadow_pass.h's maps)
        bool measured = false;      // some material is drawn from a measured BRDF (MEASURED: measured_textures.h)
        bool environment = false;   // light from the scene's environment (ENVIRONMENT: environment_textures.h)
        int key() const;
    };
    // Uniform locations are -1 until looked up: GL ignores a glUniform* at -1, so a uniform a
    // variant does not use (optimised out, or absent from its files) is a no-op, never an error.
    struct Program {
        Variant variant;
        std::unique_ptr<ShaderProgram> program;
        GLint modelView = -1, projection = -1, normalMatrix = -1, eyeToWorld = -1, inverseProjection = -1,
              viewport = -1, ambient = -1, materialIndex = -1, fatt = -1, attenuationC = -1, normals = -1, depth = -1;
        MapUniforms maps;
        GLint blended = -1;
        GLint lightCount = -1; // uLightCount: the loop's bound
        GLint exposureScale = -1, toneMap = -1; // the display transform (display.glsl)
        GLint environmentFromEye = -1, environmentFactor = -1; // ENVIRONMENT
        GLint environmentSamples = -1, sampleFrame = -1;       // ENVIRONMENT: its sampling (RenderFrame)
        GLint linearRadiance = -1;                             // display.glsl: radiance written as it is
    };

    static Variant variantOf(const Scene& scene, const RenderFrame& f, bool deferred, bool textured);
    const Program& programFor(const Variant& variant);
    Program build(const Variant& variant) const;
    void setUniforms(const Program& p, const Scene& scene, const RenderFrame& f) const;
    // The full-screen triangle behind everything, drawn where the target's depth says a surface
    // is nearer (GREATER, depth not written): the lighting pass's one draw.
    void drawBehindTheScene() const;

    ShaderSource source_;
    std::map<int, Program> programs_; // keyed by Variant::key(); filled once per variant used
    std::size_t programsCompiled_ = 0;
    gl::VertexArray emptyVertexArray_ = gl::VertexArray::create(); // for the full-screen triangle
};

} // namespace phong
