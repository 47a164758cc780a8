#include "cdpr/io/solutions_csv.hpp"

#include "cdpr/io/summary_json.hpp"

#include <algorithm>
#include <cstdio>

namespace cdpr::io {

std::string csv_number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

void sort_by_point(std::vector<model::ReportedSolution>& solutions) {
    std::stable_sort(solutions.begin(), solutions.end(),
                     [](const model::ReportedSolution& a, const model::ReportedSolution& b) {
                         if (a.point != b.point) return a.point < b.point;
                         if (a.status != b.status) return a.status == solve::SolutionStatus::Certified;
                         return a.width < b.width;
                     });
}

std::string solutions_csv_header() {
    std::string h = "id";
    for (const char* n : model::kUnknownNames) h += std::string(",") + n;
    h += ",status,width,residual";
    for (const char* n : model::kUnknownNames) h += std::string(",") + n + "_lo," + n + "_hi";
    h += ",stability,eig1,eig2,eig3,roll,pitch,yaw,gx,gy,gz,boundary,taut,slack1,slack2,slack3,eig4";
    return h;
}

namespace {

void write_row(std::ostream& out, std::size_t id, const model::ReportedSolution& s) {
    out << id;
    for (double v : s.point) out << ',' << csv_number(v);
    out << ',' << solve::to_string(s.status) << ',' << csv_number(s.width) << ',' << csv_number(s.residual);
    for (const interval::Interval& e : s.enclosure) out << ',' << csv_number(e.lo()) << ',' << csv_number(e.hi());
    out << ',' << model::to_string(s.stability);
    for (int k = 0; k < 3; ++k) out << ',' << csv_number(s.eigenvalues[k]);
    for (double v : s.roll_pitch_yaw_deg) out << ',' << csv_number(v);
    for (int c = 0; c < 3; ++c) out << ',' << csv_number(s.center_of_mass(c));
    out << ',' << s.boundary << ',' << kTautSets[static_cast<std::size_t>(s.slack_cable + 1)];
    for (int j = 0; j < 3; ++j) out << ',' << csv_number(j == s.slack_cable ? s.slack_margin : 0.0);
    out << ',' << csv_number(s.eigenvalues[3]) << '\n';
}

}  // namespace

void write_solutions_csv(std::ostream& out, std::vector<model::ReportedSolution> solutions) {
    sort_by_point(solutions);
    out << solutions_csv_header() << '\n';
    for (std::size_t k = 0; k < solutions.size(); ++k) write_row(out, k + 1, solutions[k]);
}

void write_batch_solutions_csv(std::ostream& out, const std::vector<std::vector<model::ReportedSolution>>& solutions,
                               const std::vector<std::array<double, 3>>& lengths) {
    write_batch_solutions_header(out);
    for (std::size_t i = 0; i < solutions.size(); ++i) {
        std::vector<model::ReportedSolution> sorted = solutions[i];
        sort_by_point(sorted);
        write_instance_solutions(out, i, lengths[i], sorted);
    }
}

void write_batch_solutions_header(std::ostream& out) { out << "instance,rho1,rho2,rho3," << solutions_csv_header() << '\n'; }

void write_instance_solutions(std::ostream& out, std::size_t instance, const std::array<double, 3>& lengths,
                              const std::vector<model::ReportedSolution>& sorted) {
    for (std::size_t k = 0; k < sorted.size(); ++k) {
        out << instance << ',' << csv_number(lengths[0]) << ',' << csv_number(lengths[1]) << ',' << csv_number(lengths[2]) << ',';
        write_row(out, k + 1, sorted[k]);
    }
}

}  // namespace cdpr::io
