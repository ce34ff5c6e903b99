#pragma once
// The file browser's state and rules, without drawing (file_browser_dialog.cpp draws it): the
// folder it shows, the type filter, the path field, recent files and folders. The folder is read
// when the browser arrives in it, never per frame.
#include "folder_listing.h"
#include "recent_files.h"

#include <optional>
#include <span>
#include <string>

namespace phong {

enum class BrowseFor { Open, SaveScene, SaveSession, ExportScene, FitReference, FitMask, TextureMap, Environment };

// One table of what each use of the browser asks for.
struct BrowsePurpose {
    BrowseFor id;
    const char* title;  // the dialog's title
    const char* prompt; // the line under it
    const char* action; // the accept button
    std::span<const FileType> types;
    bool mustExist; // open: the file must be there; save: a new name is fine
};
const BrowsePurpose& browsePurpose(BrowseFor id);

// How the browser lists a recent folder: its parent's name and its own ("Avocado/glTF/"), "/" for the root.
std::string recentFolderLabel(const std::filesystem::path& folder);

struct FileBrowser {
    BrowsePurpose purpose = browsePurpose(BrowseFor::Open);
    bool openRequested = false; // the dialog opens on the next frame
    std::filesystem::path folder;
    FolderListing listing;
    int typeIndex = 0;
    std::string text;        // the path field: a name in the folder, or a whole path
    std::string problem;     // why the last submit did not choose anything
    std::string replaceNote; // save: the typed file exists and would be replaced
    RecentFiles recent;
    std::filesystem::path recentFile; // where `recent` is kept

    // Starts browsing for `purpose`, in the folder of `current` when it has one (else the newest
    // recent folder, else the working folder), with `current`'s name in the field.
    void open(BrowseFor purpose, const std::filesystem::path& current, const std::filesystem::path& recentFile);
    // Shows `folder`; when it cannot be read, stays where it was and says why.
    void enter(const std::filesystem::path& folder);
    void up() { enter(folder.parent_path()); }
    // Makes the folder `name` in the one shown and goes into it; false (and `problem` says why)
    // for an empty name, one with a slash, one already there or a folder that cannot be made.
    bool makeFolder(const std::string& name);
    void setType(int index);
    // The path field changed: re-checks whether a save would replace a file.
    void textChanged();
    // Enter or the action button: a folder in the field is entered; a file that fits the purpose
    // is chosen and returned; otherwise `problem` says why not.
    std::optional<std::filesystem::path> submit();
    // A double click on a listed entry: a folder is entered, a file chosen.
    std::optional<std::filesystem::path> choose(const FolderEntry& entry);
    // Puts a chosen file first among the recent ones and saves the list (InputError if it cannot).
    void remember(const std::filesystem::path& chosen);
};

} // namespace phong
