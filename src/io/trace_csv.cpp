#include "cdpr/io/trace_csv.hpp"

#include <cstdio>
#include <string>

namespace cdpr::io {

namespace {
std::string seconds(double s) {  // to the microsecond: the clock's resolution here
    char b[32];
    std::snprintf(b, sizeof b, "%.6f", s);
    return b;
}
}  // namespace

void write_trace_csv(std::ostream& out, const std::vector<parallel::JobRecord>& jobs) {
    out << "job,worker,instance,budget,sent_s,received_s,busy_s,boxes,bisections,residual_boxes,solutions,job_bytes,"
           "result_bytes,handle_s,searches\n";
    for (const parallel::JobRecord& j : jobs)
        out << j.id << ',' << j.worker << ',' << j.instance << ',' << j.budget << ',' << seconds(j.sent_s) << ',' << seconds(j.received_s)
            << ',' << seconds(j.busy_s) << ',' << j.boxes << ',' << j.bisections << ',' << j.residual_boxes << ','
            << j.solutions << ',' << j.job_bytes << ',' << j.result_bytes << ',' << seconds(j.handle_s) << ','
            << j.searches << '\n';
}

}  // namespace cdpr::io
