#include "cdpr/io/instance_rows.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "cdpr/io/families_csv.hpp"
#include "cdpr/io/run_report.hpp"
#include "cdpr/io/solutions_csv.hpp"

namespace cdpr::io {

std::vector<std::string> instance_row_files(const Config& config) {
    std::vector<std::string> f = {"solutions.csv", "instances.csv"};
    if (config.slack_cables) f.push_back("families.csv");
    return f;
}

std::optional<InstanceRows> make_instance_rows(const Config& config, const ProblemCache& problems, std::size_t instance,
                                               const std::vector<solve::DriveResult>& searches,
                                               const model::LiftStop& lift, bool lift_solutions) {
    const std::size_t per = config.problems_per_instance();
    InstanceRows out;
    InstanceReport report;
    for (std::size_t j = 0; j < per; ++j) {
        const std::size_t k = instance * per + j;
        std::uint64_t peak = 0;  // the lift polls its boxes so far, and 0 between solutions
        const model::LiftStop counted = [&](std::uint64_t boxes) {
            peak = std::max(peak, boxes);
            return lift && lift(out.lift_boxes + peak);
        };
        std::optional<std::vector<model::ReportedSolution>> reported =
            lift_solutions ? report_search(config, problems, k, searches[j].solutions, counted)
                           : std::vector<model::ReportedSolution>{};
        out.lift_boxes += peak;
        if (!reported) return std::nullopt;
        add_search(config, k, searches[j], *reported, report);
    }
    finish_instance(config, instance, report);
    std::ostringstream rows;
    write_instance_solutions(rows, instance, config.lengths[instance], report.solutions);
    out.files.push_back(rows.str());
    rows.str("");
    write_instance_row(rows, instance, report.summary, config.slack_cables);
    out.files.push_back(rows.str());
    if (config.slack_cables) {
        rows.str("");
        write_instance_families(rows, instance, report.families, config.instance(instance).instance, true);
        out.files.push_back(rows.str());
    }
    out.summary = std::move(report.summary);
    return out;
}

// The text form: a line of numbers (hex floats for the lengths: exact), then the files' rows,
// their lengths in that line. No JSON: the master reads one per instance, and this is ~10x
// cheaper to read.
std::string instance_rows_text(const InstanceRows& rows) {
    const InstanceSummary& i = rows.summary;
    char head[512];
    int n = std::snprintf(head, sizeof head, "rows1 %a %a %a %s %zu %zu %zu %zu %llu %zu %zu %zu %zu %zu %zu %llu %zu",
                          i.lengths[0], i.lengths[1], i.lengths[2], i.status.c_str(), i.certified, i.uncertain, i.boundary,
                          i.verified, static_cast<unsigned long long>(i.boxes), i.pending_boxes, i.by_taut[0], i.by_taut[1],
                          i.by_taut[2], i.by_taut[3], i.family_arcs, static_cast<unsigned long long>(rows.lift_boxes),
                          rows.files.size());
    std::string out(head, static_cast<std::size_t>(n));
    for (const std::string& f : rows.files) out += ' ' + std::to_string(f.size());
    out += '\n';
    for (const std::string& f : rows.files) out += f;
    return out;
}

InstanceRows instance_rows_from_text(const std::string& text) {
    InstanceRows rows;
    InstanceSummary& i = rows.summary;
    const std::size_t eol = text.find('\n');
    std::istringstream head(text.substr(0, eol));
    std::string tag, l[3];
    std::size_t files = 0;
    head >> tag >> l[0] >> l[1] >> l[2] >> i.status >> i.certified >> i.uncertain >> i.boundary >> i.verified >> i.boxes >>
        i.pending_boxes >> i.by_taut[0] >> i.by_taut[1] >> i.by_taut[2] >> i.by_taut[3] >> i.family_arcs >> rows.lift_boxes >> files;
    bool ok = eol != std::string::npos && head && tag == "rows1" && files <= 8;
    for (int k = 0; k < 3 && ok; ++k) {
        char* end = nullptr;
        i.lengths[k] = std::strtod(l[k].c_str(), &end);
        ok = end && *end == '\0';
    }
    std::size_t at = eol + 1;
    for (std::size_t f = 0; f < files && ok; ++f) {
        std::size_t bytes = 0;
        ok = static_cast<bool>(head >> bytes) && bytes <= text.size() - at;
        if (ok) rows.files.push_back(text.substr(at, bytes)), at += bytes;
    }
    if (!ok || at != text.size()) throw ConfigError("an instance's rows from a worker cannot be read (a damaged message)");
    return rows;
}

}  // namespace cdpr::io
