// --replay SESSION --out DIR: a session's snapshots, compared with goldens under --expect.
#include "command_line.h"

#include "exit_codes.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--replay";
    ReplayArgs& r = c.replay;
    app.add_option("--replay", r.session, "Headless: replay this session, one PNG per snapshot")->group(group);
    app.add_option("--expect", r.expect, "Headless --replay: compare each image with GOLDEN_DIR/<name>.png")->group(group);
    app.add_option("--tolerance", r.tolerance, "--expect: a channel may differ by this much (of 255)")
        ->capture_default_str()
        ->check(CLI::Range(0, 255))
        ->group(group);
    app.add_option("--max-fraction", r.maxFraction, "--expect: fraction of pixels allowed over the tolerance")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0))
        ->check(finiteNumber())
        ->group(group);
    app.add_option("--inspect", r.inspect, "--replay: write DIR/<snapshot>.inspect.json with every term at pixel X,Y (row from the top)")
        ->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& common) {
    const ReplayArgs& r = c.replay;
    if (c.out.empty()) {
        std::cerr << "phong-editor: --replay needs --out DIR\n";
        return exit_code::kBadInput;
    }
    ReplayOptions o{common, r.session, c.out, std::nullopt, ImageTolerance{r.tolerance, r.maxFraction}};
    if (!r.expect.empty()) o.expectDir = r.expect;
    if (!r.inspect.empty()) {
        o.inspect = parsePixelPosition(r.inspect);
        if (!o.inspect) {
            std::cerr << "phong-editor: --inspect " << quote(r.inspect) << ": expected X,Y (a pixel's column and its row from the top)\n";
            return exit_code::kBadInput;
        }
    }
    return runReplay(o, std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kReplayCommand{addOptions, [](const CommandLine& c) { return !c.replay.session.empty(); }, run};

} // namespace phong
