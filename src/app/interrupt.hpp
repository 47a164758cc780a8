#pragma once
// SIGUSR1, SIGINT and SIGTERM ask a solve to stop soon: the handler only records the signal;
// the drivers poll interrupt_signal() between chunks, save a checkpoint and stop. A second
// SIGINT or SIGTERM while the first is handled kills the process the default way, so a user
// who presses Ctrl-C twice is not kept waiting.
namespace cdpr::app {

// Installs the handlers (for the whole process; call once, before the search).
void install_interrupt_handlers();
// The signal received so far (0: none).
int interrupt_signal();
// "SIGUSR1", "SIGINT", "SIGTERM".
const char* signal_name(int signal);

}  // namespace cdpr::app
