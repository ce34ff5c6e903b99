#pragma once
// The exit codes of the command line, a contract for scripts and CI (see docs/command-line.md).
namespace phong::exit_code {

inline constexpr int kOk = 0;
inline constexpr int kMismatch = 1;   // --expect found an image that differs from its golden
inline constexpr int kBadInput = 2;   // a bad session, preset, model, flag or output path; nothing written
inline constexpr int kNoContext = 3;  // no OpenGL context could be made (no EGL display, no display for the window),
                                      // or rendering failed (a GL error); images already written stay
inline constexpr int kInternalError = 4; // an unexpected failure (a bug, or memory exhausted); the message says what

} // namespace phong::exit_code
