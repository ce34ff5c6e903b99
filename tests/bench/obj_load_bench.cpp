// Loads one OBJ file with the editor's reader and prints what it took, for
// tests/bench/obj_load_compare.sh (which measures memory around it). Not a test.
#include "phong/core/mesh.h"

#include <chrono>
#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: obj_load_bench FILE.obj\n");
        return 2;
    }
    try {
        const auto start = std::chrono::steady_clock::now();
        const phong::ObjModel model = phong::loadObj(argv[1]);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::printf("{\"load_ms\": %.2f, \"triangles\": %zu, \"vertices\": %zu}\n", ms, model.mesh.triangleCount(),
                    model.mesh.vertices.size());
    } catch (const phong::InputError& e) {
        std::fprintf(stderr, "obj_load_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
