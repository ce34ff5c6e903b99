// The message bar and the message log. The bar is the window's status bar, a line of its own
// under the panels (so it covers neither the scene nor a panel): the last message for a few
// seconds, errors until dismissed, the whole text in a tooltip; with warnings among what was posted
// since the log was last looked at, a button opens the log, which keeps every recent message
// (a model's loader warnings come before the "Opened" line that would hide them in the bar).
#include "panels.h"

#include <imgui_internal.h> // RenderTextEllipsis

#include <algorithm>
#include <cstdio>

namespace phong {
namespace {

ImVec4 colourOf(Message::Level level) {
    return level == Message::Level::Error     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
           : level == Message::Level::Warning ? ImVec4(1.0f, 0.8f, 0.3f, 1.0f)
                                              : ImVec4(0.8f, 0.9f, 1.0f, 1.0f);
}

} // namespace

void drawMessageBar(EditorContext& c) {
    const UiRect& s = c.statusRect;
    ImGui::SetNextWindowPos(ImVec2(s.x, s.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(s.w, s.h), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                   ImGuiWindowFlags_NoScrollWithMouse;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(ImGui::GetStyle().FramePadding.x, 0.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f)); // one line high, not ImGui's 32 pixels
    const bool drawn = ImGui::Begin("##messages", nullptr, flags);
    ImGui::PopStyleVar(3);
    if (!drawn || c.messages.empty()) return ImGui::End();
    const Message& last = c.messages.back();
    const double age = ImGui::GetTime() - last.time;
    const bool problemsWaiting = c.unseenProblems > 0;
    if (last.level != Message::Level::Error && age > 6.0 && !problemsWaiting) return ImGui::End(); // errors and unread warnings stay
    // One line: the text, cut with an ellipsis, then the buttons at the right, always in view.
    char label[48] = "";
    if (problemsWaiting) std::snprintf(label, sizeof label, "%zu warning%s", c.unseenProblems, c.unseenProblems == 1 ? "" : "s");
    const ImGuiStyle& style = ImGui::GetStyle();
    const float dismissWidth = ImGui::CalcTextSize("x").x + style.FramePadding.x * 2.0f;
    const float warningsWidth = problemsWaiting ? ImGui::CalcTextSize(label).x + style.FramePadding.x * 2.0f + style.ItemSpacing.x : 0.0f;
    const float textWidth = std::max(1.0f, ImGui::GetContentRegionAvail().x - dismissWidth - warningsWidth - style.ItemSpacing.x);
    const ImVec2 start = ImGui::GetCursorScreenPos();
    const float lineHeight = std::max(1.0f, s.h - 1.0f); // within the bar: nothing to scroll
    ImGui::InvisibleButton("##message", ImVec2(textWidth, lineHeight));
    c.note("messages.text");
    const bool hovered = ImGui::IsItemHovered();
    if (ImGui::IsItemClicked()) c.openMessageLog(); // a click on the text opens the whole log
    ImGui::PushStyleColor(ImGuiCol_Text, colourOf(last.level));
    const float textY = start.y + (lineHeight - ImGui::GetTextLineHeight()) * 0.5f;
    ImGui::RenderTextEllipsis(ImGui::GetWindowDrawList(), ImVec2(start.x, textY), ImVec2(start.x + textWidth, textY + ImGui::GetTextLineHeight()),
                              start.x + textWidth, start.x + textWidth, last.text.c_str(), nullptr, nullptr);
    ImGui::PopStyleColor();
    if (hovered) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(std::min(ImGui::GetIO().DisplaySize.x * 0.8f, 900.0f * uiScale()));
        ImGui::TextUnformatted(last.text.c_str());
        ImGui::PopTextWrapPos();
        ImGui::TextDisabled("Click for the message log");
        ImGui::EndTooltip();
    }
    // SmallButton has no vertical padding: centred on the line by hand.
    if (problemsWaiting) {
        ImGui::SameLine();
        ImGui::SetCursorScreenPos(ImVec2(ImGui::GetCursorScreenPos().x, textY));
        if (ImGui::SmallButton(label)) c.openMessageLog();
        c.note("messages.show");
    }
    ImGui::SameLine();
    ImGui::SetCursorScreenPos(ImVec2(ImGui::GetCursorScreenPos().x, textY));
    if (ImGui::SmallButton("x")) {
        c.messages.clear();
        c.unseenProblems = 0;
    }
    c.note("messages.dismiss");
    ImGui::End();
}

void drawMessageLog(EditorContext& c) {
    if (!c.showMessages) return;
    ImGui::SetNextWindowSize(ImVec2(620.0f * uiScale(), 300.0f * uiScale()), ImGuiCond_Appearing);
    if (!ImGui::Begin("Messages", &c.showMessages)) return ImGui::End();
    c.unseenProblems = 0;
    if (ImGui::SmallButton("Clear")) c.messages.clear();
    c.note("messages.clear");
    ImGui::Separator();
    ImGui::BeginChild("##log");
    for (const Message& m : c.messages) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(colourOf(m.level), "%s", m.text.c_str());
        ImGui::PopTextWrapPos();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f); // follow the newest
    ImGui::EndChild();
    c.note("messages.log");
    ImGui::End();
}

} // namespace phong
