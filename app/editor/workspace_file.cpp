#include "workspace_file.h"

#include "workspace.h"

#include "phong/core/atomic_file.h"
#include "phong/core/json_place.h"

#include <algorithm>

namespace phong {

std::optional<SavedWorkspace> loadWorkspace(const std::filesystem::path& path, Diagnostics* diagnostics) {
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return std::nullopt;
    const Json root = readJsonFile(path);
    const JsonContext context{path.string(), path.parent_path(), diagnostics};
    const Place place(context, "");
    checkFormatHeader(root, "phong-workspace", kWorkspaceVersion, place);
    warnUnknownKeys(root, {"format", "version", "window", "left_share", "right_share", "bottom_share", "left_width", "right_width",
                           "bottom_height", "bottom_open", "ui_scale", "panels"},
                    place);
    SavedWorkspace w;
    const auto number = [&](const char* key, float lo, float hi, float& target) {
        if (const Json* v = member(root, key)) target = readClamped(*v, place / key, lo, hi);
    };
    if (const Json* v = member(root, "bottom_open")) w.state.bottomOpen = readBool(*v, place / "bottom_open");
    if (const Json* panels = member(root, "panels")) {
        requireObject(*panels, place / "panels");
        for (const PanelInfo& p : panelTable())
            if (const Json* shown = member(*panels, p.name))
                w.state.shown[static_cast<std::size_t>(p.id)] = readBool(*shown, place / "panels" / p.name);
    }
    if (const Json* window = member(root, "window")) {
        const Place at = place / "window";
        requireObject(*window, at);
        warnUnknownKeys(*window, {"x", "y", "width", "height"}, at);
        const auto integer = [&](const char* key, int lo, int hi, int& target) {
            if (const Json* v = member(*window, key)) target = std::clamp(readInt(*v, at / key), lo, hi);
        };
        integer("width", 200, 16384, w.window.width);
        integer("height", 150, 16384, w.window.height);
        if (member(*window, "x") && member(*window, "y")) {
            integer("x", -16384, 16384, w.window.x);
            integer("y", -16384, 16384, w.window.y);
            w.window.placed = true;
        }
    }
    number("ui_scale", 0.5f, 4.0f, w.state.uiScale);
    number("left_share", 0.05f, 0.5f, w.state.leftShare);
    number("right_share", 0.05f, 0.5f, w.state.rightShare);
    number("bottom_share", 0.05f, 0.6f, w.state.bottomShare);
    // Version 1 kept UI pixels at scale 1: the same share of the window they were saved with.
    const auto pixels = [&](const char* key, float of, float lo, float hi, float& share) {
        float px = 0.0f;
        number(key, 0.0f, 4000.0f, px);
        if (member(root, key)) share = std::clamp(px / std::max(of, 1.0f), lo, hi);
    };
    pixels("left_width", static_cast<float>(w.window.width), 0.05f, 0.5f, w.state.leftShare);
    pixels("right_width", static_cast<float>(w.window.width), 0.05f, 0.5f, w.state.rightShare);
    pixels("bottom_height", static_cast<float>(w.window.height), 0.05f, 0.6f, w.state.bottomShare);
    return w;
}

void saveWorkspace(const std::filesystem::path& path, const SavedWorkspace& w) {
    Json panels = Json::object();
    for (const PanelInfo& p : panelTable()) panels[p.name] = w.state.shown[static_cast<std::size_t>(p.id)];
    Json window{{"width", w.window.width}, {"height", w.window.height}};
    if (w.window.placed) {
        window["x"] = w.window.x;
        window["y"] = w.window.y;
    }
    const Json root{{"format", "phong-workspace"}, {"version", kWorkspaceVersion}, {"window", window},
                    {"left_share", w.state.leftShare}, {"right_share", w.state.rightShare},
                    {"bottom_share", w.state.bottomShare}, {"bottom_open", w.state.bottomOpen},
                    {"ui_scale", w.state.uiScale}, {"panels", panels}};
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    writeFileAtomically(path, jsonFileText(root, path.string()));
}

} // namespace phong
