#pragma once
// Reading a file the user named. Every file the program reads goes through readInputFile: it is
// opened once (following links), checked to be a regular file and read whole up to a cap for its
// kind, so a FIFO, a device or a folder is refused at once instead of blocking or reading until
// memory runs out. The caps are the one table below; docs/file-formats.md lists them.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace phong {

enum class InputKind { JsonText, Mtl, Obj, Image, Shader, UiSettings, Texture, Gltf, MeasuredBrdf, FitList, Environment };

struct InputKindInfo {
    InputKind kind;
    std::string_view name;  // for messages
    std::uint64_t maxBytes; // larger files are refused
};

inline constexpr std::uint64_t kMiB = 1024ull * 1024ull;

inline constexpr std::array<InputKindInfo, 11> kInputKinds{{
    {InputKind::JsonText, "JSON", 64 * kMiB},    // sessions, presets, scenes, the autosave
    {InputKind::Mtl, "MTL", 64 * kMiB},      // material libraries
    {InputKind::Obj, "OBJ", 4096 * kMiB},    // models: a 2-million-triangle scan is about 150 MiB
    {InputKind::Image, "PNG", 256 * kMiB},   // goldens, references
    {InputKind::Shader, "GLSL", 4 * kMiB},   // --shader-dir files
    {InputKind::UiSettings, "ImGui settings", 1 * kMiB}, // imgui.ini: window places ImGui keeps
    {InputKind::Texture, "texture image", 256 * kMiB}, // a material's maps: PNG, JPEG, TGA, BMP, GIF
    {InputKind::Gltf, "glTF", 2048 * kMiB},  // .gltf, .glb and their .bin buffers (tinygltf takes at most 4 GiB)
    {InputKind::MeasuredBrdf, "MERL BRDF", 64 * kMiB}, // a MERL .binary file is 34,992,012 bytes
    {InputKind::FitList, "fit list", 1 * kMiB},        // published BRDF fits (ngan_fits.h): 86 lines of text
    {InputKind::Environment, "environment image", 512 * kMiB}, // .hdr panoramas: a 16k x 8k one is about 400 MiB
}};

const InputKindInfo& inputKindInfo(InputKind kind);

// The whole file. InputError "PATH: no such file", "PATH: not a regular file (a FIFO)",
// "PATH: larger than N MiB", "PATH: cannot be read: <reason>".
std::string readInputFile(const std::filesystem::path& path, InputKind kind);
// `length` bytes from `offset` of a file that passes the same checks: one image out of a large
// GLB without reading the rest. InputError when the range runs past the file's end.
std::string readInputFileRange(const std::filesystem::path& path, InputKind kind, std::uint64_t offset, std::uint64_t length);

// The file name's extension in lower case (".PNG" -> ".png"): file kinds are told apart by it
// whatever case a user or another tool wrote.
std::string lowerExtension(const std::filesystem::path& path);

// What `path` is when it is not a regular file ("a FIFO", "a folder", "a character device"), or
// an empty string for a regular file, a link to one, or a path that does not exist.
std::string notRegularFileKind(const std::filesystem::path& path);

} // namespace phong
