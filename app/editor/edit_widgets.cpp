#include "edit_widgets.h"

#include "phong/core/property_path.h"
#include "phong/core/reference.h"
#include "phong/core/scene_json.h"

#include <algorithm>
#include <imgui_internal.h> // RenderTextEllipsis

namespace phong {
namespace {

// Commands the change (merged while the widget stays active) and closes the step at the end.
template <typename MakeValue>
bool commit(EditorContext& c, bool changed, std::string_view path, MakeValue makeValue) {
    if (changed) c.execute(std::make_unique<SetPropertyCommand>(std::string(path), makeValue()), EditMode::Continue);
    if (ImGui::IsItemDeactivatedAfterEdit()) c.document.endEdit();
    c.notePath(path);
    return changed;
}

} // namespace

std::string_view PathBuffer::join(std::initializer_list<std::string_view> parts) {
    std::size_t at = 0;
    for (std::string_view part : parts) {
        const std::size_t n = std::min(part.size(), sizeof text_ - at);
        std::copy_n(part.data(), n, text_ + at);
        at += n;
    }
    return std::string_view(text_, at);
}

std::string_view PathBuffer::material(std::string_view id, std::string_view field) {
    if (!idNeedsBrackets(id)) return join({"materials.", id, ".", field});
    // As property_path.h's materialPath writes it: materials["a.kd"].field, the id JSON-escaped.
    std::size_t at = 0;
    const auto put = [&](char ch) {
        if (at < sizeof text_) text_[at++] = ch;
    };
    for (const char ch : std::string_view("materials[\"")) put(ch);
    for (const char ch : id) {
        if (ch == '"' || ch == '\\') put('\\');
        put(ch);
    }
    for (const char ch : std::string_view("\"].")) put(ch);
    for (const char ch : field) put(ch);
    return std::string_view(text_, at);
}

const char* PathBuffer::materialLabel(std::string_view id, const Material& material) {
    const bool differs = material.name != id;
    const std::string_view label = differs ? join({material.name, "  (", id, ")"}) : join({id});
    const std::size_t end = std::min(label.size(), sizeof text_ - 1);
    text_[end] = '\0';
    return text_;
}
std::string_view PathBuffer::light(std::string_view id, std::string_view field) { return join({"lights.", id, ".", field}); }
std::string_view PathBuffer::section(std::string_view section, std::string_view field) { return join({section, ".", field}); }

bool editSlider(EditorContext& c, const char* label, std::string_view path, float value, const FieldSpec& spec,
                const char* format, ImGuiSliderFlags flags) {
    return editSlider(c, label, path, value, spec.min, spec.max, format, flags);
}

bool editDrag(EditorContext& c, const char* label, std::string_view path, float value, float speed, const FieldSpec& spec,
              const char* format) {
    // ImGui reads 0..0 as no range.
    return editDrag(c, label, path, value, speed, spec.bounded() ? spec.min : 0.0f, spec.bounded() ? spec.max : 0.0f, format);
}

bool editSlider(EditorContext& c, const char* label, std::string_view path, float value, float lo, float hi,
                const char* format, ImGuiSliderFlags flags) {
    const bool changed = ImGui::SliderFloat(label, &value, lo, hi, format, flags);
    return commit(c, changed, path, [&] { return Json(value); });
}

bool editDrag(EditorContext& c, const char* label, std::string_view path, float value, float speed, float lo, float hi,
              const char* format) {
    const bool changed = ImGui::DragFloat(label, &value, speed, lo, hi, format, ImGuiSliderFlags_AlwaysClamp);
    return commit(c, changed, path, [&] { return Json(value); });
}

bool editDrag3(EditorContext& c, const char* label, std::string_view path, glm::vec3 value, float speed, float lo,
               float hi) {
    const bool changed = ImGui::DragFloat3(label, &value.x, speed, lo, hi, "%.3f");
    return commit(c, changed, path, [&] { return toJson(value); });
}

bool editColour(EditorContext& c, const char* label, std::string_view path, glm::vec3 value, bool hdr) {
    const ImGuiColorEditFlags flags = ImGuiColorEditFlags_Float | (hdr ? ImGuiColorEditFlags_HDR : 0);
    // With sRGB output, a surface colour is shown and picked as the screen shows it (so a hex code
    // from a reference image means what it says); the scene keeps it linear. Intensities stay linear.
    const bool display = !hdr && c.document.scene().output == OutputEncoding::Srgb;
    glm::vec3 shown = display ? encodeOutput(OutputEncoding::Srgb, value) : value;
    const bool changed = ImGui::ColorEdit3(label, &shown.x, flags);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(display ? "sRGB, as displayed (stored linear: %.3f %.3f %.3f)" : "linear RGB", value.r, value.g, value.b);
    value = display ? decodeSrgb(shown) : shown;
    if (changed && hdr) value = glm::max(value, glm::vec3(0.0f));
    return commit(c, changed, path, [&] { return toJson(value); });
}

void drawFilter(EditorContext& c, ImGuiTextFilter& filter, const char* hint, std::string_view name) {
    ImGui::PushID(name.data(), name.data() + name.size());
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::InputTextWithHint("##filter", hint, filter.InputBuf, IM_ARRAYSIZE(filter.InputBuf))) filter.Build();
    c.note(name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show only the names holding this text (a,b: either; -a: not a)");
    ImGui::PopID();
}

void tooltipWhenCut(const char* text) {
    if (!ImGui::IsItemHovered()) return;
    const float shown = ImGui::GetItemRectSize().x - ImGui::GetStyle().FramePadding.x * 2.0f;
    // A row may reach past what its window shows: what counts is the part in view.
    const float visible = std::min(ImGui::GetItemRectMax().x, ImGui::GetWindowPos().x + ImGui::GetWindowWidth()) - ImGui::GetItemRectMin().x;
    if (ImGui::CalcTextSize(text).x > std::min(shown, visible)) ImGui::SetTooltip("%s", text);
}

void textCutToWidth(const char* text, bool disabled, float wanted) {
    const float width = std::max(1.0f, wanted > 0.0f ? wanted : ImGui::GetContentRegionAvail().x);
    const float height = ImGui::GetTextLineHeight();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(width, height));
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::PushStyleColor(ImGuiCol_Text, style.Colors[disabled ? ImGuiCol_TextDisabled : ImGuiCol_Text]);
    ImGui::RenderTextEllipsis(ImGui::GetWindowDrawList(), at, ImVec2(at.x + width, at.y + height), at.x + width, at.x + width, text,
                              nullptr, nullptr);
    ImGui::PopStyleColor();
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(text).x > width) ImGui::SetTooltip("%s", text);
}

bool editCheckbox(EditorContext& c, const char* label, std::string_view path, bool value) {
    const bool changed = ImGui::Checkbox(label, &value);
    if (changed) {
        c.execute(std::make_unique<SetPropertyCommand>(std::string(path), value));
        c.document.endEdit();
    }
    c.notePath(path);
    return changed;
}

bool editSliderOnRelease(EditorContext& c, const char* label, std::string_view path, int value, int lo, int hi,
                         const char* format) {
    // While held, the slider shows a draft kept in ImGui's storage; the scene changes on release.
    ImGuiStorage* storage = ImGui::GetStateStorage();
    const ImGuiID draftId = ImGui::GetID(label);
    int shown = storage->GetBool(draftId + 1, false) ? storage->GetInt(draftId, value) : value;
    ImGui::SliderInt(label, &shown, lo, hi, format, ImGuiSliderFlags_AlwaysClamp);
    const bool active = ImGui::IsItemActive();
    storage->SetBool(draftId + 1, active);
    storage->SetInt(draftId, shown);
    bool changed = false;
    if (ImGui::IsItemDeactivated() && shown != value) {
        changed = c.execute(std::make_unique<SetPropertyCommand>(std::string(path), static_cast<float>(shown)));
        c.document.endEdit();
    }
    c.notePath(path);
    return changed;
}

bool editChoice(EditorContext& c, const char* label, std::string_view path, std::string_view current,
                std::span<const std::string_view> names) {
    int index = 0;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (current == names[i]) index = static_cast<int>(i);
    const auto nameAt = [](void* data, int i, const char** out) {
        *out = static_cast<const std::string_view*>(data)[i].data(); // literals: null-terminated
        return true;
    };
    const bool changed = ImGui::Combo(label, &index, nameAt, const_cast<std::string_view*>(names.data()), static_cast<int>(names.size()));
    if (changed) {
        c.execute(std::make_unique<SetPropertyCommand>(std::string(path), std::string(names[static_cast<std::size_t>(index)])));
        c.document.endEdit();
    }
    c.notePath(path);
    return changed;
}

} // namespace phong
