// phong-editor: the command line. Without --headless it opens the editor window; with it, one of
// --replay, --render or --bench runs in a windowless EGL context. Exit codes: headless/exit_codes.h.
#include "editor_window.h"
#include "exit_codes.h"
#include "headless.h"
#include "option_checks.h"

#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"
#include "phong/core/light.h"
#include "phong/core/light_rig.h"
#include "phong/core/measured_library.h"
#include "phong/core/obj_export.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace {

struct CommandLine {
    std::string file;
    bool headless = false;
    std::vector<std::string> presets;
    std::string replay, out, size = "512x512", expect, model, primitive = "sphere", shaderDir, screenshot, camera, windowSize, frameLog,
        lightsRig;
    std::string exportMaps = "copy";
    std::string inspect, compare, shading = "phong", reference, mask, sceneSession, material, exportMaterial, exportScene;
    std::string fitMeasured, nganFits, measured;
    std::string toneMap, output, environment; // --tone-map, --output, --environment (empty: the scene's own)
    double exposure = 0.0;
    bool exposureGiven = false;
    bool listMeasured = false;
    bool render = false, bench = false, viewport = false, converge = false, forward = false, shadows = false, quiet = false, markers = false, fresh = false;
    bool exportGlsl = false, lobe = false, normalizeEnergy = false, fit = false, sizeGiven = false, materialGiven = false, inspectGiven = false;
    std::vector<std::string> given; // the options on the command line, by name ("--split"), for the mode check
    double split = 0.5, incidence = 45.0;
    int tolerance = 2, lights = 1, frames = 100, msaa = 0, quitAfterFrames = 0;
    double maxFraction = 0.001;
};

phong::DisplayOptions displayOptionsOf(const CommandLine& c) {
    phong::DisplayOptions d;
    if (!c.toneMap.empty()) d.toneMap = c.toneMap;
    if (!c.environment.empty()) d.environment = c.environment;
    if (!c.output.empty()) d.output = c.output;
    if (c.exposureGiven) d.exposure = static_cast<float>(c.exposure);
    return d;
}

phong::RunMode modeOf(const CommandLine& c) {
    using phong::RunMode;
    if (!c.headless) return RunMode::Window;
    if (!c.replay.empty()) return RunMode::Replay;
    if (c.render) return RunMode::Render;
    if (c.lobe) return RunMode::Lobe;
    if (c.fit) return RunMode::Fit;
    if (!c.fitMeasured.empty()) return RunMode::FitMeasured;
    if (c.listMeasured) return RunMode::ListMeasured;
    if (!c.exportMaterial.empty()) return RunMode::ExportMaterial;
    if (!c.exportScene.empty()) return RunMode::ExportScene;
    return RunMode::Bench;
}

// An option of another mode would be silently ignored: say so (it is not an error, so a script
// that passes a shared set of options keeps working).
void warnAboutOptionsOfOtherModes(const CommandLine& c) {
    const phong::RunMode mode = modeOf(c);
    for (const std::string& option : c.given)
        if (!phong::modeReadsOption(mode, option))
            std::cerr << "phong-editor: warning: " << option << " has no meaning for " << phong::modeOption(mode) << "; ignored\n";
}

// Refuses an --out that is one of the run's own inputs (the same file by device and inode).
bool outputOverwritesAnInput(const CommandLine& c) {
    std::vector<std::filesystem::path> inputs{c.model, c.sceneSession, c.reference, c.mask, c.replay, c.nganFits};
    for (const std::string& source : {c.fitMeasured, c.measured})
        if (phong::isMerlFile(source)) inputs.push_back(source);
    for (const std::string& preset : c.presets) inputs.push_back(phong::presetOptionFile(preset));
    if (!c.compare.empty()) inputs.push_back(phong::presetOptionFile(c.compare));
    if (!c.lightsRig.empty()) inputs.push_back(c.lightsRig);
    const bool exporting = !c.exportScene.empty();
    const std::filesystem::path output = exporting ? std::filesystem::path(c.exportScene) : std::filesystem::path(c.out);
    // An export writes a second file beside the first: that one must not be an input either.
    std::vector<std::filesystem::path> outputs{output};
    if (exporting)
        outputs.push_back(phong::lowerExtension(output) == ".obj" ? phong::objMtlPath(output) : std::filesystem::path(output).replace_extension(".bin"));
    for (const std::filesystem::path& each : outputs)
        if (const std::optional<std::filesystem::path> input = phong::outputIsAnInput(each, inputs)) {
            std::cerr << "phong-editor: " << (exporting ? "--export " : "--out ") << phong::quote(each.string()) << " is "
                      << phong::quote(input->string()) << ", an input of this run; choose another output\n";
            return true;
        }
    return false;
}

// --export-material: one material as GLSL, MTL or three.js JSON
int runExportMaterialCommand(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    ExportMaterialOptions o{common, c.exportMaterial, c.presets, std::nullopt, std::nullopt, c.out};
    if (!c.sceneSession.empty()) o.scene = c.sceneSession;
    if (!c.material.empty()) o.material = c.material;
    return runExportMaterial(o, std::cout, std::cerr);
}

// --export: the scene as glTF, GLB or OBJ
int runExportSceneCommand(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    if (!c.model.empty() && !c.sceneSession.empty()) {
        std::cerr << "phong-editor: --export takes --model or --scene, not both\n";
        return exit_code::kBadInput;
    }
    ExportSceneOptions o{StillOptions{common, std::nullopt, c.primitive, {}, std::nullopt, {}}, c.exportScene};
    if (!c.model.empty()) o.still.model = c.model;
    for (const auto& [value, name] : kMapFilesNames)
        if (name == c.exportMaps) o.maps = value;
    o.still.presets = c.presets;
    if (!c.camera.empty()) o.still.camera = c.camera;
    if (!c.lightsRig.empty()) o.still.lightsRig = c.lightsRig;
    if (!c.sceneSession.empty()) {
        o.still.session = c.sceneSession;
        o.still.sessionFinal = true;
    }
    return runExportScene(o, std::cout, std::cerr);
}

// --fit: a material fitted to a reference image
int runFitCommand(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    const int sources = int(!c.model.empty()) + int(!c.sceneSession.empty());
    if (c.reference.empty() || c.out.empty() || sources > 1 || c.presets.size() > 1) {
        std::cerr << "phong-editor: --fit needs --ref REF.png, --out FITTED.json, at most one of --model or --scene "
                     "(else --primitive), and at most one --preset START.json\n";
        return exit_code::kBadInput;
    }
    FitOptions o;
    o.common = common;
    o.reference = c.reference;
    if (!c.mask.empty()) o.mask = c.mask;
    if (!c.model.empty()) o.scene.model = c.model;
    o.scene.primitive = c.primitive;
    if (!c.sceneSession.empty()) o.scene.session = c.sceneSession;
    o.scene.presets = c.presets;
    if (!c.camera.empty()) o.scene.camera = c.camera;
    if (!c.lightsRig.empty()) o.scene.lightsRig = c.lightsRig;
    o.scene.display = displayOptionsOf(c);
    if (c.sizeGiven) o.sizeGiven = common.size;
    if (!c.material.empty()) o.material = c.material;
    o.outFile = c.out;
    return runFit(o, std::cout, std::cerr);
}

// --fit-measured: a measured BRDF's Phong or Blinn-Phong fit
int runFitMeasuredCommand(const CommandLine& c, const phong::HeadlessCommon& /*common*/) {
    using namespace phong;
    const std::optional<ShadingModel> shading = shadingFromString(c.shading);
    if (c.out.empty() || !shading || *shading == ShadingModel::Gouraud) {
        std::cerr << "phong-editor: --fit-measured needs --out P.json and --shading phong or blinn-phong\n";
        return exit_code::kBadInput;
    }
    FitMeasuredOptions o{c.fitMeasured, *shading, std::nullopt, c.out, c.quiet};
    if (!c.nganFits.empty()) o.nganFits = c.nganFits;
    return runFitMeasured(o, std::cout, std::cerr);
}

// --list-measured: the shipped measured materials' names
int runListMeasuredCommand(const CommandLine& /*c*/, const phong::HeadlessCommon& /*common*/) {
    using namespace phong;
    for (const std::string& name : shippedMeasuredNames()) std::cout << name << "\n";
    return exit_code::kOk;
}

// --lobe: a material's lobe as CSV or PNG
int runLobeCommand(const CommandLine& c, const phong::HeadlessCommon& /*common*/) {
    using namespace phong;
    const std::optional<ShadingModel> shading = shadingFromString(c.shading);
    if (c.presets.size() != 1 || c.out.empty() || !shading) {
        std::cerr << "phong-editor: --lobe needs one --preset P.json, --out lobe.csv or lobe.png, and --shading phong or "
                     "blinn-phong\n";
        return exit_code::kBadInput;
    }
    return runLobe(LobeOptions{c.presets.front(), *shading, c.normalizeEnergy, static_cast<float>(c.incidence), c.out, c.quiet},
                   std::cout, std::cerr);
}

// --replay: a session's snapshots, compared with goldens under --expect
int runReplayCommand(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    if (c.out.empty()) {
        std::cerr << "phong-editor: --replay needs --out DIR\n";
        return exit_code::kBadInput;
    }
    ReplayOptions o{common, c.replay, c.out, std::nullopt, ImageTolerance{c.tolerance, c.maxFraction}};
    if (!c.expect.empty()) o.expectDir = c.expect;
    if (!c.inspect.empty()) {
        o.inspect = parsePixelPosition(c.inspect);
        if (!o.inspect) {
            std::cerr << "phong-editor: --inspect " << quote(c.inspect) << ": expected X,Y (a pixel's column and its row from the top)\n";
            return exit_code::kBadInput;
        }
    }
    return runReplay(o, std::cout, std::cerr);
}

// --render: one still (with --compare, an A/B split)
int runRenderCommand(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    if (c.out.empty()) {
        std::cerr << "phong-editor: --render needs --out IMG.png\n";
        return exit_code::kBadInput;
    }
    StillOptions o{common, std::nullopt, c.primitive, {}, std::nullopt, c.out};
    if (!c.model.empty()) o.model = c.model;
    o.presets = c.presets;
    if (!c.camera.empty()) o.camera = c.camera;
    if (!c.lightsRig.empty()) o.lightsRig = c.lightsRig;
    if (!c.compare.empty()) o.compare = c.compare;
    if (!c.sceneSession.empty()) {
        if (!c.model.empty()) {
            std::cerr << "phong-editor: --render takes --model or --scene, not both\n";
            return exit_code::kBadInput;
        }
        o.session = c.sceneSession;
        o.sessionFinal = true;
    }
    o.split = static_cast<float>(c.split);
    if (!c.measured.empty()) o.measured = c.measured;
    o.display = displayOptionsOf(c);
    o.converge = c.converge;
    return runStill(o, std::cout, std::cerr);
}

// --bench: frame times of a model with N lights
int runBenchCommand(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    if (c.model.empty()) {
        std::cerr << "phong-editor: --bench needs --model FILE.obj\n";
        return exit_code::kBadInput;
    }
    BenchOptions bench{common, c.model, c.lights, c.frames, c.viewport, c.forward, c.shadows, displayOptionsOf(c)};
    bench.converge = c.converge;
    return runBench(bench, std::cout, std::cerr);
}

// The headless commands: the flag that chooses each, and what runs it. --headless takes exactly one.
struct HeadlessCommand {
    bool (*chosen)(const CommandLine&);
    int (*run)(const CommandLine&, const phong::HeadlessCommon&);
};
constexpr HeadlessCommand kHeadlessCommands[] = {
    {[](const CommandLine& c) { return !c.exportMaterial.empty(); }, runExportMaterialCommand},
    {[](const CommandLine& c) { return !c.exportScene.empty(); }, runExportSceneCommand},
    {[](const CommandLine& c) { return c.fit; }, runFitCommand},
    {[](const CommandLine& c) { return !c.fitMeasured.empty(); }, runFitMeasuredCommand},
    {[](const CommandLine& c) { return c.listMeasured; }, runListMeasuredCommand},
    {[](const CommandLine& c) { return c.lobe; }, runLobeCommand},
    {[](const CommandLine& c) { return !c.replay.empty(); }, runReplayCommand},
    {[](const CommandLine& c) { return c.render; }, runRenderCommand},
    {[](const CommandLine& c) { return c.bench; }, runBenchCommand},
};

int headlessMain(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    const auto modes = std::count_if(std::begin(kHeadlessCommands), std::end(kHeadlessCommands),
                                     [&](const HeadlessCommand& command) { return command.chosen(c); });
    if (modes != 1) {
        std::cerr << "phong-editor: --headless needs exactly one of --replay SESSION, --render, --bench, --lobe, --fit, "
                     "--fit-measured NAME, --list-measured, --export-material FORMAT or --export OUT\n";
        return exit_code::kBadInput;
    }
    if (c.materialGiven && c.material.empty()) {
        std::cerr << "phong-editor: --material is empty: expected the id of a material of the scene\n";
        return exit_code::kBadInput;
    }
    if (c.inspectGiven && c.inspect.empty()) {
        std::cerr << "phong-editor: --inspect is empty: expected X,Y (a pixel's column and its row from the top)\n";
        return exit_code::kBadInput;
    }
    if (outputOverwritesAnInput(c)) return exit_code::kBadInput;
    warnAboutOptionsOfOtherModes(c);
    for (const HeadlessCommand& command : kHeadlessCommands)
        if (command.chosen(c)) return command.run(c, common);
    return exit_code::kBadInput; // not reached: exactly one is chosen
}

// CLI::Range lets NaN through (every comparison with it is false).
const CLI::Validator finiteNumber(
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

} // namespace

namespace {

// The file to open, --headless, and --replay's own (--out and --size serve every command).
void addFileAndReplayOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_option("file", c.file,
                   "A file to open: a scene or a session (.json), a model (.obj, .gltf, .glb), a material preset (.json), an .mtl");
    app.add_flag("--headless", c.headless, "Run without a window, in an EGL context");
    app.add_option("--replay", c.replay, "Headless: replay this session, one PNG per snapshot");
    app.add_option("--out", c.out, "Headless: output folder (--replay) or PNG file (--render)");
    app.add_option("--size", c.size, "Headless: image size WxH")->capture_default_str();
    app.add_option("--expect", c.expect, "Headless --replay: compare each image with GOLDEN_DIR/<name>.png");
    app.add_option("--tolerance", c.tolerance, "--expect: a channel may differ by this much (of 255)")
        ->capture_default_str()->check(CLI::Range(0, 255));
    app.add_option("--max-fraction", c.maxFraction, "--expect: fraction of pixels allowed over the tolerance")
        ->capture_default_str()->check(CLI::Range(0.0, 1.0))->check(finiteNumber);
}

// --render's: what is drawn and how it is framed and lit, --compare, and --inspect.
void addStillOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_flag("--render", c.render, "Headless: render one still to --out");
    app.add_option("--model", c.model, "--render, --bench, --fit, --export: an OBJ or glTF (.gltf, .glb) file");
    app.add_option("--primitive", c.primitive, "--render: sphere, cube, plane or torus")->capture_default_str();
    app.add_option("--preset", c.presets,
                   "--render: a material preset file for every part, or ID=FILE to replace the material ID only (repeatable)");
    app.add_option("--camera", c.camera,
                   "--render: front, three-quarter (the default: azimuth 30, elevation 25 degrees) or top, the "
                   "model framed from there; or eye=x,y,z");
    app.add_option("--lights-rig", c.lightsRig,
                   ("--render, --fit: the lights and ambient of a built-in rig (" + phong::builtinLightRigNames() +
                    "; none: no light, a model's own included, and ambient 0) or of a phong-lights file"));
    app.add_option("--compare", c.compare, "--render: a preset (as --preset takes) drawn left of --split, the still right of it");
    app.add_option("--split", c.split, "--render --compare: where the split is, a fraction of the width")
        ->check(finiteNumber)
        ->capture_default_str();
    app.add_option("--inspect", c.inspect, "--replay: write DIR/<snapshot>.inspect.json with every term at pixel X,Y (row from the top)");
}

// --fit's and the exports'.
void addFitAndExportOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_flag("--fit", c.fit, "Headless: fit a material to --ref (of --model, --primitive or --scene) and write it to --out");
    app.add_option("--ref", c.reference, "--fit: the reference image (PNG), of the size the scene is drawn at");
    app.add_option("--mask", c.mask, "--fit: a PNG of the reference's size; only pixels brighter than mid-grey are fitted");
    app.add_option("--scene", c.sceneSession, "--fit, --render: the final scene of this session (instead of --model or --primitive)");
    app.add_option("--material", c.material,
                   "--fit: the id of the material fitted (default: the one most pixels show); --export-material: the one written");
    app.add_option("--export-material", c.exportMaterial,
                   "Headless: write one material (--preset P, or --scene S [--material ID]) to --out as glsl (a fragment shader), mtl or three (MeshPhongMaterial JSON)");
    app.add_flag("--export-glsl", c.exportGlsl, "Headless: the same as --export-material glsl");
    app.add_option("--export", c.exportScene,
                   "Headless: write the scene --render would draw (--model, --scene or --primitive, --preset, --camera) as OUT.gltf "
                   "(with OUT.bin), OUT.glb or OUT.obj (with OUT.mtl)");
    app.add_option("--export-maps", c.exportMaps,
                   "--export to .obj: copy each map's image beside the MTL (copy, the default) or name it where it is (reference)")
        ->check(CLI::IsMember({std::string(kMapFilesNames[0].second), std::string(kMapFilesNames[1].second)}));
}

// The measured materials' and --lobe's.
void addMeasuredAndLobeOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_option("--fit-measured", c.fitMeasured,
                   "Headless: fit a Phong or Blinn-Phong material (--shading) to a measured one (a name --list-measured gives, "
                   "or a MERL .binary file) and write it to --out as a preset");
    app.add_option("--measured", c.measured,
                   "--render: every material drawn from this measured BRDF (a name --list-measured gives, or a MERL .binary file)");
    app.add_option("--ngan", c.nganFits, "--fit-measured: Ngan et al.'s published fits (ngan_blinnphong.fit), to report their error too");
    app.add_flag("--list-measured", c.listMeasured, "Headless: print the names of the 100 shipped measured materials");
    app.add_flag("--lobe", c.lobe, "Headless: write --preset's reflection lobe (--shading, --incidence) to --out .csv or .png");
    app.add_option("--shading", c.shading, "--lobe, --fit-measured: phong or blinn-phong")->capture_default_str();
    app.add_option("--incidence", c.incidence, "--lobe: the light's angle from the normal, degrees")
        ->check(finiteNumber)
        ->capture_default_str();
    app.add_flag("--normalize-energy", c.normalizeEnergy, "--lobe: with energy normalisation (the scene's normalize_energy)");
}

// --bench's.
void addBenchOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_flag("--bench", c.bench, "Headless: time --frames frames of --model with --lights lights; prints JSON");
    app.add_flag("--viewport", c.viewport, "--bench: draw as the window's viewport does (the interactive frame; converge_ms times its refinement at rest)");
    app.add_flag("--converge", c.converge,
                 "--render, --bench --viewport: the viewport's converged view at rest: the environment sampled over "
                 "256 frames, exact to about 1/255 (a measured material under an environment is always drawn so)");
    app.add_flag("--forward", c.forward, "--bench: the forward path at one sample (the default is deferred), to compare");
    app.add_flag("--shadows", c.shadows,
                 "--bench: every light casts shadows (the first 4); timed with the lights moving (maps drawn each frame) and still");
    app.add_option("--lights", c.lights, "--bench: number of point lights")
        ->capture_default_str()->check(CLI::Range(1, kMaxLights));
    app.add_option("--frames", c.frames, "--bench: frames to time")
        ->capture_default_str()->check(CLI::Range(1, kMaxBenchFrames));
}

// How every headless image is drawn and shown: samples, markers, environment, tone map, exposure, output.
void addDisplayOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_option("--msaa", c.msaa, "Headless: MSAA samples, up to the GL's GL_MAX_SAMPLES (0 keeps test images exact)")
        ->capture_default_str()->check(CLI::Range(0, 256));
    app.add_flag("--markers", c.markers, "Headless: draw light markers");
    app.add_option("--environment", c.environment,
                   "--render, --fit, --bench: light from studio or sky (built in), an .hdr, .png or .jpg panorama, or none");
    app.add_option("--tone-map", c.toneMap, "--render, --fit, --bench: none, neutral, aces or agx (default: the scene's)");
    app.add_option("--exposure", c.exposure, "--render, --fit, --bench: EV, the light times 2^EV before the tone map");
    app.add_option("--output", c.output, "--render, --fit, --bench: linear or srgb (default: the scene's)");
    app.add_flag("--quiet", c.quiet, "Print nothing but errors");
}

// The window's, and --shader-dir (both modes).
void addWindowOptions(CLI::App& app, CommandLine& c) {
    using namespace phong;
    app.add_option("--shader-dir", c.shaderDir, "Read GLSL from this folder instead of the embedded copies (F5 reloads)");
    app.add_option("--window-size", c.windowSize, "Window: open at this size, WxH (default 1320x820)");
    app.add_option("--screenshot", c.screenshot, "Window: write the whole window to this PNG once the first frames are drawn");
    app.add_option("--frame-log", c.frameLog, "Window: write every frame's time to this CSV file (t_s,ms) when the editor ends");
    app.add_option("--quit-after-frames", c.quitAfterFrames, "Window: quit after this many frames");
    app.add_flag("--fresh", c.fresh, "Window: start on the default scene instead of the last one");
}

// The window; where no display (or no GL for it) is there, a still of the default scene.
int runWindowOrStill(const CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    EditorWindowOptions window;
    if (!c.file.empty()) window.openFile = c.file;
    if (!c.screenshot.empty()) window.screenshot = c.screenshot;
    if (!c.frameLog.empty()) window.frameLog = c.frameLog;
    window.quitAfterFrames = c.quitAfterFrames;
    if (!c.windowSize.empty()) {
        const std::optional<ImageSize> windowSize = parseImageSize(c.windowSize);
        if (!windowSize) {
            std::cerr << "phong-editor: --window-size " << quote(c.windowSize) << ": expected WxH, each 1 to " << kMaxImageSide << "\n";
            return exit_code::kBadInput;
        }
        window.width = windowSize->width;
        window.height = windowSize->height;
        window.sizeGiven = true;
    }
    window.restoreLastScene = !c.fresh;
    if (!c.shaderDir.empty()) window.shaderDir = c.shaderDir;
    const int result = runEditorWindow(window, std::cerr);
    if (result != exit_code::kNoContext) return result;

    // No display (or no GL for it): say so plainly and still show the user something, in a folder
    // of the user's own (mkdtemp: 0700, a new name each time), so nobody can plant a link or a
    // file where the still is written, even in a shared temporary folder.
    std::string folder = (std::filesystem::temp_directory_path() / "phong-editor-XXXXXX").string();
    if (::mkdtemp(folder.data()) == nullptr) {
        std::cerr << "phong-editor: no display to open the window on (is DISPLAY set?), and no folder for a still in "
                  << std::filesystem::temp_directory_path().string() << "\n";
        return exit_code::kNoContext;
    }
    const std::filesystem::path still = std::filesystem::path(folder) / "default-scene.png";
    std::cerr << "phong-editor: no display to open the window on (is DISPLAY set?); rendering the default scene "
                 "headless instead\n";
    StillOptions o{common, std::nullopt, "sphere", {}, std::nullopt, still};
    const int stillResult = runStill(o, std::cout, std::cerr);
    return stillResult == exit_code::kOk ? exit_code::kNoContext : stillResult;
}

} // namespace

int run(int argc, char** argv) {
    using namespace phong;
    CommandLine c;
    CLI::App app{"phong-editor: a Phong material editor (window) and its headless renderer"};
    addFileAndReplayOptions(app, c);
    addStillOptions(app, c);
    addFitAndExportOptions(app, c);
    addMeasuredAndLobeOptions(app, c);
    addBenchOptions(app, c);
    addDisplayOptions(app, c);
    addWindowOptions(app, c);
    app.set_version_flag("--version", "phong-editor 0.1.0");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "phong-editor: " << printable(e.what()) << "\n(run phong-editor --help for the options)\n";
        return exit_code::kBadInput;
    }
    c.sizeGiven = app.count("--size") > 0;
    c.exposureGiven = app.count("--exposure") > 0;
    c.materialGiven = app.count("--material") > 0;
    c.inspectGiven = app.count("--inspect") > 0;
    // --export-glsl is --export-material glsl under the name the seed's users look for.
    if (c.exportGlsl) {
        if (!c.exportMaterial.empty() && c.exportMaterial != "glsl") {
            std::cerr << "phong-editor: --export-glsl and --export-material " << quote(c.exportMaterial) << " ask for two formats\n";
            return exit_code::kBadInput;
        }
        c.exportMaterial = "glsl";
    }
    for (const CLI::Option* option : app.get_options())
        if (option->count() > 0) c.given.push_back(option->get_name());

    HeadlessCommon common;
    const auto size = parseImageSize(c.size);
    if (!size) {
        std::cerr << "phong-editor: --size: " << quote(c.size) << " is not WxH, each side 1.." << kMaxImageSide
                  << " (for example 512x512)\n";
        return exit_code::kBadInput;
    }
    common.size = *size;
    common.samples = c.msaa;
    common.lightMarkers = c.markers;
    common.quiet = c.quiet;
    if (!c.shaderDir.empty()) common.shaderDir = c.shaderDir;
    if (c.headless) return headlessMain(c, common);
    warnAboutOptionsOfOtherModes(c);

    return runWindowOrStill(c, common);
}

int main(int argc, char** argv) {
    // Nothing may end in std::terminate: whatever escapes is reported, with its own exit code.
    try {
        return run(argc, argv);
    } catch (const phong::InputError& e) {
        std::cerr << "phong-editor: " << phong::printable(e.what()) << "\n";
        return phong::exit_code::kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "phong-editor: internal error: " << phong::printable(e.what()) << "\n";
        return phong::exit_code::kInternalError;
    } catch (...) {
        std::cerr << "phong-editor: internal error: an unknown exception\n";
        return phong::exit_code::kInternalError;
    }
}
