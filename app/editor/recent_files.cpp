#include "recent_files.h"

#include "phong/core/atomic_file.h"
#include "phong/core/json_place.h"

#include <algorithm>

namespace phong {
namespace {

void putFirst(std::vector<std::filesystem::path>& list, const std::filesystem::path& path) {
    list.erase(std::remove(list.begin(), list.end(), path), list.end());
    list.insert(list.begin(), path);
    if (list.size() > RecentFiles::kLimit) list.resize(RecentFiles::kLimit);
}

std::vector<std::filesystem::path> readPaths(const Json& root, const char* key, const Place& place) {
    std::vector<std::filesystem::path> paths;
    const Json* list = member(root, key);
    if (!list) return paths;
    requireArray(*list, place / key);
    for (std::size_t i = 0; i < list->size() && paths.size() < RecentFiles::kLimit; ++i) {
        // A path as text or {"hex": ...} (a file name that is not UTF-8). An empty or relative
        // one names nothing the browser can show: skipped, with a word.
        std::filesystem::path p = readText((*list)[i], (place / key)[i]);
        if (p.empty() || !p.is_absolute()) {
            ((place / key)[i]).warn(p.empty() ? "an empty path; skipped" : "not an absolute path; skipped");
            continue;
        }
        if (std::find(paths.begin(), paths.end(), p) == paths.end()) paths.push_back(std::move(p));
    }
    return paths;
}

Json writePaths(const std::vector<std::filesystem::path>& paths) {
    Json list = Json::array();
    for (const std::filesystem::path& p : paths) list.push_back(toJsonText(p.string())); // hex where not UTF-8
    return list;
}

} // namespace

void RecentFiles::add(const std::filesystem::path& file) {
    const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
    putFirst(files, absolute);
    putFirst(folders, absolute.parent_path());
}

RecentFiles loadRecentFiles(const std::filesystem::path& path, Diagnostics* diagnostics) {
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return {};
    const Json root = readJsonFile(path);
    const JsonContext context{path.string(), path.parent_path(), diagnostics};
    const Place place(context, "");
    checkFormatHeader(root, "phong-recent", kRecentVersion, place);
    warnUnknownKeys(root, {"format", "version", "files", "folders"}, place);
    return RecentFiles{readPaths(root, "files", place), readPaths(root, "folders", place)};
}

void saveRecentFiles(const std::filesystem::path& path, const RecentFiles& recent) {
    const Json root{{"format", "phong-recent"},
                    {"version", kRecentVersion},
                    {"files", writePaths(recent.files)},
                    {"folders", writePaths(recent.folders)}};
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    writeFileAtomically(path, jsonFileText(root, path.string()));
}

} // namespace phong
