#pragma once
// What every pass of one frame shares: the transforms of the view being drawn and where it goes.
// Made once per draw by the renderer (PhongRenderer::draw) and handed to each pass in turn.
#include "render_target.h"

#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phong {

// A rectangle of a target in its pixels, relative to the target's own origin (bottom left).
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

struct RenderFrame {
    glm::mat4 view{1.0f}, projection{1.0f}, modelView{1.0f}, inverseProjection{1.0f};
    glm::mat3 normalMatrix{1.0f}, eyeToWorld{1.0f};
    RenderTarget target;
    int lightCount = 0; // enabled: packed at the front of the lights' uniform buffer, the programs' loop bound
    int soloLight = -1; // the scene index of the light drawn alone, or -1
    // Some enabled light is not a point light with the scene's attenuation (a directional or spot
    // light, or its own attenuation): the programs with GENERAL_LIGHTS are needed.
    bool generalLights = false;
    int shadowedLights = 0; // lights with a shadow map this frame (ShadowPass::update)
    bool environment = false; // the scene's environment is on the GPU (EnvironmentTextures): ENVIRONMENT programs
    bool measured = false;  // some measured BRDF is on the GPU (MeasuredTextures): the MEASURED programs
    // The environment by importance sampling (lighting.glsl): sample sets per pixel in this frame
    // (0: the prefiltered chain) and the frame's number in the converged view's sequence.
    int environmentSets = 0;
    int sampleFrame = 0;
    // Radiance written as it is, for the converged view's mean (display.glsl, uLinearRadiance).
    bool linearRadiance = false;
    PixelRect covered;      // the deferred passes' scissor: the whole target, narrowed by the renderer to coverageOf

    // The transforms of `scene` seen in `target`; `normalization` is the model's, applied before
    // the scene's model transform.
    static RenderFrame of(const Scene& scene, const RenderTarget& target, const glm::mat4& normalization);

    // Shifts the view by `pixels` (a sub-pixel jitter) in the target: the projection, and so
    // every pass's rasterisation and the deferred path's reconstruction of positions, move with it.
    void jitter(glm::vec2 pixels);

    // The pixels of the target that a model with these (model-space) bounds can cover: the extent
    // of the box's projected corners and a pixel more, clamped to the target; the whole target
    // where a corner is at or behind the eye. The deferred path copies depth and lights only
    // there: on llvmpipe a full-screen pass costs about as much per background pixel as per lit one.
    PixelRect coverageOf(const Bounds& modelBounds) const;

    // The world-space point at pixel (x, y) of this view whose depth buffer holds `depth` there, as
    // shaders/fragment_common.glsl's eyePosition() does at the pixel's centre.
    glm::vec3 worldPointAt(const glm::mat4& worldFromEye, int x, int y, float depth) const;
};

} // namespace phong
