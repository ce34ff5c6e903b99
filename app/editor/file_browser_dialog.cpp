// The file browser, drawn as a modal over the workspace: recent files and folders and two
// places at the left, the folder's listing (folders first, files of the chosen type) at the
// right, the path field and the type menu under them. Typing a path still works: Enter enters a
// folder or takes a file; a double click does the same for a listed entry; Escape cancels.
#include "edit_widgets.h"
#include "file_actions.h"
#include "panels.h"
#include "scene_file.h"

#include "phong/core/environment.h"
#include "phong/core/input_file.h"

#include <cstdio>
#include <cstdlib>

namespace phong {
namespace {

constexpr const char* kPopupId = "###filebrowser";

// What the chosen file is for: one place per purpose.
void accept(EditorContext& c, const std::filesystem::path& chosen) {
    try {
        c.fileBrowser.remember(chosen);
    } catch (const InputError& e) {
        c.post(Message::Level::Warning, std::string(e.what()) + " (the recent files are not kept)");
    }
    switch (c.fileBrowser.purpose.id) {
    case BrowseFor::Open:
        c.openPath = chosen.string();
        openFile(c, chosen);
        break;
    case BrowseFor::SaveScene: saveSceneAs(c, chosen); break;
    case BrowseFor::SaveSession:
        c.sessionPath = chosen.string();
        saveRecording(c, chosen);
        break;
    case BrowseFor::ExportScene:
        c.exportPath = chosen.string();
        exportScene(c, chosen);
        break;
    case BrowseFor::FitReference: c.fit.referencePath = chosen.string(); break;
    case BrowseFor::FitMask: c.fit.maskPath = chosen.string(); break;
    case BrowseFor::TextureMap: assignTextureMap(c, chosen, c.browsingMapSlot); break;
    case BrowseFor::Environment: setEnvironmentFile(c, std::filesystem::absolute(chosen).lexically_normal().string()); break;
    }
}

// The left column. Returns a file chosen by a double click.
std::optional<std::filesystem::path> drawPlaces(EditorContext& c) {
    FileBrowser& b = c.fileBrowser;
    std::optional<std::filesystem::path> chosen;
    ImGui::TextDisabled("Recent files");
    if (b.recent.files.empty()) ImGui::TextDisabled("  none yet");
    for (const std::filesystem::path& file : b.recent.files) {
        ImGui::PushID(file.c_str());
        const std::string name = file.filename().string(); // a dialog-only frame: a short string is fine
        if (ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_DontClosePopups)) {
            b.text = file.string();
            b.textChanged();
            if (ImGui::IsMouseDoubleClicked(0)) chosen = b.submit();
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", file.c_str());
        if (c.widgetRects) c.note("browser.recent." + name);
        ImGui::PopID();
    }
    ImGui::Spacing();
    ImGui::TextDisabled("Recent folders");
    std::optional<std::filesystem::path> enter;
    for (const std::filesystem::path& folder : b.recent.folders) {
        ImGui::PushID(folder.c_str());
        // With its parent: five folders all called glTF/ read as five different places.
        const std::string name = recentFolderLabel(folder);
        if (ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_DontClosePopups)) enter = folder;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", folder.c_str());
        ImGui::PopID();
    }
    ImGui::Spacing();
    ImGui::TextDisabled("Places");
    if (const char* home = std::getenv("HOME"); home && *home)
        if (ImGui::Selectable("Home", false, ImGuiSelectableFlags_DontClosePopups)) enter = home;
    std::error_code ec;
    if (ImGui::Selectable("Working folder", false, ImGuiSelectableFlags_DontClosePopups))
        enter = std::filesystem::current_path(ec);
    if (enter) b.enter(*enter); // after the loops over what it changes
    return chosen;
}

// The folder's entries. Returns a file chosen by a double click.
std::optional<std::filesystem::path> drawListing(EditorContext& c) {
    FileBrowser& b = c.fileBrowser;
    const FolderEntry* doubleClicked = nullptr;
    drawFilter(c, c.filters.files, "filter this folder", "browser.filter");
    for (const FolderEntry& entry : b.listing.entries) {
        if (!c.filters.files.PassFilter(entry.name.c_str())) continue;
        // A folder is selected as "name/" in the field: Open (or Enter) then goes into it.
        const bool selected = entry.isFolder ? b.text.size() == entry.name.size() + 1 && b.text.starts_with(entry.name) &&
                                                   b.text.back() == '/'
                                             : b.text == entry.name;
        if (ImGui::Selectable(entry.label.c_str(), selected,
                              ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_DontClosePopups)) {
            if (ImGui::IsMouseDoubleClicked(0)) {
                doubleClicked = &entry;
            } else {
                b.text = entry.isFolder ? entry.name + "/" : entry.name;
                b.textChanged();
            }
        }
        tooltipWhenCut(entry.label.c_str());
        if (c.widgetRects) c.note("browser.entry." + entry.name);
    }
    if (b.listing.entries.empty()) ImGui::TextDisabled("No folders or files of this type here.");
    if (b.listing.hidden > 0) ImGui::TextDisabled("%zu more not listed: type the name below.", b.listing.hidden);
    if (!doubleClicked) return std::nullopt;
    const FolderEntry entry = *doubleClicked; // choose() may list the folder again
    return b.choose(entry);
}

} // namespace

void openFileBrowser(EditorContext& c, BrowseFor purpose, const std::filesystem::path& current) {
    c.filters.files.Clear(); // a filter typed for another folder would hide this one's files
    c.fileBrowser.open(purpose, current, c.paths.recentFiles());
}

namespace {

// The row above the lists: up, New folder, the folder shown.
void drawToolbar(EditorContext& c) {
    FileBrowser& b = c.fileBrowser;
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) b.up();
    c.note("browser.up");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The folder above");
    ImGui::SameLine();
    if (ImGui::SmallButton("New folder")) {
        c.newFolderName = "New folder";
        ImGui::OpenPopup("new folder");
    }
    c.note("browser.new_folder");
    if (ImGui::BeginPopup("new folder")) {
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        const bool made = ImGui::InputText("##folder name", &c.newFolderName, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        c.note("browser.new_folder.name");
        ImGui::SameLine();
        if ((ImGui::Button("Make") || made) && b.makeFolder(c.newFolderName)) ImGui::CloseCurrentPopup();
        c.note("browser.new_folder.make");
        ImGui::EndPopup();
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(b.folder.c_str());
}

// The folder's listing, and beside it the picked image: a PNG (a fit's reference or mask), or a
// panorama when choosing an environment (an .hdr tone-mapped as a new scene shows light).
// Returns the entry double-clicked, if any.
std::optional<std::filesystem::path> drawListingAndPreview(EditorContext& c, float footer) {
    FileBrowser& b = c.fileBrowser;
    const float scale = uiScale();
    std::optional<std::filesystem::path> chosen;
    int previewWidth = 0, previewHeight = 0;
    ImTextureID preview = nullptr;
    const bool panorama = b.purpose.id == BrowseFor::Environment && isEnvironmentImageFile(b.text);
    if (lowerExtension(b.text) == ".png" || panorama) {
        std::error_code ec;
        const std::filesystem::path picked = b.folder / b.text;
        if (std::filesystem::is_regular_file(picked, ec))
            preview = panorama ? c.services->panoramaPreview(picked, previewWidth, previewHeight)
                               : c.services->imagePreview(picked, previewWidth, previewHeight);
    }
    const float previewSide = preview ? std::min(220.0f * scale, ImGui::GetContentRegionAvail().x * 0.4f) : 0.0f;
    ImGui::BeginChild("listing", ImVec2(preview ? -previewSide - ImGui::GetStyle().ItemSpacing.x : 0.0f, -footer), true);
    if (auto picked = drawListing(c)) chosen = picked;
    ImGui::EndChild();
    if (preview) {
        ImGui::SameLine();
        ImGui::BeginGroup();
        const float k = previewSide / static_cast<float>(std::max(previewWidth, previewHeight));
        ImGui::Image(preview, ImVec2(static_cast<float>(previewWidth) * k, static_cast<float>(previewHeight) * k));
        c.note("browser.preview");
        ImGui::TextDisabled("%d x %d", previewWidth, previewHeight);
        ImGui::EndGroup();
    }
    return chosen;
}

// The path typed (true when Enter was pressed in it), the file type, the problem or note, and an
// OBJ export's choice of copying its maps.
bool drawPathTypeAndNotes(EditorContext& c) {
    FileBrowser& b = c.fileBrowser;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    const bool entered = ImGui::InputText("##path", &b.text, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (ImGui::IsItemEdited()) b.textChanged();
    c.note("browser.path");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    const FileType& type = b.purpose.types[static_cast<std::size_t>(b.typeIndex)];
    if (ImGui::BeginCombo("##type", type.label.data())) {
        for (int i = 0; i < static_cast<int>(b.purpose.types.size()); ++i) {
            ImGui::PushID(i);
            if (ImGui::Selectable(b.purpose.types[static_cast<std::size_t>(i)].label.data(), i == b.typeIndex)) b.setType(i);
            if (c.widgetRects) c.note("browser.type." + std::to_string(i));
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    c.note("browser.type");

    if (!b.problem.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", b.problem.c_str());
    } else if (!b.replaceNote.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s", b.replaceNote.c_str());
    } else {
        ImGui::TextDisabled("Enter opens a typed folder or file; double-click an entry; Escape cancels.");
    }
    // An OBJ export's maps: copied beside the MTL (the folder is whole) or named where they are.
    const bool objExport = b.purpose.id == BrowseFor::ExportScene && lowerExtension(b.text) == ".obj";
    if (objExport) {
        bool copy = c.exportMaps == MapFiles::CopyBeside;
        if (ImGui::Checkbox("copy the maps' images beside the MTL", &copy)) c.exportMaps = copy ? MapFiles::CopyBeside : MapFiles::Reference;
        c.note("browser.copy_maps");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("On: each image is copied next to the MTL, so the folder moves as a whole.\n"
                              "Off: the MTL names each image where it is now, relative to its folder.");
        ImGui::SameLine();
    }
    return entered;
}
} // namespace

void drawFileBrowser(EditorContext& c) {
    FileBrowser& b = c.fileBrowser;
    char title[96];
    std::snprintf(title, sizeof title, "%s%s", b.purpose.title, kPopupId);
    if (b.openRequested) {
        ImGui::OpenPopup(title);
        b.openRequested = false;
    }
    const ImGuiIO& io = ImGui::GetIO();
    const float scale = uiScale();
    ImGui::SetNextWindowSize(ImVec2(std::min(io.DisplaySize.x * 0.92f, 780.0f * scale), std::min(io.DisplaySize.y * 0.88f, 540.0f * scale)),
                             ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
    ImGui::TextDisabled("%s", b.purpose.prompt);
    drawToolbar(c);

    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetTextLineHeightWithSpacing();
    std::optional<std::filesystem::path> chosen;
    ImGui::BeginChild("places", ImVec2(std::min(200.0f * scale, ImGui::GetContentRegionAvail().x * 0.35f), -footer), true);
    chosen = drawPlaces(c);
    ImGui::EndChild();
    ImGui::SameLine();
    if (auto picked = drawListingAndPreview(c, footer)) chosen = picked;

    const bool entered = drawPathTypeAndNotes(c);
    if (ImGui::Button(b.purpose.action) || entered) {
        if (auto submitted = b.submit()) chosen = submitted;
    }
    c.note("browser.ok");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
    c.note("browser.cancel");
    if (cancel || chosen) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    if (chosen) accept(c, *chosen);
}

} // namespace phong
