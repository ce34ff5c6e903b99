// --bench --model FILE: frame times of a model with N lights, as JSON.
#include "command_line.h"

#include "exit_codes.h"

#include "phong/core/light.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--bench";
    BenchArgs& b = c.bench;
    app.add_flag("--bench", b.chosen, "Headless: time --frames frames of --model with --lights lights; prints JSON")->group(group);
    app.add_flag("--viewport", b.viewport,
                 "--bench: draw as the window's viewport does (the interactive frame; converge_ms times its refinement at rest)")
        ->group(group);
    app.add_flag("--forward", b.forward, "--bench: the forward path at one sample (the default is deferred), to compare")->group(group);
    app.add_flag("--shadows", b.shadows,
                 "--bench: every light casts shadows (the first 4); timed with the lights moving (maps drawn each frame) and still")
        ->group(group);
    app.add_option("--lights", b.lights, "--bench: number of point lights")
        ->capture_default_str()
        ->check(CLI::Range(1, kMaxLights))
        ->group(group);
    app.add_option("--frames", b.frames, "--bench: frames to time")
        ->capture_default_str()
        ->check(CLI::Range(1, kMaxBenchFrames))
        ->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& common) {
    const BenchArgs& b = c.bench;
    if (c.scene.model.empty()) {
        std::cerr << "phong-editor: --bench needs --model FILE.obj\n";
        return exit_code::kBadInput;
    }
    BenchOptions bench{common, c.scene.model, b.lights, b.frames, b.viewport, b.forward, b.shadows, displayOptionsOf(c.display)};
    bench.converge = c.converge;
    return runBench(bench, std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kBenchCommand{addOptions, [](const CommandLine& c) { return c.bench.chosen; }, run};

} // namespace phong
