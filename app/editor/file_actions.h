#pragma once
// Opening and saving files from the editor. Every action loads into a new object first and
// touches the document only on success; an error becomes a message naming the file, and the
// scene stays as it was.
#include "editor_context.h"

#include <filesystem>

namespace phong {

// Sets the scene's environment to a built-in's name or an image file ("" for none), one undo step.
void setEnvironmentFile(EditorContext& c, const std::string& file);
// Sun from the environment (environment_sun.h): its brightest compact region becomes a
// directional light that casts shadows, one undo step; a message when it has none.
void takeSunFromEnvironment(EditorContext& c);
// Dispatches on the file: .obj (model), .mtl (material), .json (preset or session by "format"),
// an image (a texture map of the selected material: the map row under the mouse, else map_Kd).
void openFile(EditorContext& c, const std::filesystem::path& path);
// The image at `path` as the selected material's map in `slot`, keeping that map's options when
// it had one: one undo step. The image is read when the viewport next draws it (a problem then
// is a message, and the map stays, marked missing, until replaced or removed).
void assignTextureMap(EditorContext& c, const std::filesystem::path& path, MapSlot slot);
void removeTextureMap(EditorContext& c, MapSlot slot);
// Whether a file name is one of the image kinds a texture map can be (kTextureImageExtensions).
bool isTextureImageFile(const std::filesystem::path& path);
// A file over c.backgroundLoadBytes (16 MiB) is read on a worker thread while the window draws
// on (a "Loading" dialog with Cancel; pollModelLoad applies it); a smaller one at once.
void openModel(EditorContext& c, const std::filesystem::path& path);
// Called once a frame: applies a background load that has finished (one undo step, as openModel).
void pollModelLoad(EditorContext& c);
void cancelModelLoad(EditorContext& c);
void openPresetFile(EditorContext& c, const std::filesystem::path& path);
// For playback: it replaces the scene and its history, so with edits in the history it asks first
// (`confirmed` is the user's yes).
// A built-in primitive, framed in the viewport like an opened model (one undo step).
void openPrimitive(EditorContext& c, Primitive primitive);
void openSession(EditorContext& c, const std::filesystem::path& path, bool confirmed = false);
void importMtl(EditorContext& c, const std::filesystem::path& path);

void savePresetFile(EditorContext& c, const std::filesystem::path& path);
// File > Export: the scene as glTF (.gltf with its .bin, or .glb) or OBJ with its MTL, by the
// file's extension; a message says what was written and what the format left out.
void exportScene(EditorContext& c, const std::filesystem::path& path);
void exportMtl(EditorContext& c, const std::filesystem::path& path);
// Record: a new recording. When the session path names a file that holds something else (an
// earlier recording, the session played back), it moves to the first free numbered name beside
// it (s.json -> s-0001.json), so saving the new recording never replaces a file unasked.
void startRecording(EditorContext& c);
// Asks first when `path` holds a file the recording was not last saved to (`confirmed`: the
// user's yes); the message names the whole path written.
void saveRecording(EditorContext& c, const std::filesystem::path& path, bool confirmed = false);

// The last scene, kept on disk as the user works (a session with no events).
void saveLastScene(EditorContext& c);
bool restoreLastScene(EditorContext& c);

} // namespace phong
