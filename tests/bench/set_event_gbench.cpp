// The cost of one session "set" event as a replay pays it, with Google Benchmark: reading the
// event (commandFromJson, which checks the value) and executing it on the document (apply, with
// undo capture). The core alone: no GL, no file. Compare builds side by side:
//   build/release/tests/set_event_gbench --benchmark_repetitions=3
#include "phong/core/command.h"
#include "phong/core/document.h"
#include "phong/core/scene.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace phong;

// A scene of the size a real asset gives: eight lights.
Scene benchScene() {
    Scene scene = defaultScene();
    for (int i = static_cast<int>(scene.lights.size()); i < 8; ++i) scene.lights.push_back(Light{"l" + std::to_string(i)});
    return scene;
}

void setEvent(benchmark::State& state, const std::string& path, const Json& a, const Json& b) {
    Document document(benchScene(), [] { return 0.0; });
    const JsonContext context{"bench", {}, nullptr};
    const Json events[2] = {Json{{"op", "set"}, {"path", path}, {"value", a}},
                            Json{{"op", "set"}, {"path", path}, {"value", b}}};
    std::size_t i = 0;
    for (auto _ : state) document.execute(commandFromJson(events[i++ & 1], Place(context, "events")), EditMode::Step);
}

void materialKd(benchmark::State& state) { setEvent(state, "materials.default.kd", 0.25, 0.75); }
void lightPosition(benchmark::State& state) {
    setEvent(state, "lights.key.position", Json::array({1, 2, 3}), Json::array({3, 2, 1}));
}
void background(benchmark::State& state) {
    setEvent(state, "background", Json::array({0.1, 0.2, 0.3}), Json::array({0.3, 0.2, 0.1}));
}

} // namespace

BENCHMARK(materialKd)->Unit(benchmark::kMicrosecond);
BENCHMARK(lightPosition)->Unit(benchmark::kMicrosecond);
BENCHMARK(background)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
