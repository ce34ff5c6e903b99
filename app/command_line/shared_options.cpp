// The options several commands read: the output and its size, what is drawn (the scene
// options), how it is shown (the display options). Each command's own are in its file.
#include "command_line.h"

#include "phong/core/light_rig.h"

#include <cmath>

namespace phong {

const CLI::Validator& finiteNumber() {
    static const CLI::Validator validator(
        [](const std::string& text) {
            double value = 0.0;
            try {
                value = std::stod(text);
            } catch (const std::exception&) {
                return std::string("not a number: ") + text;
            }
            return std::isfinite(value) ? std::string() : std::string("not a finite number: ") + text;
        },
        "FINITE");
    return validator;
}

void addCommonOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "Every headless command";
    app.add_flag("--headless", c.headless, "Run without a window, in an EGL context")->group(group);
    app.add_option("--out", c.out, "Headless: output folder (--replay) or PNG file (--render)")->group(group);
    app.add_option("--size", c.size, "Headless: image size WxH")->capture_default_str()->group(group);
    app.add_option("--msaa", c.msaa, "Headless: MSAA samples, up to the GL's GL_MAX_SAMPLES (0 keeps test images exact)")
        ->capture_default_str()
        ->check(CLI::Range(0, 256))
        ->group(group);
    app.add_flag("--markers", c.markers, "Headless: draw light markers")->group(group);
    app.add_flag("--quiet", c.quiet, "Print nothing but errors")->group(group);
    app.add_option("--shader-dir", c.shaderDir, "Read GLSL from this folder instead of the embedded copies (F5 reloads)")->group(group);
}

void addSceneOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "What is drawn (--render, --fit, --export, --bench)";
    SceneArgs& s = c.scene;
    app.add_option("--model", s.model, "--render, --bench, --fit, --export: an OBJ or glTF (.gltf, .glb) file")->group(group);
    app.add_option("--primitive", s.primitive, "--render: sphere, cube, plane or torus")->capture_default_str()->group(group);
    app.add_option("--preset", s.presets,
                   "--render: a material preset file for every part, or ID=FILE to replace the material ID only (repeatable)")
        ->group(group);
    app.add_option("--camera", s.camera,
                   "--render: front, three-quarter (the default: azimuth 30, elevation 25 degrees) or top, the "
                   "model framed from there; or eye=x,y,z")
        ->group(group);
    app.add_option("--lights-rig", s.lightsRig,
                   ("--render, --fit: the lights and ambient of a built-in rig (" + builtinLightRigNames() +
                    "; none: no light, a model's own included, and ambient 0) or of a phong-lights file"))
        ->group(group);
    app.add_option("--scene", s.sceneSession, "--fit, --render: the final scene of this session (instead of --model or --primitive)")
        ->group(group);
    app.add_option("--material", s.material,
                   "--fit: the id of the material fitted (default: the one most pixels show); --export-material: the one written")
        ->group(group);
}

void addDisplayOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "How it is shown";
    DisplayArgs& d = c.display;
    app.add_option("--environment", d.environment,
                   "--render, --fit, --bench: light from studio or sky (built in), an .hdr, .png or .jpg panorama, or none")
        ->group(group);
    app.add_option("--tone-map", d.toneMap, "--render, --fit, --bench: none, neutral, aces or agx (default: the scene's)")->group(group);
    app.add_option("--exposure", d.exposure, "--render, --fit, --bench: EV, the light times 2^EV before the tone map")->group(group);
    app.add_option("--output", d.output, "--render, --fit, --bench: linear or srgb (default: the scene's)")->group(group);
    app.add_option("--shading", c.shading, "--lobe, --fit-measured: phong or blinn-phong")->capture_default_str()->group(group);
    app.add_flag("--converge", c.converge,
                 "--render, --bench --viewport: the viewport's converged view at rest: the environment sampled over "
                 "256 frames, exact to about 1/255 (a measured material under an environment is always drawn so)")
        ->group(group);
}

void readGivenOptions(const CLI::App& app, CommandLine& c) {
    c.sizeGiven = app.count("--size") > 0;
    c.display.exposureGiven = app.count("--exposure") > 0;
    c.scene.materialGiven = app.count("--material") > 0;
    c.replay.inspectGiven = app.count("--inspect") > 0;
    for (const CLI::Option* option : app.get_options())
        if (option->count() > 0) c.given.push_back(option->get_name());
}

DisplayOptions displayOptionsOf(const DisplayArgs& a) {
    DisplayOptions d;
    if (!a.toneMap.empty()) d.toneMap = a.toneMap;
    if (!a.environment.empty()) d.environment = a.environment;
    if (!a.output.empty()) d.output = a.output;
    if (a.exposureGiven) d.exposure = static_cast<float>(a.exposure);
    return d;
}

} // namespace phong
