#pragma once
// Widgets bound to scene property paths: each change is a SetPropertyCommand merged into the open
// step while the widget is held, and the step closes when ImGui reports the edit finished
// (IsItemDeactivatedAfterEdit). So a slider drag is one undo step and one recorded event.
// Nothing is allocated unless the value changes: the path becomes a string only for the command.
#include "editor_context.h"

#include "phong/core/field_schema.h"

#include <initializer_list>

#include <glm/vec3.hpp>
#include <span>
#include <string_view>

namespace phong {

// A property path put together on the stack, so a panel names what it edits without building a
// string per frame: PathBuffer p; editSlider(c, "kd", p.material(id, "kd"), ...). Each call
// overwrites the last; the view lives as long as the buffer or the next call.
class PathBuffer {
public:
    std::string_view material(std::string_view id, std::string_view field);
    std::string_view light(std::string_view id, std::string_view field);
    std::string_view section(std::string_view section, std::string_view field);

private:
    std::string_view join(std::initializer_list<std::string_view> parts);
    char text_[2 * kMaxMaterialIdBytes + 64]; // an id bracketed and escaped, a field

public:
    // How a material is named on screen, everywhere (the parts' drop-downs, the list, the dialogs):
    // its name, with its id in brackets where the two differ. Written into the same buffer.
    const char* materialLabel(std::string_view id, const Material& material);
};

bool editSlider(EditorContext& c, const char* label, std::string_view path, float value, float lo, float hi,
                const char* format = "%.3f", ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp);
// The same over a field of the schema: its range is the field's (field_schema.h).
bool editSlider(EditorContext& c, const char* label, std::string_view path, float value, const FieldSpec& spec,
                const char* format = "%.3f", ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp);
bool editDrag(EditorContext& c, const char* label, std::string_view path, float value, float speed, const FieldSpec& spec,
              const char* format = "%.3f");
bool editDrag(EditorContext& c, const char* label, std::string_view path, float value, float speed, float lo, float hi,
              const char* format = "%.3f");
bool editDrag3(EditorContext& c, const char* label, std::string_view path, glm::vec3 value, float speed,
               float lo = 0.0f, float hi = 0.0f);
// hdr: intensities may exceed 1 (light and ambient intensities); colours stay in [0,1].
bool editColour(EditorContext& c, const char* label, std::string_view path, glm::vec3 value, bool hdr = false);
bool editCheckbox(EditorContext& c, const char* label, std::string_view path, bool value);

// A filter field over a list (the whole width, with `hint` while empty), noted as `name`.
void drawFilter(EditorContext& c, ImGuiTextFilter& filter, const char* hint, std::string_view name);
// After an item showing `text`: the whole text in a tooltip when the item cut it.
void tooltipWhenCut(const char* text);
// One line of text no wider than what the window shows (or than `width`, where given), cut with
// an ellipsis (the whole of it in a tooltip): it never widens the window's content.
void textCutToWidth(const char* text, bool disabled = false, float width = 0.0f);
// A slider in whole steps whose value is applied once, when the drag ends: for properties whose
// every change is expensive (the crease angle regenerates the model's normals).
bool editSliderOnRelease(EditorContext& c, const char* label, std::string_view path, int value, int lo, int hi,
                         const char* format = "%d");
// A combo over names (each a null-terminated literal: the core's name lists); the value written
// is the chosen name.
bool editChoice(EditorContext& c, const char* label, std::string_view path, std::string_view current,
                std::span<const std::string_view> names);

} // namespace phong
