// --headless --bench: frame times of a model with N lights, for comparison with glmark2.
// Each frame waits for the GL to finish, so the time is the GPU's (llvmpipe's) work, not the queueing.
#include "exit_codes.h"
#include "gl_info.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"
#include "report.h"

#include "phong/core/command.h"
#include "phong/core/mesh.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/mesh_simplify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <vector>

namespace phong {
namespace {

// N lights spread over a sphere of radius 3 around the model (a Fibonacci spiral), all in front
// of the camera's half so each one shades what is seen; intensities sum to about 1.5.
std::vector<Light> benchLights(int count) {
    std::vector<Light> lights;
    const float golden = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
    for (int i = 0; i < count; ++i) {
        const float y = count == 1 ? 0.5f : 0.9f - 1.8f * static_cast<float>(i) / static_cast<float>(count - 1);
        const float r = std::sqrt(1.0f - y * y), theta = golden * static_cast<float>(i);
        const glm::vec3 position = 3.0f * glm::vec3(r * std::cos(theta), y, std::abs(r * std::sin(theta)) + 0.3f);
        const float intensity = 1.5f / static_cast<float>(count);
        lights.push_back(
            Light{"bench" + std::to_string(i), position, glm::vec3(intensity), glm::vec3(intensity), true});
    }
    return lights;
}

double medianOf(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
}

// What --bench refuses before it starts, or "".
std::string benchOptionProblem(const BenchOptions& options) {
    if (options.converge && !options.viewport)
        return "--converge times the viewport's converged environment view: it needs --viewport";
    if (options.viewport && options.common.samples > 0)
        return "--viewport draws as the window does (single-sampled, refined by jittered frames at rest): it takes no "
               "--msaa";
    if (options.lights < 1 || options.lights > kMaxLights || options.frames < 1 || options.frames > kMaxBenchFrames)
        return "--lights must be 1.." + std::to_string(kMaxLights) + " and --frames 1.." +
               std::to_string(kMaxBenchFrames);
    return "";
}

// The scene timed: the model with its own materials (an MTL's, as the editor opens it: a model
// of many parts in several materials is measured as it is drawn), loaded into `meshes`, under
// the full equation (7) (per-light attenuation and specular colour) and N lights. Throws InputError.
Scene benchScene(const BenchOptions& options, MeshCache& meshes) {
    Scene scene = defaultScene();
    scene.model = ModelSource{Primitive::Sphere, std::filesystem::absolute(options.model).lexically_normal().string()};
    scene.attenuation = Attenuation{AttenuationMode::Distance, 1.0f, 1.0f, 0.0f, 0.02f};
    applyDisplayOptions(options.display, scene);
    ModelContents contents = loadModelContents(scene.model);
    meshes.put(scene.model, std::make_shared<const MeshData>(std::move(contents.mesh)));
    LoadModelCommand(scene.model, std::move(contents.materials), ModelMaterials::Fresh, {}).apply(scene);
    scene.lights = benchLights(options.lights);
    for (Light& light : scene.lights) light.shadows = options.shadows;
    for (auto& [id, material] : scene.materials) material.ks = 0.6f;
    return scene;
}

// Times frames one by one, each waited for.
struct FrameTimer {
    HeadlessGpu& gpu;
    Scene& scene;
    bool viewport;
    int frames;

    void draw() { viewport ? gpu.drawAsViewport(scene) : gpu.draw(scene); }
    // With shadows, each light moves by a hair every frame: its maps are drawn again, as while
    // the user drags it (the still frames after it reuse them: timed apart).
    std::vector<double> time(bool nudgeLights) {
        std::vector<double> ms(static_cast<std::size_t>(frames));
        for (std::size_t frame = 0; frame < ms.size(); ++frame) {
            if (nudgeLights)
                for (Light& light : scene.lights) light.position.y += frame % 2 ? -1e-3f : 1e-3f;
            const auto start = std::chrono::steady_clock::now();
            draw();
            waitForGpu();
            ms[frame] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        }
        return ms;
    }
};

// A model this large is dragged from its simplified copy (mesh_simplify.h): made here at once
// (the window makes it in the background), and a drag's frames timed with it.
void addDragFigures(FrameTimer& timer, const MeshData& mesh, nlohmann::json& result) {
    const auto start = std::chrono::steady_clock::now();
    const SimplifiedMesh simplified = simplifyForInteraction(mesh);
    result["simplify_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result["simplified_triangles"] = simplified.triangleCount();
    timer.gpu.renderer().setSimplifiedMesh(simplified);
    timer.gpu.drawOptions().interactive = true;
    result["median_dragging_ms"] = medianOf(timer.time(false));
    timer.gpu.drawOptions().interactive = false;
}

// From a changed view to the converged image: the plain frame and every jittered one (as the
// window draws them at rest, without its panels), median of five. With --converge, the converged
// environment view: kConvergedFrames sampled frames.
void addConvergeFigures(HeadlessGpu& gpu, Scene& scene, bool converge, nlohmann::json& result) {
    gpu.drawOptions().sampleEnvironment = converge;
    result["converged_environment"] = converge;
    std::vector<double> times;
    for (int run = 0; run < 5; ++run) {
        scene.camera.eye.x += run % 2 ? -1e-3f : 1e-3f;
        const auto start = std::chrono::steady_clock::now();
        int frames = 0;
        do {
            gpu.drawAsViewport(scene, true);
            ++frames;
        } while (gpu.viewportRefining());
        waitForGpu();
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        result["converge_frames"] = frames;
    }
    result["converge_ms"] = medianOf(times);
}

} // namespace

int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    if (const std::string problem = benchOptionProblem(options); !problem.empty()) {
        report.error(problem);
        return exit_code::kBadInput;
    }
    Scene scene;
    MeshCache meshes;
    try {
        scene = benchScene(options, meshes);
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    try {
        HeadlessGpu gpu(options.common);
        gpu.meshes() = std::move(meshes);
        gpu.drawOptions().forward = options.forward;
        FrameTimer timer{gpu, scene, options.viewport, options.frames};
        for (int i = 0; i < 3; ++i) timer.draw(); // warm-up: upload, first-use compiles
        waitForGpu();
        const std::vector<double> ms = timer.time(options.shadows);
        std::vector<double> sorted = ms;
        std::sort(sorted.begin(), sorted.end());
        nlohmann::json result{
            {"median_ms", medianOf(ms)},
            {"min_ms", sorted.front()},
            {"max_ms", sorted.back()},
            {"mean_ms", std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size())},
            {"frames", options.frames},
            {"triangles", gpu.renderer().triangleCount()},
            {"lights", options.lights},
            {"width", options.common.size.width},
            {"height", options.common.size.height},
            {"shading", "phong"},
            {"path", options.viewport             ? "viewport (single-sampled; the interactive frame)"
                     : options.common.samples > 0 ? "forward, " + std::to_string(options.common.samples) + "x MSAA"
                     : gpu.renderer().lastDrawDeferred() ? "deferred"
                                                         : "forward"},
            {"model", options.model.string()},
            {"context", gpu.context().description()},
            {"shadows", options.shadows},
        };
        if (options.shadows) {
            result["shadowed_lights"] = std::min(options.lights, kMaxShadowedLights);
            const long layersBefore = gpu.renderer().shadowLayersDrawn();
            result["median_still_ms"] = medianOf(timer.time(false)); // the maps reused
            result["shadow_layers_drawn_still"] = gpu.renderer().shadowLayersDrawn() - layersBefore;
        }
        const std::shared_ptr<const MeshData> mesh = gpu.meshes().get(scene.model);
        if (options.viewport && mesh->triangleCount() > kSimplifyAboveTriangles) addDragFigures(timer, *mesh, result);
        if (options.viewport) addConvergeFigures(gpu, scene, options.converge, result);
        out << result.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    } catch (const RenderError& e) {
        report.error(std::string("cannot render: ") + e.what());
        return exit_code::kNoContext;
    }
    return exit_code::kOk;
}

} // namespace phong
