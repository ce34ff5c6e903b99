#include "phong/core/input_file.h"

#include "phong/core/diagnostics.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

namespace phong {
namespace {

// The kernel's file system an open file is on (/proc, /sys and their kin), or null.
const char* kernelFileSystemOf(int fd) {
    struct statfs fs {};
    if (::fstatfs(fd, &fs) != 0) return nullptr;
    switch (static_cast<unsigned long>(fs.f_type)) {
    case 0x9fa0: return "/proc";                  // PROC_SUPER_MAGIC
    case 0x62656572: return "/sys";               // SYSFS_MAGIC
    case 0x64626720: return "/sys/kernel/debug";  // DEBUGFS_MAGIC
    case 0x74726163: return "/sys/kernel/tracing"; // TRACEFS_MAGIC
    case 0x63677270: case 0x27e0eb: return "/sys/fs/cgroup"; // CGROUP2, CGROUP
    case 0x73636673: return "/sys/kernel/security"; // SECURITYFS_MAGIC
    default: return nullptr;
    }
}

std::string describeType(mode_t mode) {
    if (S_ISREG(mode)) return {};
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a plain file";
}

// Closes the descriptor on every path out of the readers.
struct FileDescriptor {
    int fd;
    explicit FileDescriptor(int f) : fd(f) {}
    FileDescriptor(FileDescriptor&& other) noexcept : fd(other.fd) { other.fd = -1; }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    FileDescriptor& operator=(FileDescriptor&&) = delete;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw InputError(located(path.string(), what));
}

std::string tooLargeFor(const InputKindInfo& info) {
    return "larger than " + std::to_string(info.maxBytes / kMiB) + " MiB, the most a " + std::string(info.name) + " file may have";
}

// The file opened for reading, once every rule of readInputFile holds (a name without NUL, a
// regular file that is not the kernel's, within the kind's cap), blocking reads again; `st` its
// status.
FileDescriptor openInput(const std::filesystem::path& path, const InputKindInfo& info, struct stat& st) {
    // A name is a C string to the system: "ok.png\0.jpg" (a URI's ok.png%00.jpg) would open ok.png.
    if (std::string shown = path.string(); shown.find('\0') != std::string::npos) {
        // Shown with the NUL as %00: a message is a C string too.
        for (std::size_t at = shown.find('\0'); at != std::string::npos; at = shown.find('\0', at)) shown.replace(at, 1, "%00");
        fail(shown, "its name holds a NUL byte (%00 in a URI), which no file name can");
    }
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
    FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) {
        const int error = errno;
        if (error == ENOENT) fail(path, "no such file");
        fail(path, std::string("cannot be read: ") + std::strerror(error));
    }
    if (::fstat(file.fd, &st) != 0) fail(path, std::string("cannot be read: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) fail(path, "not a regular file (" + describeType(st.st_mode) + ")");
    // The kernel's files look regular (often of size 0) but are not data: /proc/kmsg's read
    // never returns. Told by the file system the open file is on, so a link to one is caught too.
    if (const char* kernel = kernelFileSystemOf(file.fd)) fail(path, std::string("a file of the kernel's ") + kernel + ", not an input");
    if (static_cast<std::uint64_t>(st.st_size) > info.maxBytes) fail(path, tooLargeFor(info));
    const int flags = ::fcntl(file.fd, F_GETFL);
    if (flags >= 0) ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK);
    return file;
}

} // namespace

const InputKindInfo& inputKindInfo(InputKind kind) {
    for (const InputKindInfo& info : kInputKinds)
        if (info.kind == kind) return info;
    return kInputKinds.front();
}

std::string lowerExtension(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

std::string notRegularFileKind(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    return describeType(st.st_mode);
}

std::string readInputFile(const std::filesystem::path& path, InputKind kind) {
    const InputKindInfo& info = inputKindInfo(kind);
    struct stat st {};
    const FileDescriptor file = openInput(path, info, st);
    const std::uint64_t cap = info.maxBytes;
    const std::string tooLarge = tooLargeFor(info);

    std::string contents;
    contents.resize(static_cast<std::size_t>(st.st_size));
    std::size_t used = 0;
    for (;;) {
        if (used == contents.size()) {
            // Full: a one-byte read says whether there is more, before the buffer grows (a file
            // read at its size is read without a second buffer of that size).
            char probe = 0;
            const ssize_t more = ::read(file.fd, &probe, 1);
            if (more == 0) break;
            if (more < 0) {
                if (errno == EINTR) continue;
                fail(path, std::string("cannot be read: ") + std::strerror(errno));
            }
            // The file grew since fstat (or reports size 0, as some special files do): read on, capped.
            if (used >= cap) fail(path, tooLarge);
            const std::uint64_t grown = std::min<std::uint64_t>(cap, std::max<std::uint64_t>(used + used / 2, 64 * 1024));
            contents.resize(static_cast<std::size_t>(grown));
            contents[used++] = probe;
            continue;
        }
        const ssize_t n = ::read(file.fd, contents.data() + used, contents.size() - used);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(path, std::string("cannot be read: ") + std::strerror(errno));
        }
        used += static_cast<std::size_t>(n);
    }
    contents.resize(used);
    return contents;
}

std::string readInputFileRange(const std::filesystem::path& path, InputKind kind, std::uint64_t offset, std::uint64_t length) {
    struct stat st {};
    const FileDescriptor file = openInput(path, inputKindInfo(kind), st);
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (offset > size || length > size - offset)
        fail(path, "is " + std::to_string(size) + " bytes long: bytes " + std::to_string(offset) + " to " +
                       std::to_string(offset + length) + " are past its end");
    std::string contents(static_cast<std::size_t>(length), '\0');
    std::size_t used = 0;
    while (used < contents.size()) {
        const ssize_t n = ::pread(file.fd, contents.data() + used, contents.size() - used, static_cast<off_t>(offset + used));
        if (n == 0) fail(path, "ended while it was read (it shrank)");
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(path, std::string("cannot be read: ") + std::strerror(errno));
        }
        used += static_cast<std::size_t>(n);
    }
    return contents;
}

} // namespace phong
