#pragma once
// Errors and warnings for everything a user can feed the editor: files, sessions, values.
//
// An InputError always says where (file, key path, event index or line) and what went wrong;
// the operation that threw it has left its target unchanged. Warnings are for input that was
// accepted after a fix-up (an unknown key ignored, a value clamped).
#include <stdexcept>
#include <string>
#include <vector>

namespace phong {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Collects warnings instead of printing them, so the caller decides where they go
// (stderr for the command line, the message bar in the editor).
struct Diagnostics {
    std::vector<std::string> warnings;
    void warn(std::string message) { warnings.push_back(std::move(message)); }
};

// "where: what" — the one message format used for every error and warning.
inline std::string located(const std::string& where, const std::string& what) {
    return where.empty() ? what : where + ": " + what;
}

} // namespace phong
