#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace cdpr::app {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) == 1) {}

void ProgressLine::report(const solve::Progress& p) {
    if (!enabled_) return;
    std::fprintf(stderr, "%sboxes %llu | pending %zu | solutions %zu | elapsed %.1f s%s", tty_ ? "\r" : "",
                 static_cast<unsigned long long>(p.boxes), p.pending, p.solutions, p.elapsed_s,
                 tty_ ? "\033[K" : "\n");
    std::fflush(stderr);
    shown_ = true;
}

void ProgressLine::finish() {
    if (shown_ && tty_) {
        std::fputs("\r\033[K", stderr);
        std::fflush(stderr);
    }
    shown_ = false;
}

}  // namespace cdpr::app
