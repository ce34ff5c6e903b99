// The message bar and the message log. The bar shows the last message over the viewport (never
// over a panel), for a few seconds, errors until dismissed; with warnings among what was posted
// since the log was last looked at, a button opens the log, which keeps every recent message
// (a model's loader warnings come before the "Opened" line that would hide them in the bar).
#include "panels.h"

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
    if (c.messages.empty()) return;
    const Message& last = c.messages.back();
    const double age = ImGui::GetTime() - last.time;
    const bool problemsWaiting = c.unseenProblems > 0;
    if (last.level != Message::Level::Error && age > 6.0 && !problemsWaiting) return; // errors and unread warnings stay
    const UiRect& v = c.viewportRect;
    ImGui::SetNextWindowPos(ImVec2(v.x + v.w * 0.5f, v.y + v.h - 10.0f), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("##messages", nullptr, flags)) {
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + std::max(200.0f, v.w * 0.8f));
        ImGui::TextColored(colourOf(last.level), "%s", last.text.c_str());
        ImGui::PopTextWrapPos();
        if (problemsWaiting) {
            ImGui::SameLine();
            char label[48];
            std::snprintf(label, sizeof label, "%zu warning%s", c.unseenProblems, c.unseenProblems == 1 ? "" : "s");
            if (ImGui::SmallButton(label)) c.openMessageLog();
            c.note("messages.show");
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) {
            c.messages.clear();
            c.unseenProblems = 0;
        }
        c.note("messages.dismiss");
    }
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
