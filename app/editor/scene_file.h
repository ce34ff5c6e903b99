#pragma once
// The scene as a document: File > New, Open, Save (Ctrl+S) and Save as. A scene file is a
// phong-session with no events (docs/file-formats.md), so --render --scene, --replay and the
// crash-safe last-scene.json all read it with the reader they already have; one that has
// events is a recording and opens for playback instead.
#include "editor_context.h"

#include <filesystem>

namespace phong {

// Whether the scene differs from what its file holds (untitled: from what it started as).
bool sceneIsModified(EditorContext& c);
// "name.json* - Phong material editor": the file's name (or "untitled") and a mark while modified.
// Remade only when one of them changes, so the window may ask every frame.
const std::string& windowTitle(EditorContext& c);

// Writes the scene to `path` (atomically) and makes it the scene's file; remembered among the
// recent files. A failure is a message and changes nothing.
void saveSceneAs(EditorContext& c, const std::filesystem::path& path);
// Where Save as starts: the scene's file, else scene.json in the model's folder (else the working folder's).
std::filesystem::path saveAsStartingPath(const EditorContext& c);
// File > Save: to the scene's file, or, untitled, the Save as browser.
void saveScene(EditorContext& c);
// Reads a scene file (a session without events) and makes it the document, with an empty
// history. With unsaved changes to the scene's own file it asks first (`confirmed`: the answer).
void openSceneFile(EditorContext& c, const std::filesystem::path& path, bool confirmed = false);
// File > New: the starter scene, untitled, in one undo step (the scene before it comes back with
// Ctrl+Z). Asks first the same way.
void newScene(EditorContext& c, bool confirmed = false);
// The scene opened as something else (a playback): it no longer is its file's.
void forgetSceneFile(EditorContext& c);

} // namespace phong
