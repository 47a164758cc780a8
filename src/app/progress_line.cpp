#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace cdpr::app {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) == 1) {}

void ProgressLine::report(const solve::Progress& p) {
    if (!enabled_) return;
    char workers[48] = "";
    if (p.busy_workers > 0) std::snprintf(workers, sizeof workers, " | busy workers %zu", p.busy_workers);
    std::fprintf(stderr, "%sboxes %llu | pending %zu (volume left %.2g)%s | solutions %zu | elapsed %.1f s%s",
                 tty_ ? "\r" : "", static_cast<unsigned long long>(p.boxes), p.pending, p.volume_left, workers,
                 p.solutions, p.elapsed_s, tty_ ? "\033[K" : "\n");
    std::fflush(stderr);
    shown_ = true;
}

void ProgressLine::report_phase(const std::string& what, double elapsed_s) {
    if (!enabled_) return;
    std::fprintf(stderr, "%s%s | elapsed %.1f s%s", tty_ ? "\r" : "", what.c_str(), elapsed_s, tty_ ? "\033[K" : "\n");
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
