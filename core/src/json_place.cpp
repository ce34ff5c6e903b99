#include "phong/core/json_place.h"

#include "phong/core/input_file.h"

#include <climits>
#include <cmath>
#include <sstream>
#include <vector>

namespace phong {

Place Place::operator/(std::string_view key) const {
    return Place(*context_, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

Place Place::operator[](std::size_t index) const {
    return Place(*context_, path_ + "[" + std::to_string(index) + "]");
}

std::string Place::where() const {
    if (context_->file.empty()) return path_;
    return path_.empty() ? context_->file : context_->file + ": " + path_;
}

void Place::fail(const std::string& problem) const { throw InputError(located(where(), problem)); }

void Place::warn(const std::string& problem) const {
    if (context_->diagnostics) context_->diagnostics->warn(located(where(), problem));
}

namespace {
std::string typeName(const Json& value) { return value.type_name(); }
} // namespace

const Json& requireObject(const Json& value, const Place& place) {
    if (!value.is_object()) place.fail("expected an object, found " + typeName(value));
    return value;
}

const Json& requireArray(const Json& value, const Place& place) {
    if (!value.is_array()) place.fail("expected an array, found " + typeName(value));
    return value;
}

const Json* member(const Json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

void warnUnknownKeys(const Json& object, std::initializer_list<std::string_view> known, const Place& place) {
    for (const auto& [key, value] : object.items()) {
        bool isKnown = false;
        for (std::string_view k : known) isKnown = isKnown || k == key;
        if (!isKnown) (place / printable(key, 64)).warn("unknown key ignored");
    }
}

float readNumber(const Json& value, const Place& place) {
    if (!value.is_number()) place.fail("expected a number, found " + typeName(value));
    const double d = value.get<double>();
    if (!std::isfinite(d) || std::abs(d) > 1e30) place.fail("expected a finite number");
    return static_cast<float>(d);
}

float readClamped(const Json& value, const Place& place, float lo, float hi) {
    const float v = readNumber(value, place);
    if (v < lo || v > hi) {
        const float clamped = v < lo ? lo : hi;
        std::ostringstream message;
        message << v << " is outside [" << lo << ", " << hi << "], clamped to " << clamped;
        place.warn(message.str());
        return clamped;
    }
    return v;
}

bool readBool(const Json& value, const Place& place) {
    if (!value.is_boolean()) place.fail("expected true or false, found " + typeName(value));
    return value.get<bool>();
}

std::string readString(const Json& value, const Place& place) {
    if (!value.is_string()) place.fail("expected a string, found " + typeName(value));
    return value.get<std::string>();
}

int readInt(const Json& value, const Place& place) {
    if (!value.is_number_integer()) place.fail("expected an integer, found " + typeName(value));
    // get<int>() would truncate: 4294967297 would read as 1.
    const bool fits = value.is_number_unsigned() ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
                                                 : value.get<std::int64_t>() >= INT_MIN && value.get<std::int64_t>() <= INT_MAX;
    if (!fits) place.fail(value.dump() + " is too large for an integer here");
    return static_cast<int>(value.get<std::int64_t>());
}

std::string readText(const Json& value, const Place& place) {
    if (value.is_string()) return value.get<std::string>();
    const Json* hex = value.is_object() ? member(value, "hex") : nullptr;
    if (!hex || value.size() != 1 || !hex->is_string())
        place.fail("expected a string (or {\"hex\": \"...\"}), found " + typeName(value));
    const std::string& digits = hex->get_ref<const std::string&>();
    if (digits.size() % 2 != 0) (place / "hex").fail("needs an even number of hex digits");
    const auto nibble = [&](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        (place / "hex").fail(quote(std::string(1, c)) + " is not a hex digit");
    };
    std::string bytes;
    for (std::size_t i = 0; i < digits.size(); i += 2)
        bytes += static_cast<char>(nibble(digits[i]) * 16 + nibble(digits[i + 1]));
    return bytes;
}

Json toJsonText(const std::string& text) {
    if (isValidUtf8(text)) return text;
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string hex;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        hex += kDigits[u >> 4];
        hex += kDigits[u & 15u];
    }
    return Json{{"hex", hex}};
}

Json withTextsEncoded(const Json& value) {
    if (value.is_string()) return toJsonText(value.get<std::string>());
    if (value.is_array()) {
        Json out = Json::array();
        for (const Json& element : value) out.push_back(withTextsEncoded(element));
        return out;
    }
    if (value.is_object()) {
        Json out = Json::object();
        for (const auto& [key, element] : value.items()) out[key] = withTextsEncoded(element);
        return out;
    }
    return value;
}

namespace {

void checkFiniteAt(const Json& value, const std::string& path, const std::string& file) {
    if (value.is_number_float() && !std::isfinite(value.get<double>()))
        throw InputError(located(file, "refusing to write " + (path.empty() ? std::string("a value") : path) +
                                           ": not a finite number (a file that could not be read back)"));
    if (value.is_array())
        for (std::size_t i = 0; i < value.size(); ++i) checkFiniteAt(value[i], path + "[" + std::to_string(i) + "]", file);
    if (value.is_object())
        for (const auto& [key, element] : value.items()) checkFiniteAt(element, path.empty() ? key : path + "." + key, file);
}

} // namespace

std::string jsonFileText(const Json& value, const std::string& file) {
    checkFiniteAt(value, "", file);
    return value.dump(2) + "\n";
}

std::string jsonLineText(const Json& value, const std::string& what) {
    checkFiniteAt(value, "", what);
    return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string dumpForDisplay(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

glm::vec3 readVec3(const Json& value, const Place& place) {
    if (!value.is_array() || value.size() != 3)
        place.fail(value.is_array() ? "expected 3 numbers, found " + std::to_string(value.size())
                                    : "expected an array of 3 numbers, found " + typeName(value));
    return {readNumber(value[0], place[0]), readNumber(value[1], place[1]), readNumber(value[2], place[2])};
}

glm::vec3 readVec3Clamped(const Json& value, const Place& place, float lo, float hi) {
    readVec3(value, place); // type and length first, so the message is about the whole array
    return {readClamped(value[0], place[0], lo, hi), readClamped(value[1], place[1], lo, hi),
            readClamped(value[2], place[2], lo, hi)};
}

Json toJson(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }

namespace {

// One open container while scanning for depth: which child of it the scan is in.
struct OpenContainer {
    bool object;
    std::size_t index = 0;  // arrays: the element
    std::string key;        // objects: the last key
    bool expectKey = true;  // objects: the next string is a key
};

std::string keyPath(const std::vector<OpenContainer>& open) {
    std::string path;
    for (const OpenContainer& c : open) {
        if (c.object) {
            path += (path.empty() ? "" : ".") + c.key;
        } else {
            path += "[" + std::to_string(c.index) + "]";
        }
    }
    return path;
}

// Refuses nesting deeper than kMaxJsonDepth before nlohmann builds (and later walks) it: a
// value nested a million deep would overflow the stack of any recursive reader.
void checkNestingOf(std::string_view text, const std::string& file) {
    std::vector<OpenContainer> open;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {
            const std::size_t start = ++i;
            while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
            if (!open.empty() && open.back().object && open.back().expectKey)
                open.back().key = text.substr(start, std::min(i, text.size()) - start);
        } else if (c == '{' || c == '[') {
            if (open.size() == kMaxJsonDepth) {
                std::string where = keyPath(open);
                throw InputError(located(file, (where.empty() ? std::string() : printable(where, 200) + ": ") +
                                                   "nested more than " + std::to_string(kMaxJsonDepth) + " deep"));
            }
            open.push_back(OpenContainer{c == '{', 0, {}, true});
        } else if ((c == '}' || c == ']') && !open.empty()) {
            open.pop_back();
        } else if (c == ',' && !open.empty()) {
            ++open.back().index;
            open.back().expectKey = true;
        } else if (c == ':' && !open.empty()) {
            open.back().expectKey = false;
        }
    }
}

} // namespace

void checkJsonNesting(std::string_view text, const std::string& file) { checkNestingOf(text, file); }

Json parseJsonText(std::string_view text, const std::string& file) {
    checkNestingOf(text, file);
    try {
        return Json::parse(text);
    } catch (const Json::exception& e) { // parse_error, or out_of_range for numbers such as 1e999
        // nlohmann's message already says "at line L, column C".
        std::string what = e.what();
        const auto colon = what.find("parse error");
        throw InputError(located(file, "not valid JSON: " + (colon == std::string::npos ? what : what.substr(colon))));
    }
}

Json readJsonFile(const std::filesystem::path& path) {
    return parseJsonText(readInputFile(path, InputKind::JsonText), path.string());
}

int checkFormatHeader(const Json& root, std::string_view format, int maxVersion, const Place& place) {
    requireObject(root, place);
    const Json* f = member(root, "format");
    if (!f) place.fail("missing \"format\": \"" + std::string(format) + "\"");
    if (readString(*f, place / "format") != format)
        (place / "format").fail("expected \"" + std::string(format) + "\", found " + quote(f->get<std::string>()));
    const Json* v = member(root, "version");
    if (!v) place.fail("missing \"version\"");
    const int version = readInt(*v, place / "version");
    if (version < 1) (place / "version").fail("must be 1 or more");
    if (version > maxVersion)
        (place / "version")
            .fail("version " + std::to_string(version) + " is newer than this build reads (up to " +
                  std::to_string(maxVersion) + ")");
    return version;
}

} // namespace phong
