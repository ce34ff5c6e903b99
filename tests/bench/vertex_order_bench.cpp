// The triangle order of a model's parts for the GPU's vertex cache, side by side in one run: none,
// the loaders' order (core/src/vertex_cache.h: meshoptimizer's meshopt_optimizeVertexCache, which
// replaced a hand-written Forsyth order after this program measured both), and that order
// followed by meshopt_optimizeOverdraw. Each starts from
// the same shuffled triangles; for each it prints the time the ordering took, the average cache
// miss ratio (ACMR, misses per triangle of a 16-entry FIFO, meshopt_analyzeVertexCache) and the
// frame time of the window's viewport path at 1320x820 with 2 lights (median of `frames`, each
// waited for). For tests/bench/vertex_order_compare.sh; not a test.
//   vertex_order_bench FILE.obj [frames]
#include "egl_context.h"
#include "gl_info.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "viewport_renderer.h"
#include "vertex_cache.h"

#include "phong/core/mesh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <meshoptimizer.h>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// Each part's triangles in a fixed random order: the common start of every ordering.
void shuffleTriangles(phong::MeshData& mesh) {
    std::mt19937 random(7);
    for (const phong::MeshPart& part : mesh.parts) {
        const std::size_t triangles = part.indexCount / 3;
        for (std::size_t t = triangles; t > 1; --t) {
            const std::size_t other = std::uniform_int_distribution<std::size_t>(0, t - 1)(random);
            for (int k = 0; k < 3; ++k)
                std::swap(mesh.indices[part.firstIndex + 3 * (t - 1) + k], mesh.indices[part.firstIndex + 3 * other + k]);
        }
    }
}

template <typename Order>
void orderParts(phong::MeshData& mesh, Order&& order) {
    for (const phong::MeshPart& part : mesh.parts) order(mesh.indices.data() + part.firstIndex, part.indexCount);
}

double medianFrameMs(phong::PhongRenderer& renderer, phong::ViewportRenderer& viewport, const phong::Scene& scene,
                     const phong::OffscreenTarget& target, int frames) {
    std::vector<double> ms;
    for (int i = 0; i < frames + 3; ++i) {
        const auto start = Clock::now();
        viewport.draw(renderer, scene, phong::DrawOptions{}, target.renderTarget());
        phong::waitForGpu();
        if (i >= 3) ms.push_back(msSince(start)); // after the first uses' compiles
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: vertex_order_bench FILE.obj [frames]\n");
        return 2;
    }
    const int frames = argc > 2 ? std::max(1, std::stoi(argv[2])) : 20;
    try {
        const phong::ObjModel model = phong::loadObj(argv[1]);
        phong::MeshData shuffled = model.mesh;
        if (shuffled.parts.empty()) shuffled.parts.push_back({"model", {}, 0, static_cast<std::uint32_t>(shuffled.indices.size())});
        shuffleTriangles(shuffled);
        const std::size_t vertexCount = shuffled.vertices.size();
        const auto* positions = reinterpret_cast<const float*>(&shuffled.vertices.front().position);

        phong::EglContext context;
        phong::PhongRenderer renderer;
        phong::ViewportRenderer viewport{phong::ShaderSource()};
        viewport.setRefinement(false); // the interactive frame
        const phong::OffscreenTarget target(1320, 820, 0);
        phong::Scene scene = phong::defaultScene();

        struct Ordering {
            const char* name;
            void (*order)(std::uint32_t*, std::size_t, std::size_t, const float*);
        };
        const Ordering orderings[] = {
            {"shuffled (no ordering)", [](std::uint32_t*, std::size_t, std::size_t, const float*) {}},
            {"the loaders' (vertex_cache.h: meshopt_optimizeVertexCache)",
             [](std::uint32_t* i, std::size_t n, std::size_t v, const float*) { phong::optimizeVertexCacheOrder({i, n}, v); }},
            {"the loaders' + meshopt_optimizeOverdraw 1.05",
             [](std::uint32_t* i, std::size_t n, std::size_t v, const float* p) {
                 phong::optimizeVertexCacheOrder({i, n}, v);
                 meshopt_optimizeOverdraw(i, i, n, p, v, sizeof(phong::Vertex), 1.05f);
             }},
        };
        std::printf("| %s, %zu triangles | ordering ms | ACMR (16-entry FIFO) | frame ms (1320x820) |\n|---|---:|---:|---:|\n",
                    argv[1], shuffled.triangleCount());
        for (const Ordering& o : orderings) {
            phong::MeshData mesh = shuffled;
            const auto start = Clock::now();
            orderParts(mesh, [&](std::uint32_t* indices, std::size_t count) { o.order(indices, count, vertexCount, positions); });
            const double orderMs = msSince(start);
            const meshopt_VertexCacheStatistics cache =
                meshopt_analyzeVertexCache(mesh.indices.data(), mesh.indices.size(), vertexCount, 16, 0, 0);
            renderer.setMesh(mesh, phong::modelNormalization(scene.model, mesh.bounds));
            std::printf("| %s | %.1f | %.3f | %.2f |\n", o.name, orderMs, cache.acmr,
                        medianFrameMs(renderer, viewport, scene, target, frames));
            std::fflush(stdout);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vertex_order_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
