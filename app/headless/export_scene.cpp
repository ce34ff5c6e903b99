// --headless --export OUT.gltf|OUT.glb|OUT.obj: the scene --render would draw for the same
// options (its model, materials, lights and camera), written for other programs (gltf.h,
// obj_export.h). No GL context: writing needs none. Refuses what it cannot write with exit 2
// before reading anything.
#include "exit_codes.h"
#include "headless.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/gltf.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/obj_export.h"

#include <array>
#include <string_view>

namespace phong {
namespace {

// The containers, one table: the extension and the files written beside it.
struct ExportFormat {
    std::string_view extension;
    std::string_view companion; // the other file written next to it ("" for none)
};
constexpr std::array<ExportFormat, 3> kSceneFormats = {{{".gltf", ".bin"}, {".glb", ""}, {".obj", ".mtl"}}};

const ExportFormat* formatOf(const std::filesystem::path& path) {
    const std::string extension = lowerExtension(path);
    for (const ExportFormat& f : kSceneFormats)
        if (f.extension == extension) return &f;
    return nullptr;
}

} // namespace

int runExportScene(const ExportSceneOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.still.common.quiet);
    const ExportFormat* format = formatOf(options.outFile);
    if (!format) {
        report.error("--export " + options.outFile.string() + ": the file name must end in .gltf, .glb or .obj");
        return exit_code::kBadInput;
    }
    try {
        checkWritableFile(options.outFile);
        if (!format->companion.empty())
            checkWritableFile(std::filesystem::path(options.outFile).replace_extension(std::string(format->companion)));
        Diagnostics diagnostics;
        MeshCache meshes;
        const Scene scene = stillScene(options.still, meshes, diagnostics);
        const std::shared_ptr<const MeshData> mesh = meshes.get(scene.model, &diagnostics);
        report.warnings(diagnostics);
        const std::vector<std::string> notes = format->extension == ".obj" ? writeObj(scene, *mesh, options.outFile, options.maps)
                                                                           : writeGltf(scene, *mesh, options.outFile);
        for (const std::string& note : notes) report.note(note);
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    if (!options.still.common.quiet) out << "wrote " << printableName(options.outFile.string()) << "\n";
    return exit_code::kOk;
}

} // namespace phong
