#pragma once
// The one-line progress report of a long solve, on stderr: overwritten in place (\r) on a
// terminal every second, one line per report every 10 s otherwise (logs stay readable).
#include <string>

#include "cdpr/solve/serial_driver.hpp"

namespace cdpr::app {

class ProgressLine {
public:
    explicit ProgressLine(bool enabled);
    void report(const solve::Progress& p);
    // A phase after the search (the caller decides how often): "<what> | elapsed T s".
    void report_phase(const std::string& what, double elapsed_s);
    // Ends the report (clears the line on a terminal). Called before printing results.
    void finish();
    // Seconds between reports: 1 on a terminal, 10 in a log.
    double interval_s() const { return tty_ ? 1.0 : 10.0; }

private:
    bool enabled_;
    bool tty_;
    bool shown_ = false;
};

}  // namespace cdpr::app
