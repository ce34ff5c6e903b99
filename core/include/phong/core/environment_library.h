#pragma once
// Environments read and prefiltered once for every renderer that draws them (the viewport's and
// the thumbnails' both show the studio on the first start: one prefilter, not two). Keeps the
// few most recently asked for; a file is read again when it changed on disk.
#include "phong/core/diagnostics.h"
#include "phong/core/environment_lighting.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace phong {

class EnvironmentLibrary {
public:
    // The chain of `environment.file` (a built-in's name or an image file): InputError naming the
    // file when it cannot be read; its warnings, the first time it is read, into `diagnostics`.
    std::shared_ptr<const EnvironmentLighting> lighting(const Environment& environment, Diagnostics* diagnostics = nullptr);

private:
    static constexpr std::size_t kKept = 3; // a 1k HDR's chain is about 20 MB
    struct Entry {
        std::string file;
        bool sun; // with its sun taken out
        std::filesystem::file_time_type written; // the file's, when read (none for a built-in)
        std::shared_ptr<const EnvironmentLighting> lighting;
    };
    std::vector<Entry> entries_; // the most recently used last
};

} // namespace phong
