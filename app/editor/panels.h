#pragma once
// The editor's panels, one function each drawing its contents over an EditorContext; the
// workspace (workspace.h) places them in its columns.
#include "editor_context.h"

#include <imgui_stdlib.h> // InputText over std::string

namespace phong {

void drawMaterialPanel(EditorContext& c);
// The Material panel's texture maps of material `id`: each map's thumbnail, file, options,
// Replace and Remove, and the toggle that shows the materials without their maps.
void drawTextureMaps(EditorContext& c, const std::string& id, const Material& m);
// The Material panel's Measured BRDF section (measured_section.cpp).
void drawMeasuredSection(EditorContext& c, const std::string& id, const Material& m);
void drawPartsPanel(EditorContext& c);
void drawLightingPanel(EditorContext& c);
// The next built-in light rig (after the one last applied) as one undo step, said in the message bar.
void applyNextLightRig(EditorContext& c);
void drawViewPanel(EditorContext& c);
void drawTransformPanel(EditorContext& c);
void drawPresetsPanel(EditorContext& c);
void drawSessionPanel(EditorContext& c);
void drawHistoryPanel(EditorContext& c);
void drawInspectorPanel(EditorContext& c);
void drawLobePanel(EditorContext& c);
void drawFitPanel(EditorContext& c);
// Applies a fit that finished in the background (one undo step); called once a frame.
void pollFit(EditorContext& c);
void drawHelpWindow(EditorContext& c);
// The drag-and-drop payload of a material (its id): from the materials list onto a part's row
// or onto the model in the viewport.
inline constexpr const char* kMaterialPayload = "PHONG_MATERIAL_ID";
void drawMessageBar(EditorContext& c); // message_log.cpp
void drawMessageLog(EditorContext& c);
// The modal question of c.pending, if any.
void drawConfirmations(EditorContext& c);
// The file browser (file_browser_dialog.cpp): opened for a purpose, drawn every frame while open.
void openFileBrowser(EditorContext& c, BrowseFor purpose, const std::filesystem::path& current);
void drawFileBrowser(EditorContext& c);
// Steps a playing session at its recorded pace; called once a frame.
void advancePlayback(EditorContext& c);

// Saves the selected material to the user's preset folder as `name` (the material takes the name,
// one undo step); an error becomes a message.
void saveToLibrary(EditorContext& c, const std::string& name);

// A small grey heading with a rule under it (ImGui 1.86 has no SeparatorText).
void sectionHeading(const char* text);


} // namespace phong
