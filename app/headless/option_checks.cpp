#include "option_checks.h"

#include <algorithm>
#include <array>

namespace phong {
namespace {

struct ModeOptions {
    RunMode mode;
    std::string_view name;
    std::vector<std::string_view> options;
};

// What each mode reads, besides what all of them do (--quiet, --shader-dir; --size, --msaa and
// --markers for the headless ones, checked separately below).
const std::array<ModeOptions, 10>& modeTable() {
    static const std::array<ModeOptions, 10> table{{
        {RunMode::Window, "the window", {"file", "--window-size", "--screenshot", "--frame-log", "--quit-after-frames", "--fresh"}},
        {RunMode::Replay, "--replay", {"--replay", "--out", "--expect", "--tolerance", "--max-fraction", "--inspect", "--size", "--msaa", "--markers"}},
        {RunMode::Render, "--render", {"--render", "--out", "--model", "--primitive", "--preset", "--camera", "--compare", "--split", "--scene", "--size", "--msaa", "--markers", "--lights-rig", "--measured", "--tone-map", "--exposure", "--output", "--environment", "--converge"}},
        {RunMode::Bench, "--bench", {"--bench", "--model", "--lights", "--frames", "--viewport", "--converge", "--forward", "--shadows", "--size", "--msaa", "--tone-map", "--exposure", "--output", "--environment"}},
        {RunMode::Lobe, "--lobe", {"--lobe", "--out", "--preset", "--shading", "--incidence", "--normalize-energy"}},
        {RunMode::Fit, "--fit", {"--fit", "--out", "--ref", "--mask", "--model", "--primitive", "--scene", "--preset", "--camera", "--material", "--size", "--msaa", "--lights-rig", "--tone-map", "--exposure", "--output", "--environment"}},
        {RunMode::FitMeasured, "--fit-measured", {"--fit-measured", "--shading", "--ngan", "--out"}},
        {RunMode::ListMeasured, "--list-measured", {"--list-measured"}},
        {RunMode::ExportMaterial, "--export-material", {"--export-material", "--export-glsl", "--out", "--preset", "--scene", "--material"}},
        {RunMode::ExportScene, "--export", {"--export", "--model", "--primitive", "--preset", "--camera", "--scene", "--size", "--lights-rig"}},
    }};
    return table;
}

const ModeOptions& row(RunMode mode) {
    for (const ModeOptions& m : modeTable())
        if (m.mode == mode) return m;
    return modeTable().front();
}

} // namespace

std::string_view modeOption(RunMode mode) { return row(mode).name; }

bool modeReadsOption(RunMode mode, std::string_view option) {
    static constexpr std::string_view kEveryMode[] = {"--headless", "--quiet", "--shader-dir", "--help", "--version"};
    if (std::find(std::begin(kEveryMode), std::end(kEveryMode), option) != std::end(kEveryMode)) return true;
    const std::vector<std::string_view>& options = row(mode).options;
    return std::find(options.begin(), options.end(), option) != options.end();
}

std::filesystem::path presetOptionFile(const std::string& option) {
    std::error_code ec;
    const auto equals = option.find('=');
    if (equals == std::string::npos || equals == 0 || std::filesystem::exists(option, ec)) return option;
    return option.substr(equals + 1);
}

} // namespace phong
