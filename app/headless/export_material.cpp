// --headless --export-material FORMAT: one material written for use elsewhere (a GLSL fragment
// shader, an MTL block, three.js's MeshPhongMaterial JSON), from a preset or from a session's final scene. No GL context: a format
// needs none. Refuses what it cannot write with exit 2 before reading anything.
#include "exit_codes.h"
#include "headless.h"
#include "option_checks.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/glsl_export.h"
#include "phong/core/mtl.h"
#include "phong/core/preset.h"
#include "phong/core/three_export.h"

#include <array>
#include <string_view>

namespace phong {
namespace {

// The formats, one table: the flag's value and what it writes.
constexpr std::array<std::string_view, 3> kMaterialFormats = {"glsl", "mtl", "three"};

std::string formatNames() {
    std::string names;
    for (const std::string_view f : kMaterialFormats) names += (names.empty() ? "" : ", ") + std::string(f);
    return names;
}

} // namespace

int runExportMaterial(const ExportMaterialOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    if (std::find(kMaterialFormats.begin(), kMaterialFormats.end(), options.format) == kMaterialFormats.end()) {
        report.error("--export-material takes " + formatNames() + ", not \"" + options.format + "\"");
        return exit_code::kBadInput;
    }
    const bool fromPreset = !options.presets.empty(), fromScene = options.scene.has_value();
    if (fromPreset == fromScene || options.presets.size() > 1 || options.outFile.empty() ||
        (options.material && !fromScene)) {
        report.error("--export-material needs --out FILE and either one --preset P or --scene S (with --material ID "
                     "for one of its materials)");
        return exit_code::kBadInput;
    }
    std::vector<std::filesystem::path> inputs;
    if (fromPreset) inputs.push_back(presetOptionFile(options.presets.front()));
    if (fromScene) inputs.push_back(*options.scene);
    if (const auto same = outputIsAnInput(options.outFile, inputs)) {
        report.error("--out " + options.outFile.string() + " is the input " + same->string() + ": it would be overwritten");
        return exit_code::kBadInput;
    }
    try {
        checkWritableFile(options.outFile);
        Diagnostics diagnostics;
        Scene scene = fromScene ? finalSceneOf(*options.scene, diagnostics) : defaultScene();
        Material material;
        if (fromPreset) {
            material = loadPresetOrBuiltin(options.presets.front(), &diagnostics);
        } else {
            const std::string id = options.material.value_or(std::string(kDefaultMaterialId));
            const auto found = scene.materials.find(id);
            if (found == scene.materials.end()) {
                std::string ids;
                for (const auto& [each, m] : scene.materials) ids += (ids.empty() ? "" : ", ") + each;
                report.error("--material: " + options.scene->string() + " has no material \"" + id + "\" (it has " + ids + ")");
                return exit_code::kBadInput;
            }
            material = found->second;
            // A model's own materials are the ones its parts use; `default` may be none of them.
            if (!options.material && scene.materials.size() > 1) {
                std::string others;
                for (const auto& [each, m] : scene.materials)
                    if (each != id) others += (others.empty() ? "" : ", ") + quote(each);
                report.note("no --material: wrote \"" + id + "\"; the scene also has " + others + " (--material ID picks one)");
            }
        }
        report.warnings(diagnostics);
        std::string text;
        if (options.format == "glsl") {
            text = materialToGlsl(material, scene);
        } else if (options.format == "mtl") {
            text = materialToMtl(material, options.outFile.parent_path());
        } else {
            const ThreeExport three = materialToThreeJson(material);
            for (const std::string& note : three.notes) report.note(note);
            text = three.json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
        }
        writeFileAtomically(options.outFile, text);
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    if (!options.common.quiet) out << "wrote " << printableName(options.outFile.string()) << "\n";
    return exit_code::kOk;
}

} // namespace phong
