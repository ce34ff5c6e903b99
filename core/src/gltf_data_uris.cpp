#include "gltf_data_uris.h"

#include <array>

namespace phong {
namespace {

constexpr std::string_view kPrefixes[] = {"data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,"};

// The end of the JSON string literal whose opening quote is at `open` (the index of its closing
// quote), or npos when the text ends first.
std::size_t stringEnd(std::string_view text, std::size_t open) {
    for (std::size_t i = open + 1; i < text.size(); ++i) {
        if (text[i] == '\\') ++i;
        else if (text[i] == '"') return i;
    }
    return std::string_view::npos;
}

std::size_t skipSpace(std::string_view text, std::size_t i) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
    return i;
}

// Base64 (RFC 4648, padded or not; a JSON escape "\/" read as "/") decoded; nullopt for
// anything else in it.
std::optional<std::vector<unsigned char>> decodeBase64(std::string_view text) {
    std::array<int, 256> value{};
    value.fill(-1);
    const std::string_view alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (std::size_t i = 0; i < alphabet.size(); ++i) value[static_cast<unsigned char>(alphabet[i])] = static_cast<int>(i);
    std::vector<unsigned char> out;
    out.reserve(text.size() / 4 * 3 + 3);
    unsigned accumulated = 0;
    int bits = 0;
    std::size_t padding = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\\') {
            if (i + 1 >= text.size() || text[i + 1] != '/') return std::nullopt;
            c = text[++i];
        }
        if (c == '=') {
            ++padding;
            continue;
        }
        const int v = value[static_cast<unsigned char>(c)];
        if (v < 0 || padding > 0) return std::nullopt; // a character past the padding
        accumulated = (accumulated << 6) | static_cast<unsigned>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<unsigned char>((accumulated >> bits) & 0xFFu));
        }
    }
    if (padding > 2) return std::nullopt;
    return out;
}

} // namespace

std::string dataUriPlaceholder(std::size_t index) { return "phong-editor data URI " + std::to_string(index) + ".bin"; }

std::optional<DataUriBuffers> takeDataUriBuffers(std::string_view json, DataUriBytes keep) {
    DataUriBuffers out;
    std::size_t copiedTo = 0; // json[0, copiedTo) is in out.json
    // The containers open at i, each with the key it is the value of: only /buffers/N/uri is
    // taken (an image's data URI stays, so it is still read as the file's own image).
    struct Level {
        char kind;
        std::string_view key;
    };
    std::vector<Level> open;
    std::string_view key; // the key whose value comes next, in an object
    const auto inBuffer = [&] {
        return open.size() == 3 && open[0].kind == '{' && open[1].kind == '[' && open[1].key == "buffers" && open[2].kind == '{';
    };
    for (std::size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (c == '{' || c == '[') {
            open.push_back({c, key});
            key = {};
            continue;
        }
        if (c == '}' || c == ']') {
            if (!open.empty()) open.pop_back();
            key = {};
            continue;
        }
        if (c == ',') key = {};
        if (c != '"') continue;
        const std::size_t close = stringEnd(json, i);
        if (close == std::string_view::npos) break;
        const std::string_view text = json.substr(i + 1, close - i - 1);
        const std::size_t after = skipSpace(json, close + 1);
        const std::size_t start = i;
        i = close;
        if (after < json.size() && json[after] == ':' && !open.empty() && open.back().kind == '{') {
            key = text; // a key: its value follows
            i = after;
            continue;
        }
        if (key != "uri" || !inBuffer() || text.size() < kDecodedDataUriMinBytes) continue;
        for (const std::string_view prefix : kPrefixes) {
            if (text.substr(0, prefix.size()) != prefix) continue;
            std::optional<std::vector<unsigned char>> bytes = decodeBase64(text.substr(prefix.size()));
            if (!bytes) break;
            const std::string name = dataUriPlaceholder(out.bytes.size());
            out.json.append(json.substr(copiedTo, start + 1 - copiedTo));
            out.json.append(name);
            copiedTo = close;
            out.bytes.emplace(name, keep == DataUriBytes::Keep ? std::move(*bytes) : std::vector<unsigned char>());
            break;
        }
    }
    if (out.bytes.empty()) return std::nullopt;
    out.json.append(json.substr(copiedTo));
    return out;
}

} // namespace phong
