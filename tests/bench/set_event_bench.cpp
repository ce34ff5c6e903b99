// The cost of one session "set" event as a replay pays it: reading the event (commandFromJson,
// which checks the value) and executing it on the document (apply, with undo capture). Prints
// microseconds per event for a few paths. A benchmark, not a test: run it by hand and compare
// builds side by side (docs and the issue notes say how).
#include "phong/core/command.h"
#include "phong/core/document.h"
#include "phong/core/scene.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace {

using namespace phong;

// A scene of the size a real asset gives: eight lights.
Scene benchScene() {
    Scene scene = defaultScene();
    for (int i = static_cast<int>(scene.lights.size()); i < 8; ++i) scene.lights.push_back(PointLight{"l" + std::to_string(i)});
    return scene;
}

double microsecondsPerSet(const std::string& path, const Json& a, const Json& b, int iterations) {
    Document document(benchScene(), [] { return 0.0; });
    const JsonContext context{"bench", {}, nullptr};
    const Json events[2] = {Json{{"op", "set"}, {"path", path}, {"value", a}},
                            Json{{"op", "set"}, {"path", path}, {"value", b}}};
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < iterations; ++i)
        document.execute(commandFromJson(events[i & 1], Place(context, "events")), EditMode::Step);
    const std::chrono::duration<double, std::micro> elapsed = std::chrono::steady_clock::now() - start;
    return elapsed.count() / iterations;
}

} // namespace

int main(int argc, char** argv) {
    const int iterations = argc > 1 ? std::stoi(argv[1]) : 20000;
    const struct {
        const char* path;
        Json a, b;
    } cases[] = {
        {"materials.default.kd", 0.25, 0.75}, // "material.kd" before session version 2: the same edit
        {"lights.key.position", Json::array({1, 2, 3}), Json::array({3, 2, 1})},
        {"background", Json::array({0.1, 0.2, 0.3}), Json::array({0.3, 0.2, 0.1})},
    };
    std::printf("{\"iterations\": %d", iterations);
    for (const auto& c : cases) std::printf(", \"%s_us\": %.3f", c.path, microsecondsPerSet(c.path, c.a, c.b, iterations));
    std::printf("}\n");
    return 0;
}
