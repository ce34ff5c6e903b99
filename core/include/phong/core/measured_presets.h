#pragma once
// Presets fitted to measured materials (measured_fit.h): a phong-material preset with one more
// object, "measured_fit", saying what it was fitted to and how well (docs/file-formats.md):
//   "measured_fit": {"source": "blue-metallic-paint", "shading": "blinn-phong", "error": 0.41,
//                    "ngan_error": 0.52}
// Its colours are albedos of the energy-normalised lobes: it looks as fitted with the scene's
// normalize_energy on and its shading model. The project ships 200 (data/measured/presets/: a
// Phong and a Blinn-Phong fit of each of the 100 materials), made by `--headless --fit-measured`.
#include "phong/core/json_place.h"
#include "phong/core/material.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phong {

struct MeasuredPreset {
    Material material;
    std::string source;                   // the measured material: a shipped name or a .binary file
    ShadingModel shading = ShadingModel::BlinnPhong;
    double error = 0.0;                   // Ngan's error of the fit (measured_fit.h)
    std::optional<double> nganError;      // of Ngan et al.'s published parameters, read with this shading's cosine
};

Json toJson(const MeasuredPreset& preset);
// A preset file's "measured_fit", or nullopt for a plain preset. InputError for a broken one.
std::optional<MeasuredPreset> measuredPresetFromJson(const Json& root, const Place& place);
void saveMeasuredPreset(const std::filesystem::path& path, const MeasuredPreset& preset); // atomic
// The preset file at `path` when it is one fitted to a measured material; nullopt for a plain
// preset (or no file: a built-in name). InputError for a file that cannot be read.
std::optional<MeasuredPreset> loadMeasuredPreset(const std::filesystem::path& path);
// What a fitted preset needs of the scene to look as fitted: energy normalisation on and its
// shading model. Returns what it changed, for a note ("" when nothing).
std::string applyFittedLook(Scene& scene, const MeasuredPreset& preset);

// The shipped presets (embedded from data/measured/presets), by source, then Phong before Blinn-Phong.
const std::vector<MeasuredPreset>& shippedMeasuredPresets();
// The file name a shipped preset has: "<source>.<shading>.json".
std::string measuredPresetFileName(const std::string& source, ShadingModel shading);

} // namespace phong
