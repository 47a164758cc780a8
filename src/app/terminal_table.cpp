#include "terminal_table.hpp"

#include <cstdio>
#include <string>

namespace cdpr::app {

void print_solution_table(std::ostream& out, const std::vector<model::ReportedSolution>& solutions) {
    char buf[96];
    std::string line;
    std::snprintf(buf, sizeof buf, "%4s  %-9s", "id", "status");
    line = buf;
    for (const char* n : model::kUnknownNames) {
        std::snprintf(buf, sizeof buf, " %8s", n);
        line += buf;
    }
    std::snprintf(buf, sizeof buf, " %8s %8s  %-9s %9s %9s %9s", "width", "residual", "stability", "eig1", "eig2",
                  "eig3");
    out << line << buf << '\n';
    for (std::size_t k = 0; k < solutions.size(); ++k) {
        const model::ReportedSolution& s = solutions[k];
        std::snprintf(buf, sizeof buf, "%4zu  %-9s", k + 1, solve::to_string(s.status));
        line = buf;
        for (double v : s.point) {
            std::snprintf(buf, sizeof buf, " %8.4f", v);
            line += buf;
        }
        std::snprintf(buf, sizeof buf, " %8.1e %8.1e  %-9s %9.2e %9.2e %9.2e", s.width, s.residual,
                      model::to_string(s.stability), s.eigenvalues[0], s.eigenvalues[1], s.eigenvalues[2]);
        out << line << buf << '\n';
    }
}

}  // namespace cdpr::app
