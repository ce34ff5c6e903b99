#include "shadow_pass.h"

#include "phong/core/shadows.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

const std::vector<std::string> kVertexFiles = {"shadow_depth.vert"};
const std::vector<std::string> kFragmentFiles = {"shadow_depth.frag"};

// A cube's faces as GL orders them (+X -X +Y -Y +Z -Z): the way each looks, and its up.
constexpr glm::vec3 kFaceDirections[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
constexpr glm::vec3 kFaceUps[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};

// Slope-scaled depth bias of the shadow pass (glPolygonOffset's factor and units): with the
// shader's normal offset, no acne on the shared models, and the shadow starts where the
// occluder meets its receiver (no gap a user sees at 1024 texels).
constexpr float kOffsetFactor = 1.5f, kOffsetUnits = 2.0f;

struct Sphere {
    glm::vec3 centre;
    float radius;
};

// The model's bounding sphere in the world (of its box's corners through worldFromModel).
Sphere worldSphere(const Bounds& b, const glm::mat4& worldFromModel) {
    const glm::vec3 centre = glm::vec3(worldFromModel * glm::vec4((b.min + b.max) * 0.5f, 1.0f));
    float radius = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p(corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y, corner & 4 ? b.max.z : b.min.z);
        radius = std::max(radius, glm::length(glm::vec3(worldFromModel * glm::vec4(p, 1.0f)) - centre));
    }
    return {centre, std::max(radius, 1e-4f)};
}

// An up vector for a view along unit `direction`.
glm::vec3 upFor(glm::vec3 direction) {
    return std::abs(direction.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

// Near and far planes of a perspective view from `eye` that holds the sphere: the far one just
// past it, the near one as far out as the sphere allows (at least 1/500 of the far one, for
// the depth buffer's precision; a light inside the model sees nothing nearer than that).
std::pair<float, float> depthRange(glm::vec3 eye, const Sphere& s) {
    const float distance = glm::length(s.centre - eye);
    const float farPlane = (distance + s.radius) * 1.01f;
    return {std::max(distance - s.radius, farPlane * 0.002f), farPlane};
}

// The views a light's shadow map layers are drawn from (six for a point light's cube, one for a
// spot or a directional light), with the span of a texel at unit distance (perspective) or in
// world units (orthographic), which the filter's offsets scale by.
struct LightViews {
    std::array<glm::mat4, 6> lightFromWorld;
    int count = 0;
    float texelSpan = 0.0f;
    bool perspective = false;
};

LightViews lightViews(const Light& light, glm::vec3 position, glm::vec3 direction, const Sphere& sphere) {
    LightViews views;
    if (light.kind == LightKind::Directional) {
        // Orthographic, along the light, holding the model's bounding sphere.
        const glm::vec3 eye = sphere.centre - direction * (2.0f * sphere.radius);
        const float r = sphere.radius;
        views.texelSpan = 2.0f * r / static_cast<float>(kShadowMapSize);
        views.lightFromWorld[0] = glm::ortho(-r, r, -r, r, 0.9f * r, 3.1f * r) * glm::lookAt(eye, sphere.centre, upFor(direction));
        views.count = 1;
        return views;
    }
    const auto [nearPlane, farPlane] = depthRange(position, sphere);
    // A cube face reaches two texels past 90 degrees, so the filter's taps at its edge stay
    // inside it; a spot's map holds its cone (up to 80 degrees off its axis).
    constexpr float kDegrees = 3.14159265358979f / 180.0f;
    const float tanHalf = light.kind == LightKind::Point
                              ? 1.0f + 4.0f / static_cast<float>(kShadowMapSize)
                              : std::tan(std::min(std::max(light.outerDeg, light.innerDeg) + 2.0f, 80.0f) * kDegrees);
    const glm::mat4 projection = glm::perspective(2.0f * std::atan(tanHalf), 1.0f, nearPlane, farPlane);
    views.texelSpan = 2.0f * tanHalf / static_cast<float>(kShadowMapSize);
    views.perspective = true;
    if (light.kind == LightKind::Point) {
        for (std::size_t face = 0; face < 6; ++face)
            views.lightFromWorld[face] = projection * glm::lookAt(position, position + kFaceDirections[face], kFaceUps[face]);
        views.count = 6;
    } else {
        views.lightFromWorld[0] = projection * glm::lookAt(position, position + direction, upFor(direction));
        views.count = 1;
    }
    return views;
}

} // namespace

void ShadowPass::ensureLayers(int layers) {
    if (layers <= layersAllocated_) return;
    if (!maps_) {
        maps_ = gl::Texture::create();
        framebuffer_ = gl::Framebuffer::create();
        block_ = gl::Buffer::create();
        glBindBuffer(GL_UNIFORM_BUFFER, block_.id());
        glBufferData(GL_UNIFORM_BUFFER, sizeof(blockData_), nullptr, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_UNIFORM_BUFFER, 0);
    }
    glBindTexture(GL_TEXTURE_2D_ARRAY, maps_.id());
    // 32-bit float depth: the same frame time as 24-bit on llvmpipe (--bench --shadows), and
    // finer steps far from a point light, whose maps reach across the whole model.
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, kShadowMapSize, kShadowMapSize, layers, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float farthest[4] = {1.0f, 1.0f, 1.0f, 1.0f}; // outside a map: nothing in front, lit
    glTexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, farthest);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    layersAllocated_ = layers;
    drawnModel_ = nullptr; // the new storage holds nothing yet
}

void ShadowPass::beginDrawingLayers() {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    glViewport(0, 0, kShadowMapSize, kShadowMapSize);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE); // both sides cast: open meshes have no outside
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kOffsetFactor, kOffsetUnits);
    program_->use();
}

void ShadowPass::update(const Scene& scene, RenderFrame& f, const DrawnModel& model) {
    f.shadowedLights = 0;
    int layers = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (shadowSlot(scene, i) < 0) continue;
        layers += scene.lights[i].kind == LightKind::Point ? 6 : 1;
        ++f.shadowedLights;
    }
    const int leftOut = shadowedLightsLeftOut(scene);
    if (leftOut != leftOutSaid_ && leftOut > 0)
        notes_.push_back(std::to_string(leftOut) + (leftOut == 1 ? " light asks" : " lights ask") + " for shadows past the first " +
                         std::to_string(kMaxShadowedLights) + " that cast them: drawn unshadowed");
    leftOutSaid_ = leftOut;
    if (f.shadowedLights == 0 || !model) return;
    ensureLayers(layers);
    if (!program_) {
        program_ = std::make_unique<ShaderProgram>("shadow map program", source_.compose({}, kVertexFiles),
                                                   source_.compose({}, kFragmentFiles), kVertexFiles, kFragmentFiles);
        lightFromModel_ = program_->uniform("uLightFromModel");
    }
    const glm::mat4 worldFromModel = scene.transform.matrix() * model.normalization();
    const Sphere sphere = worldSphere(model.bounds(), worldFromModel);
    const glm::mat4 worldFromEye = glm::inverse(f.view);
    const bool sameModel = drawnModel_ == &model && drawnGeneration_ == model.generation();
    std::copy_n(glm::value_ptr(worldFromEye), 16, blockData_.eyeToWorld);

    // The pass's state is set before the first layer that needs drawing, and not at all when
    // none does (a still frame).
    bool drawing = false;
    const auto beginDrawing = [&] {
        if (!drawing) beginDrawingLayers();
        drawing = true;
    };

    int layer = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const int slot = shadowSlot(scene, i);
        if (slot < 0) continue;
        const Light& light = scene.lights[i];
        float* slotData = blockData_.slots[slot];
        slotData[0] = static_cast<float>(layer);
        slotData[1] = light.kind == LightKind::Point ? 1.0f : 0.0f;
        const glm::vec3 position = lightWorldPosition(light, scene.camera);
        const glm::vec3 direction = lightWorldDirection(light, scene.camera);
        const auto addLayer = [&](const glm::mat4& lightFromWorld) {
            const glm::mat4 lightFromModel = lightFromWorld * worldFromModel;
            if (!sameModel || drawnWith_[static_cast<std::size_t>(layer)] != lightFromModel) {
                beginDrawing();
                drawLayer(layer, lightFromModel, model);
                drawnWith_[static_cast<std::size_t>(layer)] = lightFromModel;
            }
            std::copy_n(glm::value_ptr(lightFromWorld * worldFromEye), 16, blockData_.matrices[layer]);
            ++layer;
        };
        const LightViews views = lightViews(light, position, direction, sphere);
        slotData[2] = views.texelSpan;
        slotData[3] = views.perspective ? 1.0f : 0.0f;
        for (int view = 0; view < views.count; ++view) addLayer(views.lightFromWorld[static_cast<std::size_t>(view)]);
    }
    drawnModel_ = &model;
    drawnGeneration_ = model.generation();
    if (drawing) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glUseProgram(0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    glBindBuffer(GL_UNIFORM_BUFFER, block_.id());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof(blockData_), &blockData_);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

void ShadowPass::drawLayer(int layer, const glm::mat4& lightFromModel, const DrawnModel& model) {
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, maps_.id(), 0, layer);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUniformMatrix4fv(lightFromModel_, 1, GL_FALSE, glm::value_ptr(lightFromModel));
    model.mesh().draw();
    ++layersDrawn_;
}

void ShadowPass::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, kShadowsBinding, block_.id());
    glActiveTexture(GL_TEXTURE0 + kShadowMapUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, maps_.id());
    glActiveTexture(GL_TEXTURE0);
}

void ShadowPass::unbind() const {
    glActiveTexture(GL_TEXTURE0 + kShadowMapUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    glActiveTexture(GL_TEXTURE0);
}

void ShadowPass::reload() {
    if (!program_) return;
    auto rebuilt = std::make_unique<ShaderProgram>("shadow map program", source_.compose({}, kVertexFiles),
                                                   source_.compose({}, kFragmentFiles), kVertexFiles, kFragmentFiles);
    program_ = std::move(rebuilt);
    lightFromModel_ = program_->uniform("uLightFromModel");
    drawnModel_ = nullptr; // a changed shader may draw differently
}

} // namespace phong
