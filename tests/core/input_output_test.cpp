// Files that are not what they seem: every read is of a regular file, capped; every write
// replaces a regular file atomically and refuses anything else. Device nodes and FIFOs are made
// in the test's own folder (mknod needs root; those cases skip otherwise).
#include "phong/core/atomic_file.h"
#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/obj_export.h"
#include "phong/core/preset.h"
#include "phong/core/session.h"
#include "support/input_error.h"
#include "support/test_paths.h"

#include <climits>
#include <csignal>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <atomic>
#include <thread>
#include <chrono>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace phong {
namespace {

using test::readText;
using test::TempDir;
using test::writeText;

using test::inputErrorOf;

// A character device like /dev/zero (1, 5): endless zeros. Made here, never the machine's own.
bool makeZeroDevice(const std::filesystem::path& path) {
    return ::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 5)) == 0;
}

TEST(InputFile, RefusesFifosFoldersAndDevicesAtOnce) {
    TempDir dir;
    ASSERT_EQ(::mkfifo((dir / "fifo.json").c_str(), 0600), 0);
    std::filesystem::create_directory(dir / "folder.json");
    // Each of these would block forever or read until memory ran out if opened naively.
    EXPECT_EQ(inputErrorOf([&] { readInputFile(dir / "fifo.json", InputKind::JsonText); }),
              (dir / "fifo.json").string() + ": not a regular file (a FIFO)");
    EXPECT_NE(inputErrorOf([&] { readJsonFile(dir / "folder.json"); }).find("folder.json: not a regular file (a folder)"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { loadSession(dir / "fifo.json"); }).find("not a regular file"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { loadPreset(dir / "fifo.json"); }).find("not a regular file"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { loadObj(dir / "fifo.json"); }).find("not a regular file"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { loadMtl(dir / "fifo.json"); }).find("not a regular file"), std::string::npos);
    if (!makeZeroDevice(dir / "zero.obj")) GTEST_SKIP() << "mknod needs root";
    EXPECT_NE(inputErrorOf([&] { loadObj(dir / "zero.obj"); }).find("zero.obj: not a regular file (a character device)"),
              std::string::npos);
}

// Issue 38: /proc/kmsg is a regular file of size 0 whose read never returns; files of the
// kernel's file systems are not inputs, however they are named (a link to one included).
// Issue 38: "ok.png%00.jpg" in a URI silently opened ok.png (the system reads a name up to its NUL).
TEST(InputFile, ANameHoldingANulByteIsRefusedNotCutShort) {
    TempDir dir;
    writeText(dir / "ok.png", "x");
    const std::filesystem::path withNul = (dir / "ok.png").string() + std::string(1, '\0') + ".jpg";
    EXPECT_NE(inputErrorOf([&] { readInputFile(withNul, InputKind::Texture); }).find("its name holds a NUL byte"), std::string::npos);
}

TEST(InputFile, FilesOfTheKernelsFileSystemsAreNotInputs) {
    TempDir dir;
    EXPECT_EQ(inputErrorOf([&] { readInputFile("/proc/self/status", InputKind::Texture); }),
              "/proc/self/status: a file of the kernel's /proc, not an input");
    std::filesystem::create_symlink("/proc/self/status", dir / "status.mtl");
    EXPECT_EQ(inputErrorOf([&] { loadMtl(dir / "status.mtl"); }).find((dir / "status.mtl").string() + ": a file of the kernel's /proc"), 0u);
    if (std::filesystem::is_regular_file("/sys/kernel/uevent_seqnum")) {
        EXPECT_EQ(inputErrorOf([&] { readInputFile("/sys/kernel/uevent_seqnum", InputKind::JsonText); }),
                  "/sys/kernel/uevent_seqnum: a file of the kernel's /sys, not an input");
    }
}

// One image out of a large GLB is read by range (gltf.h's readGltfEmbeddedImage): under the
// same rules as a whole file, and never past its end.
TEST(InputFile, ARangeIsReadUnderTheSameRulesAndNeverPastTheEnd) {
    TempDir dir;
    writeText(dir / "ten.bin", "0123456789");
    EXPECT_EQ(readInputFileRange(dir / "ten.bin", InputKind::Gltf, 2, 3), "234");
    EXPECT_EQ(readInputFileRange(dir / "ten.bin", InputKind::Gltf, 10, 0), "");
    EXPECT_EQ(inputErrorOf([&] { readInputFileRange(dir / "ten.bin", InputKind::Gltf, 8, 5); }),
              (dir / "ten.bin").string() + ": is 10 bytes long: bytes 8 to 13 are past its end");
    EXPECT_EQ(inputErrorOf([&] { readInputFileRange(dir / "ten.bin", InputKind::Gltf, ~0ull, 2); }),
              (dir / "ten.bin").string() + ": is 10 bytes long: bytes 18446744073709551615 to 1 are past its end");
    ASSERT_EQ(::mkfifo((dir / "fifo.glb").c_str(), 0600), 0);
    EXPECT_EQ(inputErrorOf([&] { readInputFileRange(dir / "fifo.glb", InputKind::Gltf, 0, 20); }),
              (dir / "fifo.glb").string() + ": not a regular file (a FIFO)");
    EXPECT_EQ(inputErrorOf([&] { readInputFileRange("/proc/self/status", InputKind::Gltf, 0, 1); }),
              "/proc/self/status: a file of the kernel's /proc, not an input");
}

TEST(InputFile, FollowsLinksToRegularFiles) {
    TempDir dir;
    writeText(dir / "real.json", "{\"a\": 1}");
    std::filesystem::create_symlink(dir / "real.json", dir / "link.json");
    EXPECT_EQ(readInputFile(dir / "link.json", InputKind::JsonText), "{\"a\": 1}");
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    std::filesystem::create_symlink(dir / "fifo", dir / "to-fifo.json");
    EXPECT_NE(inputErrorOf([&] { readJsonFile(dir / "to-fifo.json"); }).find("not a regular file"), std::string::npos);
}

TEST(InputFile, RefusesFilesOverTheCapForTheirKind) {
    TempDir dir;
    // A sparse file: 1 byte over the JSON cap, without writing 64 MiB.
    const std::filesystem::path big = dir / "big.json";
    writeText(big, "{}");
    std::filesystem::resize_file(big, inputKindInfo(InputKind::JsonText).maxBytes + 1);
    EXPECT_EQ(inputErrorOf([&] { readJsonFile(big); }), big.string() + ": larger than 64 MiB, the most a JSON file may have");
    std::filesystem::resize_file(big, inputKindInfo(InputKind::JsonText).maxBytes);
    EXPECT_EQ(inputErrorOf([&] { readJsonFile(big); }), "(no error)"); // read whole: "{}" then zero bytes, which end JSON text
    EXPECT_EQ(inputErrorOf([&] { readJsonFile(dir / "absent.json"); }), (dir / "absent.json").string() + ": no such file");
}

TEST(InputFile, PresetFolderSkipsWhatIsNotARegularFile) {
    TempDir dir;
    savePreset(dir / "good.json", Material{});
    ASSERT_EQ(::mkfifo((dir / "stuck.json").c_str(), 0600), 0);
    Diagnostics d;
    const std::vector<Material> presets = PresetLibrary(dir.path()).list(&d);
    EXPECT_EQ(presets.size(), 1u);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("stuck.json: not a regular file (a FIFO) (preset skipped)"), std::string::npos)
        << d.warnings[0];
}

TEST(InputFile, AnMtlThatIsAFifoIsSkippedWithAWarning) {
    TempDir dir;
    writeText(dir / "tri.obj", "mtllib stuck.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    ASSERT_EQ(::mkfifo((dir / "stuck.mtl").c_str(), 0600), 0);
    Diagnostics d;
    const ObjModel model = loadObj(dir / "tri.obj", &d);
    EXPECT_EQ(model.mesh.indices.size(), 3u);
    modelMaterials(ModelSource{Primitive::Sphere, (dir / "tri.obj").string()}, &d); // the MTL is read here
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    EXPECT_NE(all.find("stuck.mtl: not a regular file (a FIFO)"), std::string::npos) << all;
}

// --- writes ---

mode_t modeOf(const std::filesystem::path& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return st.st_mode;
}

TEST(AtomicFile, RefusesToReplaceWhatIsNotARegularFile) {
    TempDir dir;
    ASSERT_EQ(::mkfifo((dir / "fifo.png").c_str(), 0600), 0);
    std::filesystem::create_directory(dir / "folder.png");
    EXPECT_EQ(inputErrorOf([&] { writeFileAtomically(dir / "fifo.png", "x"); }),
              (dir / "fifo.png").string() + ": not a regular file (a FIFO); not replaced");
    EXPECT_TRUE(S_ISFIFO(modeOf(dir / "fifo.png")));
    EXPECT_NE(inputErrorOf([&] { writeFileAtomically(dir / "folder.png", "x"); }).find("not a regular file (a folder)"),
              std::string::npos);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "folder.png"));
    if (!makeZeroDevice(dir / "null")) GTEST_SKIP() << "mknod needs root";
    // What happened to the machine's /dev/null: a rename over a device node.
    EXPECT_NE(inputErrorOf([&] { writeFileAtomically(dir / "null", "x"); }).find("not a regular file (a character device)"),
              std::string::npos);
    EXPECT_TRUE(S_ISCHR(modeOf(dir / "null")));
    std::filesystem::create_symlink(dir / "null", dir / "to-null.png");
    EXPECT_NE(inputErrorOf([&] { writeFileAtomically(dir / "to-null.png", "x"); }).find("not a regular file"), std::string::npos);
    EXPECT_TRUE(S_ISCHR(modeOf(dir / "null")));
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
        EXPECT_FALSE(entry.path().filename().string().starts_with(".")) << "temporary left: " << entry.path();
}

TEST(AtomicFile, FollowsALinkAndReplacesItsTarget) {
    TempDir dir;
    std::filesystem::create_directory(dir / "real");
    writeText(dir / "real" / "scene.json", "old");
    std::filesystem::create_symlink("real/scene.json", dir / "link.json"); // relative, as users make them
    writeFileAtomically(dir / "link.json", "new");
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
    EXPECT_EQ(readText(dir / "real" / "scene.json"), "new");
    // A dangling link creates the file it names, as a shell's > does.
    std::filesystem::create_symlink("real/later.json", dir / "dangling.json");
    writeFileAtomically(dir / "dangling.json", "made");
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "dangling.json"));
    EXPECT_EQ(readText(dir / "real" / "later.json"), "made");
}

TEST(AtomicFile, KeepsPermissionsAndGivesNewFilesTheUmask) {
    TempDir dir;
    writeText(dir / "private.json", "old");
    ::chmod((dir / "private.json").c_str(), 0600);
    writeFileAtomically(dir / "private.json", "new");
    EXPECT_EQ(modeOf(dir / "private.json") & 07777, 0600u);
    EXPECT_EQ(readText(dir / "private.json"), "new");

    const mode_t previous = ::umask(027);
    writeFileAtomically(dir / "fresh.json", "x");
    ::umask(previous);
    EXPECT_EQ(modeOf(dir / "fresh.json") & 07777, 0640u); // 0666 less 027
}

TEST(AtomicFile, SavesNamesUpToNameMax) {
    TempDir dir;
    for (const std::size_t length : {248u, 250u, 255u}) {
        const std::string name = std::string(length - 5, 'n') + ".json";
        ASSERT_EQ(name.size(), length);
        writeFileAtomically(dir / name, "a");
        writeFileAtomically(dir / name, "b"); // replacing too
        EXPECT_EQ(readText(dir / name), "b") << length;
    }
}

// Backdates a file's modification time, as a temporary a killed process left an hour ago.
void makeOld(const std::filesystem::path& file) {
    std::filesystem::last_write_time(file, std::filesystem::file_time_type::clock::now() - std::chrono::hours(1));
}

TEST(AtomicFile, RemovesTemporariesAKilledSaveLeftBehind) {
    TempDir dir;
    writeText(dir / "scene.json", "old");
    writeText(dir / ".scene.json.phong-tmp-Ab3dE9", "half-written by a process that was killed");
    makeOld(dir / ".scene.json.phong-tmp-Ab3dE9");
    writeText(dir / ".other.json.phong-tmp-Ab3dE9", "another file's temporary: not ours to remove");
    makeOld(dir / ".other.json.phong-tmp-Ab3dE9");
    writeText(dir / ".scene.json.phong-tmp-not-six-letters", "not a temporary name");
    makeOld(dir / ".scene.json.phong-tmp-not-six-letters");
    writeFileAtomically(dir / "scene.json", "new");
    EXPECT_FALSE(std::filesystem::exists(dir / ".scene.json.phong-tmp-Ab3dE9"));
    EXPECT_TRUE(std::filesystem::exists(dir / ".other.json.phong-tmp-Ab3dE9"));
    EXPECT_TRUE(std::filesystem::exists(dir / ".scene.json.phong-tmp-not-six-letters"));
    // A long name's temporary is cut to fit NAME_MAX; that one is found too.
    const std::string longName = std::string(250, 'l') + ".json";
    writeText(dir / longName, "old");
    const std::string stale = "." + longName.substr(0, NAME_MAX - 1 - 11 - 6) + ".phong-tmp-Zz9Zz9";
    ASSERT_EQ(stale.size(), static_cast<std::size_t>(NAME_MAX));
    writeText(dir / stale, "stale");
    makeOld(dir / stale);
    writeFileAtomically(dir / longName, "new");
    EXPECT_FALSE(std::filesystem::exists(dir / stale));
}

TEST(AtomicFile, LeavesFilesThatAreNotItsOwnOldTemporaries) {
    TempDir dir;
    writeText(dir / "out.png", "old");
    // A user's file that happens to look like the old ".NAME.XXXXXX" pattern.
    writeText(dir / ".out.png.backup", "the user's backup");
    makeOld(dir / ".out.png.backup");
    // Another process's save of the same target, in progress: young, so not stale.
    writeText(dir / ".out.png.phong-tmp-Live01", "being written");
    writeFileAtomically(dir / "out.png", "new");
    EXPECT_EQ(readText(dir / ".out.png.backup"), "the user's backup");
    EXPECT_TRUE(std::filesystem::exists(dir / ".out.png.phong-tmp-Live01"));
    EXPECT_EQ(readText(dir / "out.png"), "new");
}

TEST(AtomicFile, ConcurrentSavesOfOneTargetAllSucceed) {
    TempDir dir;
    std::atomic<int> failures{0};
    std::vector<std::thread> writers;
    for (int w = 0; w < 8; ++w)
        writers.emplace_back([&, w] {
            for (int i = 0; i < 10; ++i) {
                try {
                    writeFileAtomically(dir / "target.json", std::to_string(w) + ":" + std::to_string(i));
                } catch (const InputError&) {
                    ++failures;
                }
            }
        });
    for (std::thread& t : writers) t.join();
    EXPECT_EQ(failures.load(), 0);
    int temporaries = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) temporaries += entry.path().filename() != "target.json";
    EXPECT_EQ(temporaries, 0);
}

} // namespace

namespace {

// Runs `action` with files limited to `bytes` (RLIMIT_FSIZE: a write past it fails with EFBIG,
// as on a full disk), SIGXFSZ ignored so the write fails instead of killing the test.
template <typename Action>
void withFileSizeLimit(rlim_t bytes, Action action) {
    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = old;
    limited.rlim_cur = bytes;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
    action();
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
}

} // namespace

// A set of files that belong together is replaced wholly or not at all: the second failing (a
// full disk) leaves the first as it was too, and no temporary behind.
TEST(AtomicFile, ASetOfFilesIsReplacedWhollyOrNotAtAll) {
    TempDir dir;
    writeText(dir / "scene.mtl", "old mtl");
    writeText(dir / "scene.obj", "old obj");
    const std::string mtl = "newmtl a\n", obj(8000, 'v');
    std::string error;
    withFileSizeLimit(4096, [&] {
        const FileContents files[] = {{dir / "scene.mtl", mtl}, {dir / "scene.obj", obj}};
        error = inputErrorOf([&] { writeFilesTogether(files); });
    });
    EXPECT_NE(error.find("scene.obj: cannot write"), std::string::npos) << error;
    EXPECT_EQ(readText(dir / "scene.mtl"), "old mtl") << "the MTL stays with the OBJ it belongs to";
    EXPECT_EQ(readText(dir / "scene.obj"), "old obj");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 2) << "no temporary left behind";

    // And an OBJ export, whose OBJ is far larger than its MTL, the same way.
    const MeshData sphere = makePrimitive(Primitive::Sphere);
    withFileSizeLimit(4096, [&] { error = inputErrorOf([&] { writeObj(starterScene(), sphere, dir / "scene.obj"); }); });
    EXPECT_NE(error.find("scene.obj"), std::string::npos) << error;
    EXPECT_EQ(readText(dir / "scene.mtl"), "old mtl");
    EXPECT_EQ(readText(dir / "scene.obj"), "old obj");

    const FileContents both[] = {{dir / "scene.mtl", mtl}, {dir / "scene.obj", "o"}};
    writeFilesTogether(both);
    EXPECT_EQ(readText(dir / "scene.mtl"), mtl);
    EXPECT_EQ(readText(dir / "scene.obj"), "o");
}

} // namespace phong

namespace phong {

// A read-only file (or another owner's) is not replaced though its folder is writable: the
// shell's `>` refuses it too. Run as a user who is not root (root may write any file): as
// "nobody" in a child process when the tests run as root.
TEST(AtomicFile, AFileTheUserMayNotWriteIsNotReplacedThoughTheFolderAllowsIt) {
    TempDir dir;
    const std::filesystem::path file = dir / "theirs.obj";
    writeText(file, "theirs");
    ::chmod(file.c_str(), 0444);
    ::chmod(dir.path().c_str(), 0777); // writable by anyone: the rename alone would be allowed
    const auto attempt = [&]() -> int {
        const std::string error = test::inputErrorOf([&] { writeFileAtomically(file, "mine"); });
        if (error.find("theirs.obj: is read-only (its permissions do not let you write it); not replaced") == std::string::npos)
            return 1;
        if (test::readText(file) != "theirs") return 2;
        // A file the user may write is replaced as before.
        writeFileAtomically(dir / "mine.obj", "mine");
        return test::readText(dir / "mine.obj") == "mine" ? 0 : 3;
    };
    if (::geteuid() != 0) {
        EXPECT_EQ(attempt(), 0);
        return;
    }
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(10);
        ::_exit(attempt());
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: not refused or another message; 2: replaced; 3: a writable file was not; 10: no user nobody";
}

} // namespace phong
