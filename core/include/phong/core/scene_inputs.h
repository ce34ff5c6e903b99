#pragma once
// The files a scene is drawn from, so that no file a run writes (an export and its companions, a
// render, a replay's snapshots) replaces one of them: `--export Box0.gltf --model Box.gltf` once
// replaced Box.gltf's own Box0.bin, and `--render --out wall.png` the model's texture.
#include "phong/core/scene.h"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong {

// The model file and what it names beside itself (a glTF file's buffers and images, an OBJ's
// MTL libraries and every map they name), each material's map images (an image inside a glTF
// file: that file) and the environment's image file. Files that cannot be read are left out (no
// write can destroy what is not there to read); nothing is decoded.
std::vector<std::filesystem::path> sceneInputFiles(const Scene& scene);

// The first of `inputs` that is the file `output` names (the same device and inode, so another
// spelling or a link is seen through); nullopt where `output` does not exist yet.
std::optional<std::filesystem::path> outputIsAnInput(const std::filesystem::path& output,
                                                      std::span<const std::filesystem::path> inputs);

// Throws InputError "OUTPUT is INPUT, which the scene is drawn from; choose another output" when
// a file about to be written is one the scene reads.
void refuseOverwritingSceneInputs(std::span<const std::filesystem::path> outputs, const Scene& scene);

} // namespace phong
