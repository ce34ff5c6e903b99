// --headless --replay: a session's events applied through the same command code the window
// uses, one PNG per snapshot (or final.png), optionally compared with goldens.
#include "exit_codes.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"

#include "phong/core/document.h"
#include "phong/core/session.h"

#include <unistd.h>
#include <vector>

namespace phong {
namespace {

void printWarnings(const Diagnostics& diagnostics, std::ostream& err) {
    for (const std::string& w : diagnostics.warnings) err << "phong-editor: warning: " << w << "\n";
}

} // namespace

int runReplay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
    Diagnostics diagnostics;
    Session session;
    MeshCache preloaded;
    try {
        session = loadSession(options.session, &diagnostics);
        // Every model the session shows is loaded before anything is drawn: a broken OBJ is
        // reported first and no PNG is written.
        for (const ModelSource& model : modelsShownBy(session)) {
            try {
                preloaded.get(model, &diagnostics);
            } catch (const InputError& e) {
                throw InputError(located(options.session.string(), e.what()));
            }
        }
        std::error_code ec;
        std::filesystem::create_directories(options.outDir, ec);
        if (ec || !std::filesystem::is_directory(options.outDir))
            throw InputError(located(options.outDir.string(), "cannot create the output folder"));
    } catch (const InputError& e) {
        printWarnings(diagnostics, err);
        err << "phong-editor: " << e.what() << "\n";
        return exit_code::kBadInput;
    }
    printWarnings(diagnostics, err);

    std::unique_ptr<HeadlessGpu> gpu;
    try {
        gpu = std::make_unique<HeadlessGpu>(options.common);
    } catch (const RenderError& e) {
        err << "phong-editor: cannot render: " << e.what() << "\n";
        return exit_code::kNoContext;
    }
    gpu->meshes() = std::move(preloaded); // the session's meshes are read once, above

    const bool showProgress = !options.common.quiet && ::isatty(STDERR_FILENO);
    auto shared = std::make_shared<const Session>(std::move(session));
    Document document(shared->scene);
    SessionPlayer player(shared);
    player.rewind(document);
    std::vector<std::filesystem::path> written;
    std::vector<std::string> verdicts; // one summary line per image, for --expect
    int mismatches = 0;
    Image image, diff;
    const auto snapshot = [&](const std::string& name) {
        gpu->render(document.scene(), image);
        const std::filesystem::path file = options.outDir / (name + ".png");
        writePng(file, image);
        written.push_back(file);
        if (!options.expectDir) return;
        Image golden;
        try {
            golden = readPng(*options.expectDir / (name + ".png"));
        } catch (const InputError& e) {
            verdicts.push_back("FAIL " + name + ": no golden image (" + e.what() + ")");
            ++mismatches;
            return;
        }
        const ImageComparison c = compareImages(image, golden, options.tolerance, &diff);
        writePng(options.outDir / (name + ".diff.png"), diff);
        verdicts.push_back((c.matches ? "PASS " : "FAIL ") + name + ": " + c.summary());
        if (!c.matches) ++mismatches;
    };
    try {
        while (!player.done()) {
            const SessionEvent& event = player.step(document);
            if (event.kind == SessionEvent::Kind::Snapshot) snapshot(event.snapshotName);
            if (showProgress) err << "\rphong-editor: event " << player.position() << " of " << player.size() << std::flush;
        }
        if (showProgress) err << "\n";
        if (!shared->hasSnapshots()) snapshot("final");
    } catch (const InputError& e) { // events were checked up front; only a disk problem lands here
        err << "phong-editor: " << e.what() << "\n";
        return exit_code::kBadInput;
    }
    if (!options.common.quiet)
        for (const auto& file : written) out << "wrote " << file.string() << "\n";
    for (const std::string& line : verdicts) out << line << "\n";
    return mismatches == 0 ? exit_code::kOk : exit_code::kMismatch;
}

} // namespace phong
