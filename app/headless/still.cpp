// --headless --render: one still of a model (and a preset) for scripts.
#include "exit_codes.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/command.h"
#include "phong/core/document.h"
#include "phong/core/field_schema.h"
#include "phong/core/framing.h"
#include "phong/core/light_rig.h"
#include "phong/core/measured_library.h"
#include "phong/core/measured_presets.h"
#include "phong/core/mesh.h"
#include "phong/core/preset.h"
#include "phong/core/reference.h"
#include "phong/core/scene_inputs.h"
#include "phong/core/session.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <future>
#include <memory>
#include <glm/geometric.hpp>

namespace phong {
namespace {

// --camera: a named view, or "eye=x,y,z".
Camera cameraFromOption(const std::string& option, const Scene& scene, const MeshData& mesh, float aspect) {
    if (const std::optional<CameraView> view = cameraViewFromString(option))
        return framingCamera(scene, mesh, viewDirection(*view), aspect);
    glm::vec3 eye;
    char end = 0;
    if (option.rfind("eye=", 0) == 0 &&
        std::sscanf(option.c_str() + 4, "%f,%f,%f%c", &eye.x, &eye.y, &eye.z, &end) == 3 && std::isfinite(eye.x) &&
        std::isfinite(eye.y) && std::isfinite(eye.z)) {
        const BoundingSphere sphere = modelSphere(scene, mesh);
        if (glm::length(eye - sphere.centre) <= 0.0f) throw InputError("--camera " + quote(option) + ": the eye is at the model's centre");
        Camera camera = framingCamera(scene, mesh, eye - sphere.centre, aspect);
        camera.eye = eye;
        camera.up = camera.safeUp();
        const float distance = glm::length(eye - sphere.centre);
        camera.near = std::max(std::min(distance - sphere.radius, distance * 0.01f), 1e-3f);
        camera.far = distance + sphere.radius * 2.0f + 10.0f;
        return camera;
    }
    throw InputError("--camera " + quote(option) + ": expected front, three-quarter, top or eye=x,y,z");
}

// A preset fitted to a measured material looks as fitted only with energy normalisation and its
// shading model: the scene takes them, with a note.
void takeFittedLook(Scene& scene, const std::filesystem::path& file, Diagnostics& diagnostics) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return; // a built-in preset's name
    if (const std::optional<MeasuredPreset> fitted = loadMeasuredPreset(file)) {
        const std::string changed = applyFittedLook(scene, *fitted);
        if (!changed.empty()) diagnostics.warn(file.string() + ": fitted to " + quote(fitted->source) + ": " + changed + ", as it was fitted");
    }
}

// "FILE": one material for the whole model; "ID=FILE": material ID replaced, when the scene has it.
void applyPresetOption(Scene& scene, const std::string& option, Diagnostics& diagnostics) {
    const auto equals = option.find('=');
    if (equals != std::string::npos && equals > 0 && scene.findMaterial(std::string_view(option).substr(0, equals))) {
        const std::string id = option.substr(0, equals);
        scene.material(id) = loadPresetOrBuiltin(option.substr(equals + 1), &diagnostics);
        takeFittedLook(scene, option.substr(equals + 1), diagnostics);
        return;
    }
    if (equals != std::string::npos && equals > 0 && !std::filesystem::exists(option)) {
        std::string ids;
        for (const auto& [id, m] : scene.materials) ids += (ids.empty() ? "" : ", ") + id;
        throw InputError("--preset " + quote(option) + ": the scene has no material " + quote(option.substr(0, equals)) +
                         " (it has " + ids + ")");
    }
    scene.materials = MaterialMap{{std::string(kDefaultMaterialId), loadPresetOrBuiltin(option, &diagnostics)}};
    scene.model.useMtl = false;
    scene.assign.clear();
    takeFittedLook(scene, option, diagnostics);
}

} // namespace

Scene finalSceneOf(const std::filesystem::path& path, Diagnostics& diagnostics) {
    auto session = std::make_shared<const Session>(loadSession(path, &diagnostics));
    Document document(session->scene);
    SessionPlayer player(session);
    player.rewind(document);
    while (!player.done()) player.step(document);
    return document.scene();
}

bool anyModelPixel(const Image& image, const Scene& scene) {
    const glm::vec3 background = encodeOutput(scene.output, scene.background);
    std::uint8_t bg[3];
    for (int c = 0; c < 3; ++c) bg[c] = static_cast<std::uint8_t>(std::lround(background[c] * 255.0f));
    for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(image.rgb[i + std::size_t(c)]) - int(bg[c])) > 1) return true;
    return false;
}

void applyDisplayOptions(const DisplayOptions& display, Scene& scene) {
    if (display.environment) {
        if (*display.environment == "none") {
            scene.environment = Environment{};
        } else {
            scene.environment.file = isBuiltinEnvironment(*display.environment)
                                         ? *display.environment
                                         : std::filesystem::absolute(*display.environment).lexically_normal().string();
        }
    }
    // A file that cannot be read stops a headless command (the window draws without it).
    if (scene.environment.on() && !isBuiltinEnvironment(scene.environment.file)) {
        try {
            (void)loadEnvironmentImage(scene.environment.file);
        } catch (const InputError& e) {
            throw InputError(std::string("--environment: ") + e.what());
        }
    }
    if (display.toneMap) {
        const std::optional<ToneMap> toneMap = toneMapFromString(*display.toneMap);
        if (!toneMap) throw InputError("--tone-map: \"" + *display.toneMap + "\" is not one of " + toneMapNames());
        scene.toneMap = *toneMap;
    }
    if (display.output) {
        const std::optional<OutputEncoding> output = outputFromString(*display.output);
        if (!output) throw InputError("--output: \"" + *display.output + "\" is not one of " + outputNames());
        scene.output = *output;
    }
    if (display.exposure) {
        const FieldSpec& spec = fieldSpec(sceneFields(), "exposure");
        if (!std::isfinite(*display.exposure) || *display.exposure < spec.min || *display.exposure > spec.max) {
            char text[96];
            std::snprintf(text, sizeof text, "--exposure: %g EV is outside %g to %g", static_cast<double>(*display.exposure),
                          static_cast<double>(spec.min), static_cast<double>(spec.max));
            throw InputError(text);
        }
        scene.exposure = *display.exposure;
    }
}

Scene stillScene(const StillOptions& options, MeshCache& meshes, Diagnostics& diagnostics, MeasuredLibrary* measured) {
    // The editor's new scene, so that a still and the window's File > New show the same thing.
    Scene scene = starterScene();
    if (options.session) scene = options.sessionFinal ? finalSceneOf(*options.session, diagnostics) : loadSession(*options.session, &diagnostics).scene;
    bool modelBroughtLights = false; // a glTF file's lights stay where it put them
    if (options.model) {
        // The model with its materials, as opening it in the editor gives.
        const ModelSource model{Primitive::Sphere, std::filesystem::absolute(*options.model).lexically_normal().string()};
        ModelContents contents = loadModelContents(model, &diagnostics); // a glTF file parsed once
        modelBroughtLights = !contents.lights.empty();
        meshes.put(model, std::make_shared<const MeshData>(std::move(contents.mesh)));
        LoadModelCommand(model, std::move(contents.materials), ModelMaterials::Fresh, std::move(contents.lights)).apply(scene);
    } else if (!options.session) {
        const auto primitive = primitiveFromString(options.primitive);
        if (!primitive) throw InputError("--primitive: \"" + options.primitive + "\" is not one of sphere, cube, plane, torus");
        scene.model.primitive = *primitive;
    }
    for (const std::string& preset : options.presets) applyPresetOption(scene, preset, diagnostics);
    if (options.measured) {
        // A MERL file by its absolute path, as a session keeps it.
        const std::string source =
            isMerlFile(*options.measured) ? std::filesystem::absolute(*options.measured).lexically_normal().string() : *options.measured;
        MeasuredLibrary own;
        MeasuredLibrary& library = measured ? *measured : own;
        const std::shared_ptr<const MerlTable> table = library.table(source); // a bad name or file: InputError, exit 2
        for (auto& [id, material] : scene.materials) material = measuredMaterial(material, source, *table);
    }
    if (options.lightsRig) makeApplyLightRig(lightRigFromOption(*options.lightsRig, &diagnostics))->apply(scene);
    applyDisplayOptions(options.display, scene);
    const auto mesh = meshes.get(scene.model, &diagnostics); // a broken OBJ is reported before any GL work
    const float aspect = static_cast<float>(options.common.size.width) / static_cast<float>(options.common.size.height);
    if (options.camera) {
        scene.camera = cameraFromOption(*options.camera, scene, *mesh, aspect);
    } else if (!options.session) {
        // As opening the model in the editor frames it.
        frameScene(scene, *mesh, aspect, modelBroughtLights ? LightsFollow::No : LightsFollow::Yes);
    }
    return scene;
}

int runStill(const StillOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    Diagnostics diagnostics;
    Scene scene;
    std::optional<Scene> compared; // --compare: the scene drawn left of the split
    MeshCache meshes;
    const auto measured = std::make_shared<MeasuredLibrary>(); // read once, by the scene and the renderer
    // The scene and its model are read on a thread of their own while this one starts the GL
    // context (Mesa's driver takes tens of milliseconds to load, a large OBJ longer to read): the
    // start-up is the longer of the two, not their sum. The reading touches no GL.
    auto reading = std::async(std::launch::async, [&] {
        scene = stillScene(options, meshes, diagnostics, measured.get());
        if (options.compare) {
            if (!(options.split >= 0.0f && options.split <= 1.0f))
                throw InputError("--split " + std::to_string(options.split) + ": expected a fraction of the width from 0 to 1");
            compared = scene;
            applyPresetOption(*compared, *options.compare, diagnostics);
        }
        checkWritableFile(options.outFile); // so is an output path that cannot be replaced
    });
    std::unique_ptr<HeadlessGpu> started;
    std::exception_ptr startFailure; // raised below, after the input's own errors, which come first
    try {
        started = std::make_unique<HeadlessGpu>(options.common);
    } catch (...) {
        startFailure = std::current_exception();
    }
    try {
        reading.get();
    } catch (const InputError& e) {
        report.warnings(diagnostics);
        report.error(e.what());
        return exit_code::kBadInput;
    }
    report.warnings(diagnostics);

    try {
        if (startFailure) std::rethrow_exception(startFailure);
        HeadlessGpu& gpu = *started;
        gpu.meshes() = std::move(meshes);
        gpu.renderer().useMeasuredLibrary(measured);
        // A measured material that cannot be read is the user's input to fix (exit 2), not a
        // material quietly drawn with its lobes.
        for (const auto& [id, material] : scene.materials)
            if (!material.measured.empty()) gpu.renderer().measuredLibrary().table(material.measured);
        // A measured BRDF under an environment has no prefiltered lobe: like the viewport at
        // rest, the still converges its sampled environment.
        const auto measuredUnderEnvironment = [](const Scene& s) {
            return s.environment.on() &&
                   std::any_of(s.materials.begin(), s.materials.end(), [](const auto& m) { return !m.second.measured.empty(); });
        };
        const bool converge = options.converge || measuredUnderEnvironment(scene) || (compared && measuredUnderEnvironment(*compared));
        if (converge && options.common.samples > 0)
            report.note(std::string(options.converge ? "--converge" : "a measured material under an environment") +
                        ": drawn converged, single-sampled at 16 jittered positions; --msaa does not apply");
        const auto draw = [&](const Scene& s, Image& drawn) { converge ? gpu.renderConverged(s, drawn, options.converge) : gpu.render(s, drawn); };
        // The image must not replace a file the scene is drawn from (the model's texture).
        refuseOverwritingSceneInputs(std::span(&options.outFile, 1), scene);
        if (compared) refuseOverwritingSceneInputs(std::span(&options.outFile, 1), *compared);
        Image image;
        draw(scene, image);
        if (compared) {
            Image left;
            draw(*compared, left);
            image = splitImage(left, image, static_cast<int>(std::lround(options.split * static_cast<float>(image.width))));
        }
        for (const std::string& problem : gpu.renderer().takeTextureProblems()) report.warning(problem);
        for (const std::string& note : gpu.renderer().takeNotes()) report.note(note);
        writePng(options.outFile, image);
        if (!anyModelPixel(image, scene))
            report.warning(options.outFile.string() + ": no pixel of the model is in view (the image is all background)");
    } catch (const RenderError& e) {
        report.error(std::string("cannot render: ") + e.what());
        return exit_code::kNoContext;
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    if (!options.common.quiet) out << "wrote " << printableName(options.outFile.string()) << "\n";
    return exit_code::kOk;
}

} // namespace phong
