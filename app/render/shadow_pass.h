#pragma once
// Shadow maps: the model's depth seen from each light that casts shadows (shadows.h's slots), into
// the layers of one depth texture array: one layer for a spot light (its cone) or a directional
// light (an orthographic view fitted to the model's bounding sphere), six for a point light (a
// cube's faces around it, world-aligned). The lighting programs built with SHADOWS read them
// (shaders/lighting.glsl, shadowVisibility) through the Shadows uniform block.
//
// A map is drawn again only when what it sees changed (a light, the model or its transform): an
// edit of a material, or an orbit around a scene whose lights stay put, reuses them. A scene with
// no shadowed light costs nothing here: no texture, no draw.
#include "drawn_model.h"
#include "gl_handle.h"
#include "render_frame.h"
#include "shader_program.h"
#include "shader_source.h"

#include "phong/core/scene.h"

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace phong {

inline constexpr GLuint kShadowsBinding = 2; // the Shadows uniform block
inline constexpr GLint kShadowMapUnit = 13;  // after the G-buffer's and the maps' units
inline constexpr int kShadowMapSize = 1024;  // texels on a side, every layer
inline constexpr int kShadowLayers = 6 * kMaxShadowedLights;

class ShadowPass {
public:
    explicit ShadowPass(ShaderSource source) : source_(std::move(source)) {}

    // Draws the maps that changed and uploads the Shadows block for frame `f` (whose view the
    // block's matrices start from); sets f.shadowedLights. Leaves no framebuffer bound.
    void update(const Scene& scene, RenderFrame& f, const DrawnModel& model);
    // The maps on kShadowMapUnit and the block at kShadowsBinding, for the lighting programs.
    void bind() const;
    void unbind() const;
    void reload();
    // Layers drawn since the pass was made (tests: an unchanged scene draws none).
    long layersDrawn() const { return layersDrawn_; }
    // What the user should know once: lights that ask for shadows past the last slot.
    std::vector<std::string> takeNotes() { return std::exchange(notes_, {}); }

private:
    // std140 layout of shaders/lighting.glsl's Shadows block.
    struct ShadowsStd140 {
        float eyeToWorld[16];
        float matrices[kShadowLayers][16];
        float slots[kMaxShadowedLights][4];
    };
    void ensureLayers(int layers);
    // The framebuffer, viewport, depth state and program the layers are drawn with.
    void beginDrawingLayers();
    void drawLayer(int layer, const glm::mat4& lightFromModel, const DrawnModel& model);

    ShaderSource source_;
    std::unique_ptr<ShaderProgram> program_; // built on the first shadowed frame
    GLint lightFromModel_ = -1;
    gl::Texture maps_;
    gl::Framebuffer framebuffer_;
    int layersAllocated_ = 0;
    gl::Buffer block_;
    ShadowsStd140 blockData_{};
    // What each layer last saw (its light's projection and view times the model's transform) and
    // the model it saw: a layer whose matrix and model are the same is not drawn again.
    std::array<glm::mat4, kShadowLayers> drawnWith_{};
    const void* drawnModel_ = nullptr;
    unsigned drawnGeneration_ = 0;
    long layersDrawn_ = 0;
    int leftOutSaid_ = 0; // the count of left-out lights the last note named (0: none)
    std::vector<std::string> notes_;
};

} // namespace phong
