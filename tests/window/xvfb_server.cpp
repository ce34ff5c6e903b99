#include "xvfb_server.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

namespace phong::test {
namespace {

bool displayInUse(int n) {
    std::error_code ec;
    return std::filesystem::exists("/tmp/.X" + std::to_string(n) + "-lock", ec) ||
           std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n), ec);
}

} // namespace

XvfbServer::XvfbServer(int width, int height) {
    const char* candidates[] = {"/usr/bin/Xvfb", "/usr/local/bin/Xvfb"};
    std::string xvfb;
    for (const char* c : candidates)
        if (::access(c, X_OK) == 0) xvfb = c;
    if (xvfb.empty()) {
        error_ = "Xvfb is not installed (Debian package xvfb)";
        return;
    }
    for (int n = 90 + static_cast<int>(::getpid() % 50); n < 400; ++n) {
        if (displayInUse(n)) continue;
        const std::string display = ":" + std::to_string(n);
        const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
        const pid_t pid = ::fork();
        if (pid == 0) {
            ::execl(xvfb.c_str(), "Xvfb", display.c_str(), "-screen", "0", screen.c_str(), "-nolisten", "tcp",
                    "-noreset", static_cast<char*>(nullptr));
            ::_exit(127);
        }
        // Ready when its socket appears; gone when it exits (the number was taken after all).
        for (int i = 0; i < 100; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            int status = 0;
            if (::waitpid(pid, &status, WNOHANG) == pid) break;
            std::error_code ec;
            if (std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n), ec)) {
                pid_ = pid;
                number_ = n;
                return;
            }
        }
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
    }
    error_ = "Xvfb did not start on any free display";
}

XvfbServer::~XvfbServer() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 40 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (::waitpid(pid_, &status, WNOHANG) == 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
    }
}

int runWithDisplay(const std::string& display, const std::string& home, const std::vector<std::string>& argv) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setenv("DISPLAY", display.c_str(), 1);
        ::unsetenv("WAYLAND_DISPLAY");
        ::setenv("XDG_CONFIG_HOME", (home + "/config").c_str(), 1);
        ::setenv("XDG_DATA_HOME", (home + "/data").c_str(), 1);
        ::setenv("XDG_STATE_HOME", (home + "/state").c_str(), 1);
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    if (::waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace phong::test
