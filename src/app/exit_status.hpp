#pragma once
// The exit statuses of cdpr-dgp (docs/user-guide.md "Exit status").
namespace cdpr::app {

enum ExitStatus : int {
    kComplete = 0,      // the whole domain was searched
    kInternal = 1,      // a bug or an unexpected failure (message on stderr)
    kBadInput = 2,      // bad command line, config or output folder: nothing was written
    kLimit = 3,         // max_time or max_boxes stopped the search: results are partial
    kInterrupted = 4,   // interrupted (reserved: SIGINT handling comes later)
};

}  // namespace cdpr::app
