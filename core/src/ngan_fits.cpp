// The published Ngan et al. fits (ngan_fits.h).
#include "phong/core/ngan_fits.h"

#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"

#include <charconv>
#include <cmath>
#include <numbers>

namespace phong {

LobeBrdf NganFit::brdf(bool halfVector) const {
    return {diffuseAlbedo, specularAlbedo, sharpness, (sharpness + 2.0) / (2.0 * std::numbers::pi), halfVector};
}

namespace {

// Reads one line from left to right: a key, a number, or "[a, b, c]"; columns count from 1.
class LineReader {
public:
    LineReader(std::string_view line, std::size_t from, std::string where) : line_(line), where_(std::move(where)), pos_(from) {}

    void expect(std::string_view key) {
        const std::size_t at = line_.find(key, pos_);
        if (at == std::string_view::npos) fail("expected \"" + std::string(key) + "\"");
        pos_ = at + key.size();
    }
    double number() {
        while (pos_ < line_.size() && line_[pos_] == ' ') ++pos_;
        double value = 0.0;
        const auto [end, ec] = std::from_chars(line_.data() + pos_, line_.data() + line_.size(), value);
        if (ec != std::errc() || !std::isfinite(value)) fail("expected a number at column " + std::to_string(pos_ + 1));
        pos_ = static_cast<std::size_t>(end - line_.data());
        return value;
    }
    glm::dvec3 triple() {
        expect("[");
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) {
            if (i > 0) expect(",");
            v[i] = number();
        }
        expect("]");
        return v;
    }
    [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + ": " + what); }

private:
    std::string_view line_;
    std::string where_;
    std::size_t pos_ = 0;
};

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

} // namespace

std::map<std::string, NganFit, std::less<>> parseNganFits(std::string_view text, const std::string& file) {
    std::map<std::string, NganFit, std::less<>> fits;
    int lineNumber = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view line = trimmed(text.substr(0, end));
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        ++lineNumber;
        if (line.empty() || line.front() == '#') continue;
        const std::string where = file + ":" + std::to_string(lineNumber);
        const std::size_t equals = line.find('=');
        if (equals == std::string_view::npos) throw InputError(where + ": expected NAME = Aggregate(...)");
        const std::string name(trimmed(line.substr(0, equals)));
        if (name.empty()) throw InputError(where + ": no material name before '='");
        LineReader r(line, equals + 1, where);
        NganFit fit;
        r.expect("Lambertian(");
        r.expect("albedo =");
        fit.diffuseAlbedo = r.triple();
        r.expect("NganBlinnPhong(");
        r.expect("albedo =");
        fit.specularAlbedo = r.triple();
        r.expect("sharpness =");
        fit.sharpness = r.number();
        if (fit.sharpness <= 0.0) r.fail("the sharpness must be above 0");
        if (!fits.emplace(name, fit).second) throw InputError(where + ": \"" + printable(name, 64) + "\" is listed twice");
    }
    return fits;
}

std::map<std::string, NganFit, std::less<>> loadNganFits(const std::filesystem::path& path) {
    return parseNganFits(readInputFile(path, InputKind::FitList), path.string());
}

} // namespace phong
