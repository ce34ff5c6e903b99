#pragma once
// An Xvfb server on a free display number, started and stopped by PID, for the window tests.
#include <string>
#include <vector>
#include <sys/types.h>

namespace phong::test {

class XvfbServer {
public:
    // Starts Xvfb; `ok()` is false (with `error()`) when it is not installed or does not start.
    XvfbServer(int width, int height);
    ~XvfbServer();
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;

    bool ok() const { return pid_ > 0; }
    const std::string& error() const { return error_; }
    std::string display() const { return ":" + std::to_string(number_); }
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    int number_ = -1;
    std::string error_;
};

// Runs `argv` with DISPLAY and the XDG folders set; returns its exit status (or -1).
int runWithDisplay(const std::string& display, const std::string& home, const std::vector<std::string>& argv);

} // namespace phong::test
