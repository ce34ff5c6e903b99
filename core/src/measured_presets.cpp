// Presets fitted to measured materials, their "measured_fit" object and the shipped ones
// (measured_presets.h).
#include "phong/core/measured_presets.h"

#include "phong/core/atomic_file.h"
#include "phong/core/preset.h"
#include "phong/data/shipped_files.h"

#include <cmath>
#include <tuple>

namespace phong {

Json toJson(const MeasuredPreset& p) {
    Json j = presetToJson(p.material);
    j["measured_fit"] = Json{{"source", toJsonText(p.source)},
                             {"shading", std::string(toString(p.shading))},
                             {"error", p.error},
                             {"ngan_error", p.nganError ? Json(*p.nganError) : Json(nullptr)}};
    return j;
}

namespace {

// An error as written: a double (readNumber's float would lose the last digits of a fit's figure).
double readFigure(const Json& value, const Place& place) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) place.fail("expected a finite number");
    return value.get<double>();
}

} // namespace

std::optional<MeasuredPreset> measuredPresetFromJson(const Json& root, const Place& place) {
    const Json* fit = member(root, "measured_fit");
    if (!fit) return std::nullopt;
    const Place at = place / "measured_fit";
    requireObject(*fit, at);
    warnUnknownKeys(*fit, {"source", "shading", "error", "ngan_error"}, at);
    MeasuredPreset p;
    p.material = presetFromJson(root, place);
    const auto required = [&](std::string_view key) -> const Json& {
        const Json* v = member(*fit, key);
        if (!v) at.fail("has no \"" + std::string(key) + "\"");
        return *v;
    };
    p.source = readText(required("source"), at / "source");
    const std::string shading = readString(required("shading"), at / "shading");
    const std::optional<ShadingModel> model = shadingFromString(shading);
    if (!model || *model == ShadingModel::Gouraud) (at / "shading").fail("\"" + shading + "\": expected phong or blinn-phong");
    p.shading = *model;
    p.error = readFigure(required("error"), at / "error");
    if (const Json* ngan = member(*fit, "ngan_error"); ngan && !ngan->is_null()) p.nganError = readFigure(*ngan, at / "ngan_error");
    return p;
}

void saveMeasuredPreset(const std::filesystem::path& path, const MeasuredPreset& preset) {
    writeFileAtomically(path, jsonFileText(toJson(preset), path.string()));
}

std::optional<MeasuredPreset> loadMeasuredPreset(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    const JsonContext context{path.string(), path.parent_path(), nullptr};
    return measuredPresetFromJson(readJsonFile(path), Place(context, ""));
}

std::string applyFittedLook(Scene& scene, const MeasuredPreset& preset) {
    std::string changed;
    if (!scene.normalizeEnergy) changed = "energy normalisation on";
    if (scene.shading != preset.shading) changed += (changed.empty() ? "" : ", ") + std::string(toString(preset.shading)) + " shading";
    scene.normalizeEnergy = true;
    scene.shading = preset.shading;
    return changed;
}

std::string measuredPresetFileName(const std::string& source, ShadingModel shading) {
    return source + "." + std::string(toString(shading)) + ".json";
}

const std::vector<MeasuredPreset>& shippedMeasuredPresets() {
    // Immutable once read: the embedded files do not change while the program runs.
    static const std::vector<MeasuredPreset> presets = [] {
        constexpr std::string_view kFolder = "measured/presets/";
        std::vector<MeasuredPreset> out;
        for (const data::ShippedFile& file : data::embedded()) {
            if (file.name.substr(0, kFolder.size()) != kFolder) continue;
            const std::string name = "data/" + std::string(file.name);
            const JsonContext context{name, {}, nullptr};
            if (std::optional<MeasuredPreset> p = measuredPresetFromJson(parseJsonText(file.contents(), name), Place(context, "")))
                out.push_back(std::move(*p));
        }
        std::sort(out.begin(), out.end(), [](const MeasuredPreset& a, const MeasuredPreset& b) {
            return std::tie(a.source, a.shading) < std::tie(b.source, b.shading);
        });
        return out;
    }();
    return presets;
}

} // namespace phong
