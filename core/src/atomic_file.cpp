#include "phong/core/atomic_file.h"

#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"

#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace phong {
namespace {

constexpr std::size_t kTempSuffixLength = 6; // random characters, as mkstemp's XXXXXX
// Marks this program's temporaries: only names with it are ever removed as stale, so a user's
// ".out.png.backup" beside out.png is never taken for one.
constexpr std::string_view kTempMarker = ".phong-tmp-";
// A temporary older than this is left over from a killed process; a younger one may be another
// process's write in progress (a save takes milliseconds; an fsync on a slow disk, seconds).
constexpr auto kStaleAfter = std::chrono::minutes(10);

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
    throw InputError(located(path.string(), what + ": " + std::strerror(error)));
}

// The file a write to `path` lands in: `path` itself, or what its chain of links names.
std::filesystem::path resolveLinks(const std::filesystem::path& path) {
    std::filesystem::path current = path;
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!std::filesystem::is_symlink(std::filesystem::symlink_status(current, ec))) return current;
        const std::filesystem::path next = std::filesystem::read_symlink(current, ec);
        if (ec) fail(path, "cannot read the link", ec.value());
        current = next.is_absolute() ? next : current.parent_path() / next;
    }
    throw InputError(located(path.string(), "too many levels of symbolic links"));
}

// ".NAME.phong-tmp-" with NAME cut so that the whole temporary name fits NAME_MAX.
std::string tempPrefix(const std::filesystem::path& target) {
    const std::string name = target.filename().string();
    const std::size_t room = NAME_MAX - 1 - kTempMarker.size() - kTempSuffixLength;
    return "." + name.substr(0, room) + std::string(kTempMarker);
}

bool isTempOf(const std::string& entry, const std::string& prefix) {
    return entry.size() == prefix.size() + kTempSuffixLength && entry.compare(0, prefix.size(), prefix) == 0;
}

// Removes this target's temporaries that a killed process left: this program's (the marker),
// regular files (not links), and old enough that no live write can own them.
void removeStaleTemporaries(const std::filesystem::path& folder, const std::string& prefix) {
    std::error_code ec;
    const auto now = std::filesystem::file_time_type::clock::now();
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        std::error_code typeError;
        if (!isTempOf(name, prefix) || entry.is_symlink(typeError) || !entry.is_regular_file(typeError)) continue;
        const auto written = std::filesystem::last_write_time(entry.path(), typeError);
        if (!typeError && now - written > kStaleAfter) std::filesystem::remove(entry.path(), typeError);
    }
}

struct TempFile {
    std::string path;
    int fd = -1;
};

TempFile createTemp(const std::filesystem::path& target, const std::filesystem::path& folder, const std::string& prefix) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    std::random_device seed;
    std::minstd_rand random(seed());
    std::uniform_int_distribution<std::size_t> pick(0, sizeof(kAlphabet) - 2);
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = prefix;
        for (std::size_t i = 0; i < kTempSuffixLength; ++i) name += kAlphabet[pick(random)];
        TempFile temp{(folder / name).string(), -1};
        // 0666: the kernel applies the umask, so a new file gets what any program's new file gets.
        temp.fd = ::open(temp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (temp.fd >= 0) return temp;
        if (errno != EEXIST) fail(target, "cannot create a temporary file in " + folder.string(), errno);
    }
    fail(target, "cannot create a temporary file in " + folder.string(), EEXIST);
}

void syncFolder(const std::filesystem::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return; // the rename is done; a folder that cannot be opened cannot be flushed either
    ::fsync(fd);
    ::close(fd);
}

std::filesystem::path folderOf(const std::filesystem::path& file) {
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

// The file a write to `path` replaces, after the checks: links followed, a regular file or none.
std::filesystem::path checkedTarget(const std::filesystem::path& path) {
    const std::filesystem::path target = resolveLinks(path);
    const std::string kind = notRegularFileKind(target);
    if (!kind.empty()) throw InputError(located(path.string(), "not a regular file (" + kind + "); not replaced"));
    if (target.filename().empty()) throw InputError(located(path.string(), "names a folder, not a file"));
    // A file the user may not write is not replaced, though the rename over it would be allowed
    // by the folder: the shell's `>` refuses it too (root may write any file, and does).
    if (::access(target.c_str(), F_OK) == 0 && ::access(target.c_str(), W_OK) != 0 && errno == EACCES)
        throw InputError(located(path.string(), "is read-only (its permissions do not let you write it); not replaced"));
    std::error_code ec;
    if (!std::filesystem::is_directory(folderOf(target), ec))
        throw InputError(located(path.string(), "the folder " + folderOf(target).string() + " does not exist"));
    return target;
}

} // namespace

void checkWritableFile(const std::filesystem::path& path) { checkedTarget(path); }

namespace {

// A file's new contents written, flushed and closed in a temporary beside it, not yet renamed
// over it.
struct PreparedFile {
    std::filesystem::path path, target;
    std::string temp;
};

PreparedFile prepare(const std::filesystem::path& path, std::string_view contents) {
    const std::filesystem::path target = checkedTarget(path);
    const std::filesystem::path folder = folderOf(target);
    struct stat old {};
    const bool replacing = ::stat(target.c_str(), &old) == 0;

    const std::string prefix = tempPrefix(target);
    removeStaleTemporaries(folder, prefix);
    const TempFile temp = createTemp(path, folder, prefix);

    const auto abandon = [&](const std::string& what) {
        const int error = errno;
        ::close(temp.fd);
        ::unlink(temp.path.c_str());
        fail(path, what, error);
    };
    std::size_t written = 0;
    while (written < contents.size()) {
        const ssize_t n = ::write(temp.fd, contents.data() + written, contents.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("cannot write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (replacing) {
        if (::fchown(temp.fd, old.st_uid, old.st_gid) != 0) {
            // Only root may give a file away; anyone else keeps their own ownership, as an editor does.
        }
        if (::fchmod(temp.fd, old.st_mode & 07777) != 0) abandon("cannot keep the permissions");
    }
    if (::fsync(temp.fd) != 0) abandon("cannot flush to disk");
    if (::close(temp.fd) != 0) {
        const int error = errno;
        ::unlink(temp.path.c_str());
        fail(path, "cannot close", error);
    }
    return {path, target, temp.path};
}

void commit(const PreparedFile& file) {
    if (std::rename(file.temp.c_str(), file.target.c_str()) != 0) {
        const int error = errno;
        ::unlink(file.temp.c_str());
        fail(file.path, "cannot replace", error);
    }
    syncFolder(folderOf(file.target));
}

} // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) { commit(prepare(path, contents)); }

void writeFilesTogether(std::span<const FileContents> files) {
    std::vector<PreparedFile> prepared;
    prepared.reserve(files.size());
    try {
        for (const FileContents& file : files) prepared.push_back(prepare(file.path, file.contents));
    } catch (...) {
        for (const PreparedFile& p : prepared) ::unlink(p.temp.c_str());
        throw;
    }
    for (std::size_t i = 0; i < prepared.size(); ++i) {
        try {
            commit(prepared[i]);
        } catch (...) {
            for (std::size_t j = i + 1; j < prepared.size(); ++j) ::unlink(prepared[j].temp.c_str());
            throw;
        }
    }
}

} // namespace phong
