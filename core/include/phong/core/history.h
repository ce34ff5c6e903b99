#pragma once
// Undo/redo as a list of commands. A slider drag merges into the open top command until
// seal() closes it (ImGui's IsItemDeactivatedAfterEdit is the natural place to call it).
#include "phong/core/command.h"

#include <memory>
#include <vector>

namespace phong {

class History {
public:
    explicit History(std::size_t limit = 1000) : limit_(limit) {}

    // Applies `command`; throws InputError with the scene untouched. With `mergeWithOpen`, a
    // command of the same target as the open top one is folded into it. Returns true if merged.
    bool execute(Scene& scene, std::unique_ptr<Command> command, bool mergeWithOpen = false);
    void seal() { topOpen_ = false; }

    bool canUndo() const { return cursor_ > 0; }
    bool canRedo() const { return cursor_ < commands_.size(); }
    bool undo(Scene& scene);
    bool redo(Scene& scene);
    void clear();

    // For the history list: entries [0, cursor()) are done, [cursor(), size()) can be redone.
    std::size_t size() const { return commands_.size(); }
    std::size_t cursor() const { return cursor_; }
    const Command& at(std::size_t index) const { return *commands_[index]; }

private:
    std::vector<std::unique_ptr<Command>> commands_;
    std::size_t cursor_ = 0;
    std::size_t limit_;
    bool topOpen_ = false;
};

} // namespace phong
