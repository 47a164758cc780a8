#include "terminal_table.hpp"

#include <cstdio>
#include <string>

namespace cdpr::app {

namespace {

// 99 columns: id, status, G (m), roll, pitch, yaw (degrees), the tensions (N) and the stability.
// With slack cables (search.slack_cables) a column taut follows: the taut cables, 123, 23, 13, 12.
void print_compact(std::ostream& out, const std::vector<model::ReportedSolution>& solutions) {
    char buf[160];
    bool any_slack = false;
    for (const model::ReportedSolution& s : solutions) any_slack = any_slack || s.slack_cable >= 0;
    std::snprintf(buf, sizeof buf, "%3s %-9s %8s %8s %8s %6s %6s %6s %8s %8s %8s  %-9s%s", "id", "status", "gx", "gy", "gz",
                  "roll", "pitch", "yaw", "tau1", "tau2", "tau3", "stability", any_slack ? "  taut" : "");
    out << buf << '\n';
    for (std::size_t k = 0; k < solutions.size(); ++k) {
        const model::ReportedSolution& s = solutions[k];
        std::snprintf(buf, sizeof buf, "%3zu %-9s %8.3f %8.3f %8.3f %6.1f %6.1f %6.1f %8.4g %8.4g %8.4g  %-9s%s%s", k + 1,
                      solve::to_string(s.status), s.center_of_mass(0), s.center_of_mass(1), s.center_of_mass(2),
                      s.roll_pitch_yaw_deg[0], s.roll_pitch_yaw_deg[1], s.roll_pitch_yaw_deg[2], s.point[9], s.point[10],
                      s.point[11], model::to_string(s.stability), any_slack ? "  " : "",
                      any_slack ? io::kTautSets[static_cast<std::size_t>(s.slack_cable + 1)] : "");
        out << buf << (s.boundary.empty() ? "" : "  " + s.boundary) << '\n';
    }
}

}  // namespace

void print_solution_table(std::ostream& out, const std::vector<model::ReportedSolution>& solutions, bool wide) {
    if (!wide) return print_compact(out, solutions);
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
    bool any_boundary = false;
    for (const model::ReportedSolution& s : solutions) any_boundary = any_boundary || !s.boundary.empty();
    out << line << buf << (any_boundary ? "  boundary" : "") << '\n';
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
        out << line << buf << (s.boundary.empty() ? "" : "  " + s.boundary) << '\n';
    }
}

void print_instance_table(std::ostream& out, const std::vector<io::InstanceSummary>& instances, std::size_t count,
                          std::size_t rows) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%8s %9s %9s %9s  %-11s %9s %9s %9s %10s", "instance", "rho1", "rho2", "rho3",
                  "status", "solutions", "certified", "uncertain", "boxes");
    out << buf << '\n';
    for (std::size_t k = 0; k < instances.size() && k < rows; ++k) {
        const io::InstanceSummary& i = instances[k];
        std::snprintf(buf, sizeof buf, "%8zu %9.4f %9.4f %9.4f  %-11s %9zu %9zu %9zu %10llu", k, i.lengths[0],
                      i.lengths[1], i.lengths[2], i.status.c_str(), i.certified + i.uncertain, i.certified, i.uncertain,
                      static_cast<unsigned long long>(i.boxes));
        out << buf << '\n';
    }
    if (count > rows) out << "... and " << count - rows << " more instances (instances.csv)\n";
}

}  // namespace cdpr::app
