#include "app_paths.h"

#include <cstdlib>

namespace phong {
namespace {

std::filesystem::path xdg(const char* variable, const char* fallbackUnderHome) {
    if (const char* v = std::getenv(variable); v && *v) return std::filesystem::path(v) / "phong-editor";
    const char* home = std::getenv("HOME");
    const std::filesystem::path base = home && *home ? std::filesystem::path(home) : std::filesystem::temp_directory_path();
    return base / fallbackUnderHome / "phong-editor";
}

} // namespace

AppPaths AppPaths::fromEnvironment() {
    return AppPaths{xdg("XDG_CONFIG_HOME", ".config"), xdg("XDG_DATA_HOME", ".local/share"),
                    xdg("XDG_STATE_HOME", ".local/state")};
}

} // namespace phong
