#include "folder_listing.h"

#include <algorithm>
#include <cctype>

namespace phong {

bool fileHasType(const std::filesystem::path& file, const FileType& type) {
    if (type.extensions.empty()) return true;
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return std::find(type.extensions.begin(), type.extensions.end(), extension) != type.extensions.end();
}

FolderListing listFolder(const std::filesystem::path& folder, const FileType& type, std::size_t limit) {
    FolderListing listing{folder, {}, 0, {}};
    std::error_code ec;
    std::filesystem::directory_iterator it(folder, std::filesystem::directory_options::skip_permission_denied, ec);
    if (ec) {
        listing.error = "cannot read " + folder.string() + ": " + ec.message();
        return listing;
    }
    for (const std::filesystem::directory_iterator end; it != end; it.increment(ec)) {
        if (ec) {
            listing.error = "cannot read all of " + folder.string() + ": " + ec.message();
            break;
        }
        const std::string name = it->path().filename().string();
        if (name.empty() || name.front() == '.') continue;
        std::error_code statError;
        const std::filesystem::file_status status = it->status(statError); // follows links
        const bool isFolder = !statError && std::filesystem::is_directory(status);
        const bool isFile = !statError && std::filesystem::is_regular_file(status);
        if (!isFolder && !(isFile && fileHasType(it->path(), type))) continue;
        if (listing.entries.size() >= limit) {
            ++listing.hidden;
            continue;
        }
        listing.entries.push_back({name, isFolder ? name + "/" : name, isFolder});
    }
    std::sort(listing.entries.begin(), listing.entries.end(), [](const FolderEntry& a, const FolderEntry& b) {
        return a.isFolder != b.isFolder ? a.isFolder : a.name < b.name;
    });
    return listing;
}

} // namespace phong
