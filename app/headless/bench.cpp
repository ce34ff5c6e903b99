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
        lights.push_back(Light{"bench" + std::to_string(i), position, glm::vec3(intensity), glm::vec3(intensity), true});
    }
    return lights;
}

double medianOf(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
}

} // namespace

int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    if (options.converge && !options.viewport) {
        report.error("--converge times the viewport's converged environment view: it needs --viewport");
        return exit_code::kBadInput;
    }
    if (options.viewport && options.common.samples > 0) {
        report.error("--viewport draws as the window does (single-sampled, refined by jittered frames at rest): it takes no --msaa");
        return exit_code::kBadInput;
    }
    if (options.lights < 1 || options.lights > kMaxLights || options.frames < 1 || options.frames > kMaxBenchFrames) {
        report.error("--lights must be 1.." + std::to_string(kMaxLights) + " and --frames 1.." +
                     std::to_string(kMaxBenchFrames));
        return exit_code::kBadInput;
    }
    Scene scene = defaultScene();
    scene.model = ModelSource{Primitive::Sphere, std::filesystem::absolute(options.model).lexically_normal().string()};
    // The full equation (7): per-light attenuation and per-light specular colour.
    scene.attenuation = Attenuation{AttenuationMode::Distance, 1.0f, 1.0f, 0.0f, 0.02f};
    try {
        applyDisplayOptions(options.display, scene);
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }

    MeshCache meshes;
    try {
        // With the model's own materials (an MTL's), as the editor opens it: a model of many
        // parts in several materials is measured as it is drawn.
        ModelContents contents = loadModelContents(scene.model);
        meshes.put(scene.model, std::make_shared<const MeshData>(std::move(contents.mesh)));
        LoadModelCommand(scene.model, std::move(contents.materials), ModelMaterials::Fresh, {}).apply(scene);
        scene.lights = benchLights(options.lights);
        for (Light& light : scene.lights) light.shadows = options.shadows;
        for (auto& [id, material] : scene.materials) material.ks = 0.6f;
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    try {
        HeadlessGpu gpu(options.common);
        gpu.meshes() = std::move(meshes);
        gpu.drawOptions().forward = options.forward;
        const auto draw = [&] { options.viewport ? gpu.drawAsViewport(scene) : gpu.draw(scene); };
        for (int i = 0; i < 3; ++i) draw(); // warm-up: upload, first-use compiles
        waitForGpu();
        // With shadows, each light moves by a hair every frame: its maps are drawn again, as
        // while the user drags it (the still frames after it reuse them: timed apart).
        const auto timeFrames = [&](bool nudgeLights) {
            std::vector<double> ms(static_cast<std::size_t>(options.frames));
            for (std::size_t frame = 0; frame < ms.size(); ++frame) {
                if (nudgeLights)
                    for (Light& light : scene.lights) light.position.y += frame % 2 ? -1e-3f : 1e-3f;
                const auto start = std::chrono::steady_clock::now();
                draw();
                waitForGpu();
                ms[frame] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            }
            return ms;
        };
        const std::vector<double> ms = timeFrames(options.shadows);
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
            {"path", options.viewport ? "viewport (single-sampled; the interactive frame)"
                     : options.common.samples > 0 ? "forward, " + std::to_string(options.common.samples) + "x MSAA"
                     : gpu.renderer().lastDrawDeferred() ? "deferred" : "forward"},
            {"model", options.model.string()},
            {"context", gpu.context().description()},
            {"shadows", options.shadows},
        };
        if (options.shadows) {
            result["shadowed_lights"] = std::min(options.lights, kMaxShadowedLights);
            const long layersBefore = gpu.renderer().shadowLayersDrawn();
            result["median_still_ms"] = medianOf(timeFrames(false)); // the maps reused
            result["shadow_layers_drawn_still"] = gpu.renderer().shadowLayersDrawn() - layersBefore;
        }
        const std::shared_ptr<const MeshData> mesh = gpu.meshes().get(scene.model);
        if (options.viewport && mesh->triangleCount() > kSimplifyAboveTriangles) {
            // A model this large is dragged from its simplified copy (mesh_simplify.h): made here
            // at once (the window makes it in the background), and a drag's frames timed with it.
            const auto start = std::chrono::steady_clock::now();
            const SimplifiedMesh simplified = simplifyForInteraction(*mesh);
            result["simplify_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            result["simplified_triangles"] = simplified.triangleCount();
            gpu.renderer().setSimplifiedMesh(simplified);
            gpu.drawOptions().interactive = true;
            result["median_dragging_ms"] = medianOf(timeFrames(false));
            gpu.drawOptions().interactive = false;
        }
        if (options.viewport) {
            // From a changed view to the converged image: the plain frame and every jittered one
            // (as the window draws them at rest, without its panels), median of five.
            // With --converge, the converged environment view: kConvergedFrames sampled frames.
            gpu.drawOptions().sampleEnvironment = options.converge;
            result["converged_environment"] = options.converge;
            std::vector<double> converge;
            for (int run = 0; run < 5; ++run) {
                scene.camera.eye.x += run % 2 ? -1e-3f : 1e-3f;
                const auto start = std::chrono::steady_clock::now();
                int frames = 0;
                do {
                    gpu.drawAsViewport(scene, true);
                    ++frames;
                } while (gpu.viewportRefining());
                waitForGpu();
                converge.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
                result["converge_frames"] = frames;
            }
            result["converge_ms"] = medianOf(converge);
        }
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
