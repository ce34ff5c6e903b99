#pragma once
// The command line's values, each headless command's in a struct of its own, and the shape of a
// command: the file that registers its options on CLI11 (under its own help group), checks them
// and runs it. main.cpp holds the table of commands; shared_options.cpp the options several read.
#include "headless.h"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace phong {

// What is drawn and how it is framed and lit: --model, --scene, --preset, ... (shared_options.cpp).
struct SceneArgs {
    std::string model, primitive = "sphere", camera, lightsRig, sceneSession, material;
    std::vector<std::string> presets;
    bool materialGiven = false; // --material was on the line, perhaps empty
};

// How an image is shown: --environment, --tone-map, --exposure, --output (shared_options.cpp).
struct DisplayArgs {
    std::string toneMap, output, environment; // empty: the scene's own
    double exposure = 0.0;
    bool exposureGiven = false;
};

struct ReplayArgs { // replay_command.cpp
    std::string session, expect, inspect;
    int tolerance = 2;
    double maxFraction = 0.001;
    bool inspectGiven = false;
};
struct RenderArgs { // render_command.cpp
    bool chosen = false;
    std::string compare, measured;
    double split = 0.5;
};
struct BenchArgs { // bench_command.cpp
    bool chosen = false, viewport = false, forward = false, shadows = false;
    int lights = 1, frames = 100;
};
struct FitArgs { // fit_command.cpp
    bool chosen = false;
    std::string reference, mask;
};
struct MeasuredArgs { // measured_commands.cpp: --fit-measured and --list-measured
    std::string fitMeasured, nganFits;
    bool list = false;
};
struct LobeArgs { // lobe_command.cpp
    bool chosen = false, normalizeEnergy = false;
    double incidence = 45.0;
};
struct ExportMaterialArgs { // export_material_command.cpp
    std::string format;
    bool glsl = false; // --export-glsl
};
struct ExportSceneArgs { // export_scene_command.cpp
    std::string out, maps = "copy";
};
struct WindowArgs { // window_command.cpp
    std::string file, windowSize, screenshot, frameLog;
    int quitAfterFrames = 0;
    bool fresh = false;
};

struct CommandLine {
    bool headless = false;
    std::string out, size = "512x512", shaderDir;
    bool sizeGiven = false, quiet = false, markers = false;
    int msaa = 0;
    std::string shading = "phong"; // --lobe's and --fit-measured's
    bool converge = false;         // --render's and --bench's
    SceneArgs scene;
    DisplayArgs display;
    ReplayArgs replay;
    RenderArgs render;
    BenchArgs bench;
    FitArgs fit;
    MeasuredArgs measured;
    LobeArgs lobe;
    ExportMaterialArgs exportMaterial;
    ExportSceneArgs exportScene;
    WindowArgs window;
    std::vector<std::string> given; // the options on the command line, by name ("--split"), for the mode check
};

// A headless command: its options, whether the line chose it (--headless takes exactly one), and
// its run, which checks what it needs and prints why it cannot go on.
struct HeadlessCommand {
    void (*addOptions)(CLI::App&, CommandLine&);
    bool (*chosen)(const CommandLine&);
    int (*run)(const CommandLine&, const HeadlessCommon&);
};

extern const HeadlessCommand kReplayCommand;
extern const HeadlessCommand kRenderCommand;
extern const HeadlessCommand kBenchCommand;
extern const HeadlessCommand kFitCommand;
extern const HeadlessCommand kFitMeasuredCommand;
extern const HeadlessCommand kListMeasuredCommand;
extern const HeadlessCommand kLobeCommand;
extern const HeadlessCommand kExportMaterialCommand;
extern const HeadlessCommand kExportSceneCommand;

// shared_options.cpp: the options several commands read, and their conversions.
void addCommonOptions(CLI::App& app, CommandLine& c);   // --headless, --out, --size, --msaa, --markers, --quiet, --shader-dir
void addSceneOptions(CLI::App& app, CommandLine& c);    // --model, --primitive, --preset, --camera, --lights-rig, --scene, --material
void addDisplayOptions(CLI::App& app, CommandLine& c);  // --environment, --tone-map, --exposure, --output, --shading, --converge
void readGivenOptions(const CLI::App& app, CommandLine& c); // what count() tells after parsing: sizeGiven, given, ...
DisplayOptions displayOptionsOf(const DisplayArgs& d);
// CLI::Range lets NaN through (every comparison with it is false): this refuses it and the infinities.
const CLI::Validator& finiteNumber();

// output_check.cpp: refuses an --out or --export that is one of the run's own inputs (by device
// and inode), saying so; true when it did.
bool outputOverwritesAnInput(const CommandLine& c);

// window_command.cpp: the window's options, and the window (where no display or GL is there, a
// still of the default scene).
void addWindowOptions(CLI::App& app, CommandLine& c);
int runWindowOrStill(const CommandLine& c, const HeadlessCommon& common);

} // namespace phong
