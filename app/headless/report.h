#pragma once
// How the headless commands talk to the terminal. Every message goes through printable(): bytes
// from a file (an ESC sequence, a BEL, a megabyte name) are escaped and cut, so a file cannot
// drive the terminal. --quiet keeps errors only.
#include "phong/core/diagnostics.h"

#include <ostream>
#include <string>

namespace phong {

class Report {
public:
    Report(std::ostream& err, bool quiet) : err_(err), quiet_(quiet) {}

    void error(const std::string& message) const { err_ << "phong-editor: " << printable(message) << "\n"; }
    void warning(const std::string& message) const {
        if (!quiet_) err_ << "phong-editor: warning: " << printable(message) << "\n";
    }
    // Information that is no problem ("map_Bump ... holds a normal map: drawn as norm").
    void note(const std::string& message) const {
        if (!quiet_) err_ << "phong-editor: note: " << printable(message) << "\n";
    }
    void warnings(const Diagnostics& diagnostics) const {
        for (const std::string& w : diagnostics.warnings) warning(w);
    }

private:
    std::ostream& err_;
    bool quiet_;
};

} // namespace phong
