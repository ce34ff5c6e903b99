#pragma once
// What the file browser shows of a folder: its sub-folders and the files of the chosen types,
// read once when the browser arrives in the folder (never per frame). GL-free and ImGui-free.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// One entry of the browser's type menu: a label and the extensions it shows (lower case, with
// the dot; none: every file).
struct FileType {
    std::string_view label;
    std::span<const std::string_view> extensions;
};

bool fileHasType(const std::filesystem::path& file, const FileType& type); // case-insensitive

struct FolderEntry {
    std::string name;  // the file name, not UTF-8-checked: shown as the file system has it
    std::string label; // what the list shows: the name, with "/" after a folder
    bool isFolder = false;
};

struct FolderListing {
    std::filesystem::path folder;
    std::vector<FolderEntry> entries; // folders first, then files, each sorted by name
    std::size_t hidden = 0;           // entries past the limit, not listed
    std::string error;                // "cannot read FOLDER: ..." when it could not be listed
};

// Lists `folder`: sub-folders (links to folders too) and the regular files of `type`. FIFOs,
// devices and sockets are never listed (opening one would block or make no sense), nor are names
// starting with '.'. At most `limit` entries.
FolderListing listFolder(const std::filesystem::path& folder, const FileType& type, std::size_t limit = 5000);

} // namespace phong
