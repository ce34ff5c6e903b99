#pragma once
// The scene's lights and materials as the lighting programs read them: two std140 uniform
// buffers (shaders/lighting.glsl's Lights and Materials blocks), rewritten each draw from
// preallocated staging arrays. An edit of a light or a material is this upload and nothing more.
#include "drawn_model.h"
#include "gl_handle.h"
#include "measured_textures.h"
#include "render_frame.h"

#include "phong/core/scene.h"

#include <array>

namespace phong {

inline constexpr GLuint kLightsBinding = 0;
inline constexpr GLuint kMaterialsBinding = 1;
inline constexpr GLuint kEmissionsBinding = 3; // after the Shadows block's (shadow_pass.h)

class SceneUniforms {
public:
    SceneUniforms();

    // The enabled lights in eye space, packed at the front (sets f.lightCount, the programs'
    // loop bound). A solo light leaves the others dark in their places.
    void uploadLights(const Scene& scene, RenderFrame& f);
    // Every material in the scene's id order, and each part's index into them (model.partMaterials()).
    // With `measured`, a measured material carries its table there (else -1: drawn with its lobes).
    void uploadMaterials(const Scene& scene, DrawnModel& model, const MeasuredTextures* measured = nullptr);

private:
    // std140 layout of shaders/lighting.glsl's Material.
    struct MaterialStd140 {
        float ambient[4];   // Oa, ka
        float diffuse[4];   // Od, kd
        float specular[4];  // Os, ks
        float shininess[4]; // n, d, the measured table (-1: none), the specular lobe constant (0: not normalised)
    };
    // std140 layout of shaders/lighting.glsl's Light.
    // lighting.glsl's Light: position (w 1) or the direction toward the light (w 0), ld and ls
    // with the spot cone's scale and offset in their w, the spot's axis, and the attenuation as
    // (c0, c1, c2, k): f = k / max(1, c0 + c1 d + c2 d^2).
    struct LightStd140 {
        float positionEye[4];
        float ld[4];
        float ls[4];
        float axis[4];
        float falloff[4];
    };

    gl::Buffer lightBuffer_;
    std::array<LightStd140, kMaxLights> lightData_{}; // staging, reused every frame
    gl::Buffer materialBuffer_;
    gl::Buffer emissionBuffer_;
    std::array<std::array<float, 4>, kMaxMaterials> emissionData_{}; // std140 vec4 per material: Ke
    std::array<MaterialStd140, kMaxMaterials> materialData_{}; // staging, reused every frame
};

} // namespace phong
