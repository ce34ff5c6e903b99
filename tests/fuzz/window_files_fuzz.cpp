// Files the window keeps for itself and reads at every start: recent.json (the file browser's
// lists) and last-scene.json (the autosave, a session). (workspace.json's reader needs ImGui,
// which the fuzz build leaves out; the UI tests cover it.)
// A file the program wrote must read back: each is saved again from what was read and reread.
// The input is written to a private temporary folder, since these readers take a path.
#include "fuzz_input.h"
#include "recent_files.h"

#include "phong/core/atomic_file.h"
#include "phong/core/session.h"

#include <cstdlib>
#include <filesystem>
#include <stdlib.h>
#include <string>

namespace {

const std::filesystem::path& folder() {
    static const std::filesystem::path made = [] {
        std::string pattern = (std::filesystem::temp_directory_path() / "phong-window-files-fuzz-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) std::abort();
        return std::filesystem::path(pattern);
    }();
    return made;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    const std::filesystem::path input = folder() / "input.json", again = folder() / "again.json";
    writeFileAtomically(input, fuzz::bytes(data, size));
    fuzz::refuseOrAccept([&] {
        const RecentFiles recent = loadRecentFiles(input);
        saveRecentFiles(again, recent);
        if (loadRecentFiles(again).files != recent.files) std::abort();
    });
    fuzz::refuseOrAccept([&] {
        const Session last = loadSession(input);
        saveSession(again, Session{last.scene, {}});
        (void)loadSession(again); // throws InputError only if a written file cannot be read: a bug
    });
    return 0;
}
