// phong-editor: the command line. Without --headless it opens the editor window; with it, exactly
// one of the headless commands below runs in a windowless EGL context. Each command is a file of
// app/command_line/ (its options, its checks, its run); exit codes: headless/exit_codes.h.
#include "command_line.h"
#include "exit_codes.h"
#include "option_checks.h"

#include "phong/core/diagnostics.h"

#include <algorithm>
#include <iostream>

namespace {

using phong::RunMode;

// The headless commands, in the order --help lists their options.
struct CommandEntry {
    RunMode mode;
    const phong::HeadlessCommand& command;
};
const CommandEntry kHeadlessCommands[] = {
    {RunMode::Replay, phong::kReplayCommand},
    {RunMode::Render, phong::kRenderCommand},
    {RunMode::Fit, phong::kFitCommand},
    {RunMode::ExportScene, phong::kExportSceneCommand},
    {RunMode::ExportMaterial, phong::kExportMaterialCommand},
    {RunMode::Lobe, phong::kLobeCommand},
    {RunMode::FitMeasured, phong::kFitMeasuredCommand},
    {RunMode::ListMeasured, phong::kListMeasuredCommand},
    {RunMode::Bench, phong::kBenchCommand},
};

RunMode modeOf(const phong::CommandLine& c) {
    if (!c.headless) return RunMode::Window;
    for (const CommandEntry& entry : kHeadlessCommands)
        if (entry.command.chosen(c)) return entry.mode;
    return RunMode::Bench;
}

// An option of another mode would be silently ignored: say so (it is not an error, so a script
// that passes a shared set of options keeps working).
void warnAboutOptionsOfOtherModes(const phong::CommandLine& c) {
    const RunMode mode = modeOf(c);
    for (const std::string& option : c.given)
        if (!phong::modeReadsOption(mode, option))
            std::cerr << "phong-editor: warning: " << option << " has no meaning for " << phong::modeOption(mode) << "; ignored\n";
}

// The checks of the line as a whole, then the one command it chose.
int headlessMain(const phong::CommandLine& c, const phong::HeadlessCommon& common) {
    using namespace phong;
    const auto chosen = std::count_if(std::begin(kHeadlessCommands), std::end(kHeadlessCommands),
                                      [&](const CommandEntry& entry) { return entry.command.chosen(c); });
    if (chosen != 1) {
        std::cerr << "phong-editor: --headless needs exactly one of --replay SESSION, --render, --bench, --lobe, --fit, "
                     "--fit-measured NAME, --list-measured, --export-material FORMAT or --export OUT\n";
        return exit_code::kBadInput;
    }
    if (c.scene.materialGiven && c.scene.material.empty()) {
        std::cerr << "phong-editor: --material is empty: expected the id of a material of the scene\n";
        return exit_code::kBadInput;
    }
    if (c.replay.inspectGiven && c.replay.inspect.empty()) {
        std::cerr << "phong-editor: --inspect is empty: expected X,Y (a pixel's column and its row from the top)\n";
        return exit_code::kBadInput;
    }
    if (outputOverwritesAnInput(c)) return exit_code::kBadInput;
    warnAboutOptionsOfOtherModes(c);
    for (const CommandEntry& entry : kHeadlessCommands)
        if (entry.command.chosen(c)) return entry.command.run(c, common);
    return exit_code::kBadInput; // not reached: exactly one is chosen
}

} // namespace

int run(int argc, char** argv) {
    using namespace phong;
    CommandLine c;
    CLI::App app{"phong-editor: a Phong material editor (window) and its headless renderer"};
    addWindowOptions(app, c);
    addCommonOptions(app, c);
    for (const CommandEntry& entry : kHeadlessCommands) entry.command.addOptions(app, c);
    addSceneOptions(app, c);
    addDisplayOptions(app, c);
    app.set_version_flag("--version", "phong-editor 0.1.0");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "phong-editor: " << printable(e.what()) << "\n(run phong-editor --help for the options)\n";
        return exit_code::kBadInput;
    }
    readGivenOptions(app, c);
    // --export-glsl is --export-material glsl under the name the seed's users look for.
    if (c.exportMaterial.glsl) {
        if (!c.exportMaterial.format.empty() && c.exportMaterial.format != "glsl") {
            std::cerr << "phong-editor: --export-glsl and --export-material " << quote(c.exportMaterial.format) << " ask for two formats\n";
            return exit_code::kBadInput;
        }
        c.exportMaterial.format = "glsl";
    }

    HeadlessCommon common;
    const auto size = parseImageSize(c.size);
    if (!size) {
        std::cerr << "phong-editor: --size: " << quote(c.size) << " is not WxH, each side 1.." << kMaxImageSide
                  << " (for example 512x512)\n";
        return exit_code::kBadInput;
    }
    common.size = *size;
    common.samples = c.msaa;
    common.lightMarkers = c.markers;
    common.quiet = c.quiet;
    if (!c.shaderDir.empty()) common.shaderDir = c.shaderDir;
    if (c.headless) return headlessMain(c, common);
    warnAboutOptionsOfOtherModes(c);
    return runWindowOrStill(c, common);
}

int main(int argc, char** argv) {
    // Nothing may end in std::terminate: whatever escapes is reported, with its own exit code.
    try {
        return run(argc, argv);
    } catch (const phong::InputError& e) {
        std::cerr << "phong-editor: " << phong::printable(e.what()) << "\n";
        return phong::exit_code::kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "phong-editor: internal error: " << phong::printable(e.what()) << "\n";
        return phong::exit_code::kInternalError;
    } catch (...) {
        std::cerr << "phong-editor: internal error: an unknown exception\n";
        return phong::exit_code::kInternalError;
    }
}
