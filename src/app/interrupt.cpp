#include "interrupt.hpp"

#include <atomic>
#include <csignal>

namespace cdpr::app {

namespace {

// The only state a handler may touch: a lock-free atomic (checked below).
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int signal) {
    const int before = received.exchange(signal);
    if (before != 0 && signal != SIGUSR1) {  // asked twice: stop now
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
}

}  // namespace

void install_interrupt_handlers() {
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // system calls (file writes, MPI's sockets) carry on
    for (const int s : {SIGUSR1, SIGINT, SIGTERM}) sigaction(s, &action, nullptr);
}

int interrupt_signal() { return received.load(); }

const char* signal_name(int signal) {
    switch (signal) {
        case SIGUSR1: return "SIGUSR1";
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "a signal";
    }
}

}  // namespace cdpr::app
