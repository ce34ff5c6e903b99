#include "phong/core/preset.h"

#include "phong/core/atomic_file.h"
#include "phong/core/scene_json.h"

#include <algorithm>
#include <cctype>

namespace phong {

Json presetToJson(const Material& material) {
    Json j = Json{{"format", "phong-material"}, {"version", kPresetVersion}};
    j.update(toJson(material));
    return j;
}

Material presetFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    if (member(value, "format") || member(value, "version")) checkFormatHeader(value, "phong-material", kPresetVersion, place);
    return materialFromJson(value, place);
}

Material loadPreset(const std::filesystem::path& path, Diagnostics* diagnostics) {
    const Json root = readJsonFile(path);
    const JsonContext context{path.string(), path.parent_path(), diagnostics};
    const Place place(context, "");
    checkFormatHeader(root, "phong-material", kPresetVersion, place);
    return materialFromJson(root, place);
}

void savePreset(const std::filesystem::path& path, const Material& material) {
    Json j = presetToJson(material);
    makeMapFilesRelative(j, path.parent_path(), true); // the images beside it, or by relative path
    writeFileAtomically(path, jsonFileText(j, path.string()));
}

std::string presetSlug(const std::string& name) {
    std::string slug;
    for (const char c : name) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u)) {
            slug += static_cast<char>(std::tolower(u));
        } else if (!slug.empty() && slug.back() != '-') {
            slug += '-';
        }
    }
    while (!slug.empty() && slug.back() == '-') slug.pop_back();
    return slug.empty() ? "material" : slug;
}

std::vector<Material> PresetLibrary::list(Diagnostics* diagnostics) const {
    std::vector<Material> presets;
    std::error_code ec;
    if (!std::filesystem::is_directory(folder_, ec)) return presets;
    for (const auto& entry : std::filesystem::directory_iterator(folder_, ec)) {
        if (entry.path().extension() != ".json" || entry.path().filename().string().starts_with(".")) continue;
        try {
            presets.push_back(loadPreset(entry.path(), diagnostics));
        } catch (const InputError& e) {
            if (diagnostics) diagnostics->warn(std::string(e.what()) + " (preset skipped)");
        }
    }
    std::sort(presets.begin(), presets.end(), [](const Material& a, const Material& b) { return a.name < b.name; });
    return presets;
}

std::filesystem::path PresetLibrary::pathFor(const std::string& name) const {
    return folder_ / (presetSlug(name) + ".json");
}

bool PresetLibrary::contains(const std::string& name) const {
    std::error_code ec;
    return std::filesystem::exists(pathFor(name), ec);
}

void PresetLibrary::save(const Material& material) const {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw InputError(located(folder_.string(), "cannot create the preset folder: " + ec.message()));
    savePreset(pathFor(material.name), material);
}

bool PresetLibrary::remove(const std::string& name) const {
    std::error_code ec;
    return std::filesystem::remove(pathFor(name), ec);
}

Material PresetLibrary::rename(const std::string& from, const std::string& to) const {
    if (to.empty()) throw InputError("a preset needs a name");
    const std::filesystem::path oldFile = pathFor(from), newFile = pathFor(to);
    if (newFile != oldFile && contains(to))
        throw InputError(located(newFile.string(), "a preset named \"" + to + "\" is already there"));
    Material preset = loadPreset(oldFile);
    preset.name = to;
    save(preset); // first: a failure here leaves the old file as it was
    if (newFile != oldFile) remove(from);
    return preset;
}

std::string PresetLibrary::unusedName(const std::string& base) const {
    const std::string name = base.empty() ? "preset" : base;
    if (!contains(name)) return name;
    for (int i = 2;; ++i) {
        std::string numbered = name + " " + std::to_string(i);
        if (!contains(numbered)) return numbered;
    }
}

const Material* findBuiltinMaterial(const std::string& name) {
    const std::string slug = presetSlug(name);
    for (const Material& m : builtinMaterials())
        if (presetSlug(m.name) == slug) return &m;
    return nullptr;
}

std::string builtinMaterialNames() {
    std::string names;
    for (const Material& m : builtinMaterials()) names += (names.empty() ? "" : ", ") + m.name;
    return names;
}

Material loadPresetOrBuiltin(const std::filesystem::path& path, Diagnostics* diagnostics) {
    std::error_code ec;
    // A name with a folder or an extension is a file, whatever the built-in presets are called.
    const bool looksLikeAFile = path.has_parent_path() || path.has_extension();
    if (std::filesystem::symlink_status(path, ec).type() != std::filesystem::file_type::not_found || looksLikeAFile)
        return loadPreset(path, diagnostics);
    if (const Material* builtin = findBuiltinMaterial(path.string())) return *builtin;
    throw InputError(located(path.string(), "no such file, nor a built-in preset (" + builtinMaterialNames() + ")"));
}

} // namespace phong
