#pragma once
// The scene's environment on the GPU (phong/core/environment.h): its prefiltered chain as the
// layers of one RGB16F 2D array texture (level k, n = 4^k, each resampled to the largest level's
// size), read by lighting.glsl under ENVIRONMENT. Made when the environment's file changes, never
// per frame: an intensity or rotation edit is a uniform. A file that cannot be read is a problem
// (said once) and the scene is drawn without it.
#include "gl_handle.h"

#include "phong/core/environment.h"
#include "phong/core/scene.h"

#include <string>
#include <vector>

namespace phong {

inline constexpr GLint kEnvironmentUnit = 14; // after the measured tables' unit
inline constexpr GLint kHorizonUnit = 15;     // the horizon table beside it
inline constexpr int kHorizonElevations = 48; // the table's rows: elevations from -90 to 90 degrees

class EnvironmentTextures {
public:
    void update(const Scene& scene);
    bool ready() const { return ready_; }
    void bind() const;
    std::vector<std::string> takeProblems() { return std::exchange(problems_, {}); }

private:
    std::string file_; // the environment's file (or built-in name) these textures hold, or tried
    bool ready_ = false;

    std::vector<std::string> problems_;
    gl::Texture texture_;
    gl::Texture horizon_; // lobeShareAbove per elevation and level: made with the first environment
};

} // namespace phong
