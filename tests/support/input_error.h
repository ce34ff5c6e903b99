#pragma once
// The message of the InputError an action throws, or "(no error)": tests compare messages whole.
#include "phong/core/diagnostics.h"

#include <string>

namespace phong::test {

template <typename Action>
std::string inputErrorOf(const Action& action) {
    try {
        action();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace phong::test
