#pragma once
// Widgets bound to scene property paths: each change is a SetPropertyCommand merged into the open
// step while the widget is held, and the step closes when ImGui reports the edit finished
// (IsItemDeactivatedAfterEdit). So a slider drag is one undo step and one recorded event.
// Nothing is allocated unless the value changes: the path becomes a string only for the command.
#include "editor_context.h"

#include <glm/vec3.hpp>
#include <span>
#include <string_view>

namespace phong {

bool editSlider(EditorContext& c, const char* label, std::string_view path, float value, float lo, float hi,
                const char* format = "%.3f", ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp);
bool editDrag(EditorContext& c, const char* label, std::string_view path, float value, float speed, float lo, float hi,
              const char* format = "%.3f");
bool editDrag3(EditorContext& c, const char* label, std::string_view path, glm::vec3 value, float speed,
               float lo = 0.0f, float hi = 0.0f);
// hdr: intensities may exceed 1 (light and ambient intensities); colours stay in [0,1].
bool editColour(EditorContext& c, const char* label, std::string_view path, glm::vec3 value, bool hdr = false);
bool editCheckbox(EditorContext& c, const char* label, std::string_view path, bool value);
// A slider in whole steps whose value is applied once, when the drag ends: for properties whose
// every change is expensive (the crease angle regenerates the model's normals).
bool editSliderOnRelease(EditorContext& c, const char* label, std::string_view path, int value, int lo, int hi,
                         const char* format = "%d");
// A combo over names; the value written is the chosen name.
bool editChoice(EditorContext& c, const char* label, std::string_view path, std::string_view current,
                std::span<const char* const> names);

} // namespace phong
