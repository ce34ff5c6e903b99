#pragma once
// Where tests find their data, and a temporary folder that cleans up after itself.
#include <filesystem>
#include <random>
#include <string>

namespace phong::test {

inline std::filesystem::path fixtures() { return PHONG_TEST_FIXTURES_DIR; }
// ../shared/models beside the repository; absent on a user's machine, where tests over it skip.
inline std::filesystem::path sharedModels() { return PHONG_SHARED_MODELS_DIR; }
inline bool haveSharedModels() { return std::filesystem::is_directory(sharedModels()); }
// ../shared/measured: Ngan et al.'s published fits, whose licence text is not here to ship with them.
inline std::filesystem::path sharedMeasured() { return PHONG_SHARED_MEASURED_DIR; }
// The data the project ships (data/: the measured materials).
inline std::filesystem::path projectData() { return PHONG_DATA_DIR; }

class TempDir {
public:
    TempDir() {
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() / ("phong-test-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

void writeText(const std::filesystem::path& path, const std::string& text);
std::string readText(const std::filesystem::path& path);

} // namespace phong::test
