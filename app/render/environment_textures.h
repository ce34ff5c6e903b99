#pragma once
// The scene's environment on the GPU (phong/core/environment.h): its prefiltered chain as the
// layers of one RGB16F 2D array texture (level k, n = 2^k, laid out by EnvironmentLighting), read
// by lighting.glsl under ENVIRONMENT, and the image's distribution for sampling it. Made when the environment's file changes, never
// per frame: an intensity or rotation edit is a uniform. A file that cannot be read is a problem
// (said once) and the scene is drawn without it.
#include "gl_handle.h"

#include "phong/core/environment_library.h"
#include "phong/core/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace phong {

inline constexpr GLint kEnvironmentUnit = 15; // after the measured tables' unit
inline constexpr GLint kHorizonUnit = 16;     // the horizon table beside it
// The image's distribution for sampling (EnvironmentDistribution): its radiance (RGB32F, bilinear),
// each texel's probability, the rows' CDF and each row's CDF (R32F, read texel by texel).
inline constexpr GLint kSampleRadianceUnit = 17, kSampleProbabilityUnit = 18, kSampleRowsUnit = 19, kSampleColumnsUnit = 20;
// Sample sets per pixel a measured material takes from the environment in a plain frame (the
// converged view takes kConvergedEnvironmentSets per frame, for every material).
inline constexpr int kMeasuredEnvironmentSets = 4;
inline constexpr int kConvergedEnvironmentSets = 4;

class EnvironmentTextures {
public:
    void update(const Scene& scene);
    // Where the chains come from: shared with another renderer's textures, so an environment
    // both draw is read and prefiltered once.
    void useLibrary(std::shared_ptr<EnvironmentLibrary> library) { library_ = std::move(library); }
    const std::shared_ptr<EnvironmentLibrary>& sharedLibrary() const { return library_; }
    bool ready() const { return lighting_ != nullptr; }
    void bind() const;
    // The chain and horizon table these textures hold, for the CPU's readings of the drawn
    // environment (the inspector, the fit); null while there is none.
    const std::shared_ptr<const EnvironmentLighting>& lighting() const { return lighting_; }
    std::vector<std::string> takeProblems() { return std::exchange(problems_, {}); }

private:
    void uploadDistribution(const EnvironmentDistribution& distribution);

    std::string file_; // the environment's file (or built-in name) these textures hold, or tried
    bool sun_ = false; // and whether its sun was taken out
    std::shared_ptr<const EnvironmentLighting> lighting_;
    std::shared_ptr<EnvironmentLibrary> library_ = std::make_shared<EnvironmentLibrary>();

    std::vector<std::string> problems_;
    gl::Texture texture_;
    gl::Texture horizon_; // lobeShareAbove per elevation and level: made with the first environment
    gl::Texture sampleRadiance_, sampleProbability_, sampleRows_, sampleColumns_;
};

} // namespace phong
