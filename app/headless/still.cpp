// --headless --render: one still of a model (and a preset) for scripts.
#include "exit_codes.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/preset.h"
#include "phong/core/session.h"

namespace phong {

int runStill(const StillOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    Diagnostics diagnostics;
    Scene scene = defaultScene();
    MeshCache meshes;
    try {
        if (options.session) scene = loadSession(*options.session, &diagnostics).scene;
        if (options.model) {
            scene.model = ModelSource{Primitive::Sphere, std::filesystem::absolute(*options.model).lexically_normal().string()};
        } else if (!options.session) {
            const auto primitive = primitiveFromString(options.primitive);
            if (!primitive) throw InputError("--primitive: \"" + options.primitive + "\" is not one of sphere, cube, plane, torus");
            scene.model.primitive = *primitive;
        }
        if (options.preset) scene.material = loadPreset(*options.preset, &diagnostics);
        meshes.get(scene.model, &diagnostics); // a broken OBJ is reported before any GL work
        checkWritableFile(options.outFile);    // so is an output path that cannot be replaced
    } catch (const InputError& e) {
        report.warnings(diagnostics);
        report.error(e.what());
        return exit_code::kBadInput;
    }
    report.warnings(diagnostics);

    try {
        HeadlessGpu gpu(options.common);
        gpu.meshes() = std::move(meshes);
        Image image;
        gpu.render(scene, image);
        writePng(options.outFile, image);
    } catch (const RenderError& e) {
        report.error(std::string("cannot render: ") + e.what());
        return exit_code::kNoContext;
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    if (!options.common.quiet) out << "wrote " << printable(options.outFile.string()) << "\n";
    return exit_code::kOk;
}

} // namespace phong
