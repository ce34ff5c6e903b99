#include "phong/core/history.h"

namespace phong {

bool History::execute(Scene& scene, std::unique_ptr<Command> command, bool mergeWithOpen) {
    command->apply(scene); // throws before anything is recorded
    const bool canMerge = mergeWithOpen && topOpen_ && cursor_ == commands_.size() && cursor_ > 0;
    if (canMerge && commands_.back()->mergeWith(*command)) return true;

    commands_.resize(cursor_); // a new edit drops what could have been redone
    commands_.push_back(std::move(command));
    if (commands_.size() > limit_) commands_.erase(commands_.begin());
    cursor_ = commands_.size();
    topOpen_ = mergeWithOpen;
    return false;
}

bool History::undo(Scene& scene) {
    if (!canUndo()) return false;
    topOpen_ = false;
    commands_[--cursor_]->undo(scene);
    return true;
}

bool History::redo(Scene& scene) {
    if (!canRedo()) return false;
    topOpen_ = false;
    commands_[cursor_]->apply(scene);
    ++cursor_;
    return true;
}

void History::clear() {
    commands_.clear();
    cursor_ = 0;
    topOpen_ = false;
}

} // namespace phong
