// --headless --render: one still of a model (and a preset) for scripts.
#include "exit_codes.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"

#include "phong/core/preset.h"
#include "phong/core/session.h"

namespace phong {

int runStill(const StillOptions& options, std::ostream& out, std::ostream& err) {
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
    } catch (const InputError& e) {
        for (const auto& w : diagnostics.warnings) err << "phong-editor: warning: " << w << "\n";
        err << "phong-editor: " << e.what() << "\n";
        return exit_code::kBadInput;
    }
    for (const auto& w : diagnostics.warnings) err << "phong-editor: warning: " << w << "\n";

    try {
        HeadlessGpu gpu(options.common);
        gpu.meshes() = std::move(meshes);
        Image image;
        gpu.render(scene, image);
        writePng(options.outFile, image);
    } catch (const RenderError& e) {
        err << "phong-editor: cannot render: " << e.what() << "\n";
        return exit_code::kNoContext;
    } catch (const InputError& e) {
        err << "phong-editor: " << e.what() << "\n";
        return exit_code::kBadInput;
    }
    if (!options.common.quiet) out << "wrote " << options.outFile.string() << "\n";
    return exit_code::kOk;
}

} // namespace phong
