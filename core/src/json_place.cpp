#include "phong/core/json_place.h"

#include <cmath>
#include <fstream>
#include <sstream>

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
        if (!isKnown) (place / key).warn("unknown key ignored");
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
    return value.get<int>();
}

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

Json readJsonFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::error_code ec;
        const bool exists = std::filesystem::exists(path, ec);
        throw InputError(located(path.string(), exists ? "cannot be read" : "no such file"));
    }
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return Json::parse(text.str());
    } catch (const Json::exception& e) { // parse_error, or out_of_range for numbers such as 1e999
        // nlohmann's message already says "at line L, column C".
        std::string what = e.what();
        const auto colon = what.find("parse error");
        throw InputError(located(path.string(), "not valid JSON: " + (colon == std::string::npos ? what : what.substr(colon))));
    }
}

void checkFormatHeader(const Json& root, std::string_view format, int maxVersion, const Place& place) {
    requireObject(root, place);
    const Json* f = member(root, "format");
    if (!f) place.fail("missing \"format\": \"" + std::string(format) + "\"");
    if (readString(*f, place / "format") != format)
        (place / "format").fail("expected \"" + std::string(format) + "\", found \"" + f->get<std::string>() + "\"");
    const Json* v = member(root, "version");
    if (!v) place.fail("missing \"version\"");
    const int version = readInt(*v, place / "version");
    if (version < 1) (place / "version").fail("must be 1 or more");
    if (version > maxVersion)
        (place / "version")
            .fail("version " + std::to_string(version) + " is newer than this build reads (up to " +
                  std::to_string(maxVersion) + ")");
}

} // namespace phong
