// --headless --replay: a session's events applied through the same command code the window
// uses, one PNG per snapshot (or final.png), optionally compared with goldens.
#include "exit_codes.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/document.h"
#include "phong/core/scene_inputs.h"
#include "phong/core/session.h"

#include <unistd.h>
#include <vector>

namespace phong {
namespace {

// The output folder, made when missing; refused when it is something else or is the golden folder.
void prepareOutputFolder(const ReplayOptions& options) {
    std::error_code ec;
    if (options.expectDir) {
        if (!std::filesystem::is_directory(*options.expectDir, ec))
            throw InputError(located(options.expectDir->string(), std::filesystem::exists(*options.expectDir, ec)
                                                                      ? "--expect: not a folder"
                                                                      : "--expect: no such folder"));
    }
    if (std::filesystem::exists(options.outDir, ec) && !std::filesystem::is_directory(options.outDir, ec))
        throw InputError(located(options.outDir.string(), "--out: exists and is not a folder"));
    std::filesystem::create_directories(options.outDir, ec);
    if (ec || !std::filesystem::is_directory(options.outDir, ec))
        throw InputError(located(options.outDir.string(), "--out: cannot create the output folder"));
    if (options.expectDir && std::filesystem::equivalent(options.outDir, *options.expectDir, ec))
        throw InputError(located(options.outDir.string(),
                                 "--out and --expect are the same folder: the replay would overwrite the goldens"));
}

// The session, every model it shows (loaded into `preloaded` before anything is drawn, so a
// broken OBJ is reported first and no PNG is written), --inspect's pixel and the output folder.
Session readAndCheck(const ReplayOptions& options, MeshCache& preloaded, Diagnostics& diagnostics) {
    Session session = loadSession(options.session, &diagnostics);
    // Every model the session shows is loaded before anything is drawn: a broken OBJ is
    // reported first and no PNG is written.
    for (const ModelSource& model : modelsShownBy(session)) {
        try {
            preloaded.get(model, &diagnostics);
        } catch (const InputError& e) {
            throw InputError(located(options.session.string(), e.what()));
        }
    }
    warnAboutUnknownParts(session, preloaded, options.session.string(), diagnostics);
    if (options.inspect &&
        (options.inspect->x < 0 || options.inspect->y < 0 || options.inspect->x >= options.common.size.width ||
         options.inspect->y >= options.common.size.height))
        throw InputError("--inspect " + std::to_string(options.inspect->x) + "," + std::to_string(options.inspect->y) +
                         ": outside the " + std::to_string(options.common.size.width) + "x" +
                         std::to_string(options.common.size.height) + " image (columns and rows count from 0)");
    prepareOutputFolder(options);
    return session;
}

// Each snapshot: its PNG (and --inspect's JSON), compared with its golden under --expect (and
// the difference image written beside it).
struct Snapshots {
    const ReplayOptions& options;
    HeadlessGpu& gpu;
    const Report& report;
    std::vector<std::filesystem::path> written;
    std::vector<std::string> verdicts; // one summary line per image, for --expect
    int mismatches = 0;
    Image image, diff;

    Snapshots(const ReplayOptions& o, HeadlessGpu& g, const Report& r) : options(o), gpu(g), report(r) {}

    void take(const Scene& scene, const std::string& name) {
        gpu.render(scene, image);
        for (const std::string& problem : gpu.renderer().takeTextureProblems()) report.warning(problem);
        for (const std::string& note : gpu.renderer().takeNotes()) report.note(note);
        const std::filesystem::path file = options.outDir / (name + ".png");
        // A snapshot named like a file the scene is drawn from (a texture beside the model, with
        // --out-dir there) would replace it: refused, exit 2, before anything of it is written.
        const std::filesystem::path outputs[] = {file, options.outDir / (name + ".inspect.json"),
                                                 options.outDir / (name + ".diff.png")};
        refuseOverwritingSceneInputs(outputs, scene);
        writePng(file, image);
        written.push_back(file);
        if (options.inspect) {
            const std::filesystem::path json = options.outDir / (name + ".inspect.json");
            writeFileAtomically(
                json, jsonFileText(gpu.inspect(scene, image, options.inspect->x, options.inspect->y), json.string()));
            written.push_back(json);
        }
        if (!anyModelPixel(image, scene))
            report.warning(file.string() + ": no pixel of the model is in view (the image is all background)");
        if (options.expectDir) compareWithGolden(name);
    }

    void compareWithGolden(const std::string& name) {
        Image golden;
        try {
            golden = readPng(*options.expectDir / (name + ".png"));
        } catch (const InputError& e) {
            verdicts.push_back("FAIL " + name + ": no golden image (" + printable(e.what()) + ")");
            ++mismatches;
            return;
        }
        const ImageComparison c = compareImages(image, golden, options.tolerance, &diff);
        writePng(options.outDir / (name + ".diff.png"), diff);
        verdicts.push_back((c.matches ? "PASS " : "FAIL ") + name + ": " + c.summary());
        if (!c.matches) ++mismatches;
    }
};

} // namespace

int runReplay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    Diagnostics diagnostics;
    Session session;
    MeshCache preloaded;
    try {
        session = readAndCheck(options, preloaded, diagnostics);
    } catch (const InputError& e) {
        report.warnings(diagnostics);
        report.error(e.what());
        return exit_code::kBadInput;
    }
    report.warnings(diagnostics);

    std::unique_ptr<HeadlessGpu> gpu;
    try {
        gpu = std::make_unique<HeadlessGpu>(options.common);
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    } catch (const RenderError& e) {
        report.error(std::string("cannot render: ") + e.what());
        return exit_code::kNoContext;
    }
    gpu->meshes() = std::move(preloaded); // the session's meshes are read once, above

    const bool showProgress = !options.common.quiet && ::isatty(STDERR_FILENO);
    auto shared = std::make_shared<const Session>(std::move(session));
    Document document(shared->scene);
    SessionPlayer player(shared);
    player.rewind(document);
    Snapshots snapshots(options, *gpu, report);
    const auto listWritten = [&] {
        if (!options.common.quiet)
            for (const auto& file : snapshots.written) out << "wrote " << printableName(file.string()) << "\n";
    };
    try {
        while (!player.done()) {
            const SessionEvent& event = player.step(document);
            if (event.kind == SessionEvent::Kind::Snapshot) snapshots.take(document.scene(), event.snapshotName);
            if (showProgress)
                err << "\rphong-editor: event " << player.position() << " of " << player.size() << std::flush;
        }
        if (showProgress) err << "\n";
        if (!shared->hasSnapshots()) snapshots.take(document.scene(), "final");
    } catch (const InputError& e) { // events were checked up front: a disk problem, or a snapshot over an input
        listWritten();
        report.error(e.what());
        return exit_code::kBadInput;
    } catch (const RenderError& e) { // the images already written stay, and are listed
        listWritten();
        report.error("cannot render event " + std::to_string(player.position()) + ": " + e.what());
        return exit_code::kNoContext;
    }
    listWritten();
    for (const std::string& line : snapshots.verdicts) out << line << "\n";
    return snapshots.mismatches == 0 ? exit_code::kOk : exit_code::kMismatch;
}

} // namespace phong
