#include "file_browser.h"

#include "phong/core/environment.h"
#include "phong/core/input_file.h"
#include "phong/core/texture_image.h"

#include <algorithm>
#include <array>

namespace phong {
namespace {

constexpr std::string_view kEditorFiles[] = {".obj", ".gltf", ".glb", ".mtl", ".json"};
constexpr std::string_view kObj[] = {".obj"};
constexpr std::string_view kGltf[] = {".gltf", ".glb"};
constexpr std::string_view kGltfText[] = {".gltf"};
constexpr std::string_view kGlb[] = {".glb"};
constexpr std::string_view kMtl[] = {".mtl"};
constexpr std::string_view kJson[] = {".json"};
constexpr std::string_view kPng[] = {".png"};

constexpr FileType kOpenTypes[] = {
    {"Models, materials, presets and sessions", kEditorFiles},
    {"OBJ models (.obj)", kObj},
    {"glTF 2.0 models (.gltf, .glb)", kGltf},
    {"MTL material libraries (.mtl)", kMtl},
    {"Scenes, presets and sessions (.json)", kJson},
    {"All files", {}},
};
constexpr FileType kSceneTypes[] = {
    {"Scenes (.json)", kJson},
    {"All files", {}},
};
constexpr FileType kSessionTypes[] = {
    {"Sessions (.json)", kJson},
    {"All files", {}},
};

// What File > Export writes (gltf.h, obj_export.h), by the chosen type's extension.
constexpr FileType kExportTypes[] = {
    {"glTF 2.0 binary (.glb)", kGlb},
    {"glTF 2.0 with a .bin beside it (.gltf)", kGltfText},
    {"OBJ with an MTL beside it (.obj)", kObj},
};

constexpr FileType kImageTypes[] = {
    {"PNG images (.png)", kPng},
    {"All files", {}},
};
constexpr FileType kTextureTypes[] = {
    {"Images (.png, .jpg, .jpeg, .tga, .bmp, .gif)", kTextureImageExtensions},
    {"All files", {}},
};

constexpr FileType kEnvironmentTypes[] = {
    {"Panoramas (.hdr, .png, .jpg, .jpeg)", kEnvironmentImageExtensions},
    {"All files", {}},
};

constexpr std::array<BrowsePurpose, 8> kPurposes{{
    {BrowseFor::Open, "Open file", "A scene, a model (.obj, .gltf, .glb), an .mtl, a material preset or a session (.json)", "Open",
     kOpenTypes, true},
    {BrowseFor::SaveScene, "Save scene as",
     "The scene as it is now: the model, its materials and maps, the lights, the camera and the view (a phong-session without events)",
     "Save", kSceneTypes, false},
    {BrowseFor::SaveSession, "Save session as", "The recording, as a phong-session file", "Save", kSessionTypes, false},
    {BrowseFor::ExportScene, "Export scene", "The model with its parts and materials, its maps, the lights and the camera, for other programs",
     "Export", kExportTypes, false},
    {BrowseFor::FitReference, "Reference image", "The look to fit: an image of this model under these lights and camera",
     "Choose", kImageTypes, true},
    {BrowseFor::FitMask, "Fit mask", "Optional: the reference's size; only pixels brighter than mid-grey are fitted", "Choose",
     kImageTypes, true},
    {BrowseFor::TextureMap, "Texture map", "An image for the selected material's map (its value multiplies the term)", "Choose",
     kTextureTypes, true},
    {BrowseFor::Environment, "Environment", "An equirectangular panorama to light the scene: a Radiance .hdr, or a PNG or JPEG (sRGB)",
     "Choose", kEnvironmentTypes, true},
}};

} // namespace

std::string recentFolderLabel(const std::filesystem::path& folder) {
    if (folder.filename().empty()) return folder.string();
    const std::filesystem::path parent = folder.parent_path();
    const std::string above = parent.filename().empty() ? parent.string() : parent.filename().string() + "/";
    return above + folder.filename().string() + "/";
}

const BrowsePurpose& browsePurpose(BrowseFor id) {
    for (const BrowsePurpose& p : kPurposes)
        if (p.id == id) return p;
    return kPurposes[0];
}

void FileBrowser::open(BrowseFor id, const std::filesystem::path& current, const std::filesystem::path& recentPath) {
    purpose = browsePurpose(id);
    typeIndex = 0;
    problem.clear();
    replaceNote.clear();
    recentFile = recentPath;
    std::string recentProblem;
    try {
        recent = loadRecentFiles(recentFile);
    } catch (const InputError& e) {
        recent = {};
        recentProblem = std::string(e.what()) + " (the recent files start over)";
    }
    std::error_code ec;
    std::filesystem::path start = std::filesystem::current_path(ec);
    const std::filesystem::path currentFolder = current.empty() ? current : std::filesystem::absolute(current, ec).parent_path();
    if (!currentFolder.empty() && std::filesystem::is_directory(currentFolder, ec)) {
        start = currentFolder;
    } else if (!recent.folders.empty() && std::filesystem::is_directory(recent.folders.front(), ec)) {
        start = recent.folders.front();
    }
    text = current.filename().string();
    enter(start);
    textChanged();
    if (problem.empty()) problem = recentProblem;
    openRequested = true;
}

void FileBrowser::enter(const std::filesystem::path& to) {
    std::error_code ec;
    std::filesystem::path target = std::filesystem::absolute(to, ec).lexically_normal();
    // "/a/b/" is "/a/b": shown without the slash, and its parent is "/a".
    if (!target.has_filename() && target.has_relative_path()) target = target.parent_path();
    FolderListing next = listFolder(target, purpose.types[static_cast<std::size_t>(typeIndex)]);
    if (!next.error.empty() && next.entries.empty() && !folder.empty()) {
        problem = next.error; // stay where we were
        return;
    }
    problem = next.error;
    folder = target;
    listing = std::move(next);
}

bool FileBrowser::makeFolder(const std::string& name) {
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
        problem = "\"" + name + "\" is not a folder name (no slash; not . or ..)";
        return false;
    }
    const std::filesystem::path made = folder / name;
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(made, ec))) {
        problem = made.string() + " is there already";
        return false;
    }
    if (!std::filesystem::create_directory(made, ec)) {
        problem = made.string() + ": cannot make the folder: " + (ec ? ec.message() : std::string("unknown error"));
        return false;
    }
    enter(made);
    return true;
}

void FileBrowser::setType(int index) {
    if (index < 0 || index >= static_cast<int>(purpose.types.size())) return;
    typeIndex = index;
    // Saving, the name follows the type chosen, as other editors' save dialogs do: "scene.glb"
    // becomes "scene.obj" when OBJ is chosen (the file is written by its name's extension, so a
    // name left as it was would have made the choice do nothing). A name with an extension none
    // of the types has keeps it.
    const FileType& type = purpose.types[static_cast<std::size_t>(index)];
    if (!purpose.mustExist && !type.extensions.empty()) {
        std::filesystem::path name(text);
        const std::string extension = name.extension().string();
        const auto isTypes = [&](const FileType& t) {
            return std::find(t.extensions.begin(), t.extensions.end(), extension) != t.extensions.end();
        };
        if (!extension.empty() && std::any_of(purpose.types.begin(), purpose.types.end(), isTypes) && !isTypes(type)) {
            name.replace_extension(std::string(type.extensions.front()));
            text = name.string();
        }
    }
    enter(folder);
    textChanged();
}

void FileBrowser::textChanged() {
    replaceNote.clear();
    if (purpose.mustExist || text.empty()) return;
    std::error_code ec;
    const std::filesystem::path p = folder / text; // an absolute text replaces the folder
    if (std::filesystem::is_regular_file(p, ec)) replaceNote = p.filename().string() + " exists: " + purpose.action + " replaces it.";
}

std::optional<std::filesystem::path> FileBrowser::submit() {
    problem.clear();
    if (text.empty()) {
        problem = "Type a file name, or pick one in the list.";
        return std::nullopt;
    }
    std::error_code ec;
    std::filesystem::path p = (folder / text).lexically_normal();
    if (std::filesystem::is_directory(p, ec)) {
        enter(p);
        if (problem.empty()) text.clear(); // arrived: the field is for a name in it
        return std::nullopt;
    }
    const std::string kind = notRegularFileKind(p);
    if (!kind.empty()) {
        problem = p.string() + " is " + kind + ", not a file that can be " + (purpose.mustExist ? "opened" : "written");
        return std::nullopt;
    }
    if (purpose.mustExist) {
        if (!std::filesystem::exists(p, ec)) {
            problem = p.string() + ": no such file";
            return std::nullopt;
        }
        return p;
    }
    if (!std::filesystem::is_directory(p.parent_path(), ec)) {
        problem = p.parent_path().string() + ": no such folder";
        return std::nullopt;
    }
    // A bare name gets the type's extension, as other editors' save dialogs do.
    const FileType& type = purpose.types[static_cast<std::size_t>(typeIndex)];
    if (p.extension().empty() && !type.extensions.empty()) p += std::string(type.extensions.front());
    return p;
}

std::optional<std::filesystem::path> FileBrowser::choose(const FolderEntry& entry) {
    if (entry.isFolder) {
        enter(folder / entry.name);
        return std::nullopt;
    }
    text = entry.name;
    return submit();
}

void FileBrowser::remember(const std::filesystem::path& chosen) {
    recent.add(chosen);
    saveRecentFiles(recentFile, recent);
}

} // namespace phong
