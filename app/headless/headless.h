#pragma once
// The headless mode: sessions replayed to PNG files, single stills and the benchmark, all in a
// windowless EGL context. Each returns an exit code from exit_codes.h and writes its messages
// to `err` (results to `out`), so tests can run them in-process.
#include "image.h"

#include "phong/core/diagnostics.h"
#include "phong/core/measured_library.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/obj_export.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace phong {

struct ImageSize {
    int width = 512;
    int height = 512;
};

// "512x512" -> {512, 512}; nullopt for anything else (sizes are 1..kMaxImageSide).
std::optional<ImageSize> parseImageSize(const std::string& text);

struct HeadlessCommon {
    ImageSize size;
    int samples = 0;            // MSAA; 0 keeps test images exact
    bool lightMarkers = false;
    bool quiet = false;
    std::optional<std::filesystem::path> shaderDir; // read GLSL from here instead of the embedded copies
};

// A pixel of an image: column x, row y from the top.
struct PixelPosition {
    int x = 0;
    int y = 0;
};
// "X,Y" -> {X, Y}; nullopt for anything else.
std::optional<PixelPosition> parsePixelPosition(const std::string& text);

struct ReplayOptions {
    HeadlessCommon common;
    std::filesystem::path session;
    std::filesystem::path outDir;
    std::optional<std::filesystem::path> expectDir;
    ImageTolerance tolerance;
    // --inspect X,Y: DIR/<snapshot>.inspect.json beside each image (docs/file-formats.md).
    std::optional<PixelPosition> inspect = std::nullopt;
};
int runReplay(const ReplayOptions& options, std::ostream& out, std::ostream& err);

// --environment, --tone-map, --exposure, --output: what the scene is seen in and how it is shown
// (environment.h, display.h), over the scene's own.
struct DisplayOptions {
    std::optional<std::string> environment = std::nullopt; // a built-in's name or an image file; "none" for none
    std::optional<std::string> toneMap = std::nullopt; // none, neutral, aces, agx
    std::optional<float> exposure = std::nullopt;      // EV
    std::optional<std::string> output = std::nullopt;  // linear, srgb
};
// Sets what `display` names on `scene`; InputError naming the option for a name that is not one,
// or for an environment file that cannot be read.
void applyDisplayOptions(const DisplayOptions& display, Scene& scene);

struct StillOptions {
    HeadlessCommon common;
    std::optional<std::filesystem::path> model;   // an OBJ file, or
    std::string primitive = "sphere";             // a built-in primitive
    // --preset, in order: "FILE" gives every part that material; "ID=FILE" replaces material ID only.
    std::vector<std::string> presets;
    std::optional<std::filesystem::path> session; // start from this session's scene instead of the default
    std::filesystem::path outFile;
    // --camera: "front", "three-quarter" or "top" (the model framed from there), or "eye=x,y,z"
    // (from that point, looking at the model's centre). Unset: three-quarter for a model or a
    // primitive, the session's own camera for a session.
    std::optional<std::string> camera = std::nullopt;
    // --lights-rig: a built-in rig's name or a phong-lights file (light_rig.h), applied after the presets.
    std::optional<std::string> lightsRig = std::nullopt;
    // --compare A --split F: A (a preset option, as --preset takes) drawn in the columns left of
    // F * width and this still right of them, each as it renders alone, a 2-pixel divider between.
    std::optional<std::string> compare = std::nullopt;
    float split = 0.5f;
    bool sessionFinal = false; // with `session`: its scene after its last event, not its first
    // --measured NAME|FILE.binary: every material drawn from this measured BRDF (measured_library.h).
    std::optional<std::string> measured = std::nullopt;
    DisplayOptions display = {}; // applied last, over a session's or the starter scene's own
    // --converge: drawn as the viewport's converged view at rest (the environment sampled over
    // kConvergedFrames frames: viewport_renderer.h), single-sampled with its 16 jittered
    // positions. A measured material under an environment is always drawn converged.
    bool converge = false;
};
int runStill(const StillOptions& options, std::ostream& out, std::ostream& err);
// The session's scene after its last event: what the editor shows at the end of its playback.
// InputError for a bad session.
Scene finalSceneOf(const std::filesystem::path& path, Diagnostics& diagnostics);

// --headless --export-material FORMAT: one material (--preset P, or --material ID of the final
// scene of --scene S) as a GLSL fragment shader (glsl_export.h), an MTL block or three.js JSON
// (three_export.h), to --out.
struct ExportMaterialOptions {
    HeadlessCommon common;
    std::string format;                         // glsl, mtl or three
    std::vector<std::string> presets;           // one, or none with `scene`
    std::optional<std::filesystem::path> scene; // a session
    std::optional<std::string> material;        // with `scene`: its id (default: "default")
    std::filesystem::path outFile;
};
int runExportMaterial(const ExportMaterialOptions& options, std::ostream& out, std::ostream& err);
// --headless --export OUT: the scene --render would draw for `still` (its model, materials,
// lights, camera) as glTF (.gltf with a .bin beside it, or .glb) or OBJ with its MTL, by OUT's
// extension.
struct ExportSceneOptions {
    StillOptions still;
    std::filesystem::path outFile;
    MapFiles maps = MapFiles::CopyBeside; // --export-maps: an OBJ's map images copied beside its MTL, or referenced
};
int runExportScene(const ExportSceneOptions& options, std::ostream& out, std::ostream& err);
// The scene --render draws for these options at options.common.size (its model, materials,
// lights and camera); InputError for a bad model, preset, camera or measured material. With
// --measured, its table is read through `measured` (else a library of its own).
Scene stillScene(const StillOptions& options, MeshCache& meshes, Diagnostics& diagnostics, MeasuredLibrary* measured = nullptr);

// --headless --fit: the material whose render matches a reference image best (material_fit.h),
// written as a phong-material preset; one JSON line on `out` with the fit's figures.
struct FitOptions {
    HeadlessCommon common;                // its size is the reference's; quiet, shader folder
    std::filesystem::path reference;
    std::optional<std::filesystem::path> mask = std::nullopt; // pixels darker than mid-grey are left out
    StillOptions scene;                   // the scene: --model, --primitive, --preset START, --camera, or --scene S
    std::optional<ImageSize> sizeGiven = std::nullopt; // --size, when given: must be the reference's
    std::optional<std::string> material = std::nullopt; // the id fitted; by default the one covering most pixels
    std::filesystem::path outFile;
};
int runFit(const FitOptions& options, std::ostream& out, std::ostream& err);

// --headless --fit-measured NAME|FILE.binary: the Phong or Blinn-Phong material closest to a
// measured one in BRDF space (measured_fit.h), written to --out as a preset with its
// "measured_fit"; one JSON line on `out`: error, ngan_error (with --ngan FILE, where it lists the
// material), n, ms and the rest (docs/file-formats.md). Needs no GL.
struct FitMeasuredOptions {
    std::string source;                                         // a shipped material's name or a .binary file
    ShadingModel shading = ShadingModel::BlinnPhong;            // phong or blinn-phong
    std::optional<std::filesystem::path> nganFits = std::nullopt; // Ngan et al.'s published fits (ngan_fits.h)
    std::filesystem::path outFile;
    bool quiet = false;
};
int runFitMeasured(const FitMeasuredOptions& options, std::ostream& out, std::ostream& err);

// Whether any pixel of `image` shows the model rather than the scene's background.
bool anyModelPixel(const Image& image, const Scene& scene);

// --headless --lobe: the reflection lobe of a preset in the plane of incidence (lobe.h), as CSV
// (theta_deg,r,g,b for -90..90) or, for an --out ending in .png, as a plot. Needs no GL.
struct LobeOptions {
    std::filesystem::path preset;
    ShadingModel shading = ShadingModel::Phong;
    bool normalizeEnergy = false;
    float incidenceDeg = 45.0f;
    std::filesystem::path outFile;
    bool quiet = false;
};
int runLobe(const LobeOptions& options, std::ostream& out, std::ostream& err);

// --frames above this is refused: the timings are kept, and a typo must not take minutes.
inline constexpr int kMaxBenchFrames = 100000;

struct BenchOptions {
    HeadlessCommon common;
    std::filesystem::path model;
    int lights = 1;
    int frames = 100;
    bool viewport = false; // draw as the window's viewport does (viewport_renderer.h)
    bool forward = false;  // the forward path at one sample, to compare the paths
    // Every light casts shadows (the first kMaxShadowedLights do): timed once with the lights
    // nudged every frame (their maps drawn again, as while a light is dragged), once still.
    bool shadows = false;
    DisplayOptions display = {};
    bool converge = false; // with `viewport`: converge_ms times the converged environment view (--converge)
};
int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err);

} // namespace phong
