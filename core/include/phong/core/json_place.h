#pragma once
// Reading JSON input with messages that name the file and the key path.
//
// A Place is where a value sits ("presets/gold.json: material.kd", "s.json: events[3].value");
// the read helpers throw InputError there for a wrong type, length or a non-finite number, and
// warn there (unknown key ignored, value clamped).
#include "phong/core/diagnostics.h"

#include <filesystem>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace phong {

using Json = nlohmann::json;

// What a reader needs besides the JSON itself.
struct JsonContext {
    std::string file;              // shown in every message; may be empty
    std::filesystem::path baseDir; // relative OBJ and preset paths are taken from here
    Diagnostics* diagnostics = nullptr;
    // The format version of the file being read, where its meaning depends on it (a version-1
    // session has one material); 0 stands for the newest this build writes.
    int version = 0;
};

class Place {
public:
    Place(const JsonContext& context, std::string path) : context_(&context), path_(std::move(path)) {}

    Place operator/(std::string_view key) const;
    Place operator[](std::size_t index) const;

    const JsonContext& context() const { return *context_; }
    const std::string& path() const { return path_; }
    std::string where() const;

    [[noreturn]] void fail(const std::string& problem) const;
    void warn(const std::string& problem) const;

private:
    const JsonContext* context_;
    std::string path_;
};

const Json& requireObject(const Json& value, const Place& place);
const Json& requireArray(const Json& value, const Place& place);
// The member `key` of `object`, or nullptr.
const Json* member(const Json& object, std::string_view key);
// Warns about every key of `object` not in `known`.
void warnUnknownKeys(const Json& object, std::initializer_list<std::string_view> known, const Place& place);

float readNumber(const Json& value, const Place& place);                   // any finite number
float readClamped(const Json& value, const Place& place, float lo, float hi); // clamped with a warning
bool readBool(const Json& value, const Place& place);
std::string readString(const Json& value, const Place& place);
int readInt(const Json& value, const Place& place);                        // fits in int, or fails
// A name or a path: a JSON string, or {"hex": "..."} for bytes that are not UTF-8 (Linux allows
// any bytes in file names; JSON strings must be UTF-8). toJsonText writes that form back.
std::string readText(const Json& value, const Place& place);
Json toJsonText(const std::string& text);
// `value` with every string that is not UTF-8 rewritten as {"hex": "..."}, so dump() cannot throw.
Json withTextsEncoded(const Json& value);
// What every writer of a JSON file writes: `value` indented, with a final newline. A number that
// is not finite (which nlohmann writes as null, and no reader here reads back) throws InputError
// naming `file` and the key path: nothing the program writes may fail to read back.
std::string jsonFileText(const Json& value, const std::string& file);
// The same check for one line of JSON (a report on standard output); `what` names it.
std::string jsonLineText(const Json& value, const std::string& what);
// For messages and labels: never throws, bytes that are not UTF-8 become U+FFFD.
std::string dumpForDisplay(const Json& value);
glm::vec3 readVec3(const Json& value, const Place& place);                          // three finite numbers
glm::vec3 readVec3Clamped(const Json& value, const Place& place, float lo, float hi); // each clamped

Json toJson(glm::vec3 v);

// Containers nest at most this deep in any file we read; deeper is refused before parsing.
inline constexpr std::size_t kMaxJsonDepth = 64;

// Parses JSON text; malformed text, or nesting deeper than kMaxJsonDepth, throws InputError
// naming `file` (and the key path where the nesting is too deep).
Json parseJsonText(std::string_view text, const std::string& file);
// The nesting rule alone, for JSON another reader parses (tinygltf's recursive conversion):
// throws the same InputError as parseJsonText for text nested deeper than kMaxJsonDepth.
void checkJsonNesting(std::string_view text, const std::string& file);
// Parses a whole file read with readInputFile (regular files only, size capped); a missing,
// unreadable or malformed file throws InputError naming it.
Json readJsonFile(const std::filesystem::path& path);

// Checks the "format" and "version" header of a file that `reader` understands up to `maxVersion`;
// returns the version.
int checkFormatHeader(const Json& root, std::string_view format, int maxVersion, const Place& place);

} // namespace phong
