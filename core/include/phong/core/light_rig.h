#pragma once
// Light rigs: a set of lights and the ambient, applied to a scene as one edit, so a material can
// be judged under several lightings in a second. Built-in rigs by name, or `phong-lights` files
// (docs/file-formats.md, "Light rig").
#include "phong/core/command.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace phong {

inline constexpr int kLightRigVersion = 1;
inline constexpr const char* kNoLightsRigName = "none";

struct LightRig {
    std::string name;
    glm::vec3 ambient{0.2f};
    std::vector<Light> lights;
    bool operator==(const LightRig&) const = default;
};

// The built-in rigs, in the order the Lighting panel cycles them: "default" (the editor's new
// scene's), "three-point" (key, fill, rim), "studio" (a large soft key from above and a low fill),
// "sun-and-sky" (a directional sun and a blue ambient), "headlight" (one light at the eye) and
// "none" (no light and no ambient: what an environment alone gives).
const std::vector<LightRig>& builtinLightRigs();
std::string builtinLightRigNames(); // ", "-separated
const LightRig* findBuiltinLightRig(std::string_view name);

// A `phong-lights` file: InputError naming the file and the problem. Saved atomically.
LightRig loadLightRig(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
void saveLightRig(const std::filesystem::path& path, const LightRig& rig);
// `--lights-rig NAME|FILE`: a built-in rig's name, or else a file.
LightRig lightRigFromOption(const std::string& option, Diagnostics* diagnostics = nullptr);

// The scene's lights and ambient as a rig named `name`.
LightRig lightRigOf(const Scene& scene, std::string name);
// Applying `rig`: the lights and the ambient replaced, one undo step and one session event.
std::unique_ptr<Command> makeApplyLightRig(const LightRig& rig);

} // namespace phong
