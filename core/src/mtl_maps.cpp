#include "mtl_maps.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace phong {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Reads one token from `text` at `at`, skipping spaces before it; empty at the end.
std::string_view nextToken(std::string_view text, std::size_t& at) {
    while (at < text.size() && isSpace(text[at])) ++at;
    const std::size_t from = at;
    while (at < text.size() && !isSpace(text[at])) ++at;
    return text.substr(from, at - from);
}

bool readFloat(std::string_view token, float& out) {
    if (token.empty()) return false;
    if (token.front() == '+') token.remove_prefix(1);
    float value = 0.0f;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value)) return false;
    out = value;
    return true;
}

// The options with a fixed argument count that the editor parses but does not draw.
struct UndrawnOption {
    std::string_view name;
    int arguments;
};
constexpr UndrawnOption kUndrawnOptions[] = {{"-blendu", 1}, {"-blendv", 1}, {"-boost", 1}, {"-cc", 1},
                                             {"-texres", 1}, {"-type", 1}};

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

bool isRegularFile(const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
}

// `relative` under `folder`, each component matched without regard to case where the exact
// one is missing. Empty when a component matches nothing.
std::filesystem::path findIgnoringCase(const std::filesystem::path& folder, const std::filesystem::path& relative) {
    std::filesystem::path at = folder;
    for (const auto& component : relative) {
        const std::string name = component.string();
        if (name.empty() || name == ".") continue;
        std::error_code ec;
        if (std::filesystem::exists(at / component, ec)) {
            at /= component;
            continue;
        }
        const std::string wanted = lower(name);
        std::filesystem::path match;
        std::filesystem::directory_iterator it(at.empty() ? std::filesystem::path(".") : at, ec), end;
        for (std::size_t seen = 0; !ec && it != end && seen < 100000; it.increment(ec), ++seen)
            if (lower(it->path().filename().string()) == wanted) {
                match = it->path().filename();
                break;
            }
        if (match.empty()) return {};
        at /= match;
    }
    return at;
}

bool isWindowsAbsolute(std::string_view p) {
    return (p.size() >= 3 && std::isalpha(static_cast<unsigned char>(p[0])) && p[1] == ':' && (p[2] == '\\' || p[2] == '/')) ||
           (p.size() >= 2 && p[0] == '\\' && p[1] == '\\');
}

} // namespace

std::optional<MapSlot> mapSlotForStatement(std::string_view statement) {
    if (statement == "map_Bump" || statement == "map_bump" || statement == "bump") return MapSlot::Bump;
    if (statement == "map_ke") return MapSlot::Emission; // as some exporters spell it
    for (const MapSlotInfo& info : kMapSlots)
        if (info.key == statement) return info.slot;
    return std::nullopt;
}

bool isUndrawnMapStatement(std::string_view keyword) {
    static constexpr std::string_view kUndrawn[] = {"disp", "decal", "refl", "map_refl",
                                                    "map_Ps", "map_aat", "map_Ni", "map_Tr", "map_Tf"};
    return std::find(std::begin(kUndrawn), std::end(kUndrawn), keyword) != std::end(kUndrawn);
}

MapStatement parseMapStatement(std::string_view rest) {
    MapStatement out;
    std::size_t at = 0;
    for (;;) {
        std::size_t before = at;
        const std::string_view option = nextToken(rest, at);
        if (option.empty()) {
            out.problem = "no file name";
            return out;
        }
        if (option.size() < 2 || option[0] != '-' || std::isdigit(static_cast<unsigned char>(option[1]))) {
            // The file name: the rest of the line, spaces inside it kept, trailing ones not.
            std::string_view name = rest.substr(before);
            while (!name.empty() && isSpace(name.front())) name.remove_prefix(1);
            while (!name.empty() && isSpace(name.back())) name.remove_suffix(1);
            out.map.path = std::string(name);
            return out;
        }
        const auto argument = [&]() { return nextToken(rest, at); };
        // One to three numbers (u [v [w]]): v keeps its default when not given; w, a 3D texture's, is not drawn.
        const auto vector = [&](glm::vec2& v) {
            float values[3];
            int count = 0;
            for (; count < 3; ++count) {
                const std::size_t keep = at;
                if (!readFloat(argument(), values[count])) {
                    at = keep;
                    break;
                }
            }
            if (count == 0) return false;
            v.x = values[0];
            if (count > 1) v.y = values[1];
            return true;
        };
        if (option == "-o" || option == "-s") {
            if (!vector(option == "-o" ? out.map.offset : out.map.scale)) out.problem = std::string(option) + " needs numbers";
        } else if (option == "-t") {
            glm::vec2 ignored;
            if (!vector(ignored)) out.problem = "-t needs numbers";
            out.notDrawn.emplace_back("-t");
        } else if (option == "-bm") {
            if (!readFloat(argument(), out.map.bumpMultiplier)) out.problem = "-bm needs a number";
        } else if (option == "-clamp") {
            const std::string_view v = argument();
            if (v != "on" && v != "off") out.problem = "-clamp needs on or off";
            out.map.clamp = v == "on";
        } else if (option == "-imfchan") {
            const std::string_view v = argument();
            const auto it = std::find(kMapChannelNames.begin() + 1, kMapChannelNames.end(), v);
            if (it == kMapChannelNames.end()) {
                out.problem = "-imfchan needs one of r, g, b, m, l, z";
            } else {
                out.map.channel = static_cast<MapChannel>(it - kMapChannelNames.begin());
            }
        } else if (option == "-mm") {
            if (!readFloat(argument(), out.map.base) || !readFloat(argument(), out.map.gain)) out.problem = "-mm needs two numbers";
        } else {
            const auto undrawn = std::find_if(std::begin(kUndrawnOptions), std::end(kUndrawnOptions),
                                              [&](const UndrawnOption& o) { return o.name == option; });
            if (undrawn == std::end(kUndrawnOptions)) {
                out.problem = "unknown option " + quote(option, 20);
                return out;
            }
            for (int i = 0; i < undrawn->arguments; ++i) argument();
            out.notDrawn.emplace_back(option);
        }
        if (!out.problem.empty()) return out;
    }
}

ResolvedTexture resolveTexturePath(const std::filesystem::path& folder, std::string_view written) {
    const std::filesystem::path asWritten = folder / std::filesystem::path(std::string(written));
    if (isRegularFile(asWritten)) return {asWritten, true, ""};
    std::string slashes(written);
    std::replace(slashes.begin(), slashes.end(), '\\', '/');
    if (isWindowsAbsolute(written)) {
        const std::filesystem::path beside = folder / std::filesystem::path(slashes).filename();
        if (isRegularFile(beside)) return {beside, true, "an absolute Windows path: the file of that name beside the MTL"};
        const std::filesystem::path other = findIgnoringCase(folder, std::filesystem::path(slashes).filename());
        if (!other.empty() && isRegularFile(other))
            return {other, true, "an absolute Windows path: the file of that name beside the MTL, in another case"};
        return {asWritten, false, ""};
    }
    if (slashes != written && isRegularFile(folder / slashes))
        return {folder / slashes, true, "Windows separators ('\\') read as '/'"};
    const std::filesystem::path other = findIgnoringCase(folder, std::filesystem::path(slashes));
    if (!other.empty() && isRegularFile(other)) return {other, true, "the file on disk has another case"};
    return {asWritten, false, ""};
}

} // namespace phong
