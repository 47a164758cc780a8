#pragma once
// The one-line progress report of a long solve, on stderr: overwritten in place (\r) on a
// terminal, one line per report otherwise (logs stay readable).
#include "cdpr/solve/serial_driver.hpp"

namespace cdpr::app {

class ProgressLine {
public:
    explicit ProgressLine(bool enabled);
    void report(const solve::Progress& p);
    // Ends the report (clears the line on a terminal). Called before printing results.
    void finish();

private:
    bool enabled_;
    bool tty_;
    bool shown_ = false;
};

}  // namespace cdpr::app
