#pragma once
#include <filesystem>
#include <span>
#include <string_view>

namespace phong {

// Writes `contents` to `path` so that a crash, a kill or a full disk never leaves a half-written
// file: the bytes go to a temporary `.NAME.phong-tmp-XXXXXX` beside the target, are flushed, renamed over
// the target, and the folder is flushed too. Throws InputError naming the file on failure, and
// leaves whatever was at `path` untouched then.
//   - An existing target that is not a regular file (a device, a FIFO, a socket, a folder) is
//     refused: "PATH: not a regular file (a FIFO); not replaced".
//   - A symbolic link is followed: the link stays and the file it names is replaced.
//   - A file the user may not write (0444, or another owner's 0644) is refused, as the shell's
//     `>` refuses it, though the folder would allow the rename: "PATH: is read-only (...); not replaced".
//   - A replaced file keeps its permission bits (and owner, where allowed); a new one gets 0666
//     less the umask, as any program's new file does.
//   - Names up to NAME_MAX fit: the temporary's name is cut to fit.
//   - Temporaries of this target left by a killed process are removed first: only names with
//     the ".phong-tmp-" marker, regular files, last written over 10 minutes ago (a younger one
//     may be another process's save in progress).
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

// A set of files that belong together (a .gltf and its .bin, an OBJ, its MTL and images), written
// so that a full disk, a read-only folder or any other failure to write one leaves every file of
// the set as it was: each is written to its temporary first (as writeFileAtomically does), and
// only when all of them are there are they renamed over their targets, in the order given (the
// file that names the others last). Throws InputError naming the file that failed.
struct FileContents {
    std::filesystem::path path;
    std::string_view contents;
};
void writeFilesTogether(std::span<const FileContents> files);

// The checks writeFileAtomically makes before writing, for callers that want to refuse a bad
// output path before doing the work that produces its contents. Throws InputError as above.
void checkWritableFile(const std::filesystem::path& path);

} // namespace phong
