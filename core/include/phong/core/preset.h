#pragma once
// Material presets: the phong-material file format (docs/file-formats.md), the built-in library
// of classic materials and the user's own preset folder.
#include "phong/core/diagnostics.h"
#include "phong/core/json_place.h"
#include "phong/core/material.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phong {

inline constexpr int kPresetVersion = 1;

// {"format": "phong-material", "version": 1, "name": ..., "Oa": [r,g,b], ..., "n": n}
Json presetToJson(const Material& material);
// Accepts a full preset file or, inline in a session, the same object without the header.
Material presetFromJson(const Json& value, const Place& place);

Material loadPreset(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
void savePreset(const std::filesystem::path& path, const Material& material); // atomic

// The classic OpenGL-era material table (brass ... yellow rubber), split into O and k.
const std::vector<Material>& builtinMaterials();

// The built-in preset called `name`, compared by slug ("Black plastic", "black-plastic" and
// "BLACK PLASTIC" are one), or nullptr.
const Material* findBuiltinMaterial(const std::string& name);
// Every built-in preset's name, ", "-separated, for messages.
std::string builtinMaterialNames();

// A preset by file or by built-in name, wherever a preset file is taken (--preset, --compare,
// --fit --preset, --lobe, a session's load_preset "file"): the file when one is there, else the
// built-in preset of that name; neither is InputError "P: no such file, nor a built-in preset
// (Brass, Bronze, ...)".
Material loadPresetOrBuiltin(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);

// A folder of preset files, one "<slug>.json" per material name.
class PresetLibrary {
public:
    explicit PresetLibrary(std::filesystem::path folder) : folder_(std::move(folder)) {}

    const std::filesystem::path& folder() const { return folder_; }
    // The presets in the folder, sorted by name. A broken file is left out and reported.
    std::vector<Material> list(Diagnostics* diagnostics = nullptr) const;
    std::filesystem::path pathFor(const std::string& name) const;
    bool contains(const std::string& name) const;
    // Creates the folder as needed; writes atomically.
    void save(const Material& material) const;
    // True when a file was removed.
    bool remove(const std::string& name) const;
    // Gives the preset `from` the name `to`: written under the new name, then the old file goes.
    // InputError when `from` cannot be read or another preset already has `to`'s file (a change
    // of case or punctuation that keeps the file is allowed). Returns the renamed preset.
    Material rename(const std::string& from, const std::string& to) const;
    // `base`, or "`base` 2", "`base` 3", ...: the first name whose file is free.
    std::string unusedName(const std::string& base) const;

private:
    std::filesystem::path folder_;
};

// "Polished Gold!" -> "polished-gold": a file name that is safe on every platform.
std::string presetSlug(const std::string& name);

} // namespace phong
