#pragma once
// Errors and warnings for everything a user can feed the editor: files, sessions, values.
//
// An InputError always says where (file, key path, event index or line) and what went wrong;
// the operation that threw it has left its target unchanged. Warnings are for input that was
// accepted after a fix-up (an unknown key ignored, a value clamped).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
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

// A value from a file or the user, fit to quote in a message: in double quotes, control
// characters and bytes that are not UTF-8 escaped (\x1b), cut after `maxBytes` with "...".
std::string quote(std::string_view value, std::size_t maxBytes = 80);

// A count with its noun for a message: "1 part", "2 parts" (an "s" for any count but one).
std::string counted(std::size_t count, std::string_view noun);

// A whole message made safe for a terminal: control characters (ESC, BEL, CR) and bytes that are
// not UTF-8 escaped, so a file cannot move the cursor or recolour the terminal; at most
// `maxBytes` kept. Newlines are kept: they separate messages.
std::string printable(std::string_view message, std::size_t maxBytes = 4000);
// A name within one line of a message ("wrote NAME"): as printable, a newline escaped too (\x0a),
// so a file named with a line feed cannot add a line to what scripts read.
std::string printableName(std::string_view name, std::size_t maxBytes = 4000);

// Whether `text` is well-formed UTF-8 (what JSON strings must hold).
bool isValidUtf8(std::string_view text);
// `text` as UTF-8 for a format that must hold it (JSON): itself when it is well-formed, else read
// as Latin-1, what a name from an older tool's MTL is ("Caf\xe9" is "Café").
std::string validUtf8(std::string_view text);

} // namespace phong
