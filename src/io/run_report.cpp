#include "cdpr/io/run_report.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

#include "cdpr/io/families_csv.hpp"
#include "cdpr/io/pending_csv.hpp"
#include "cdpr/io/provenance.hpp"
#include "cdpr/io/shortest_number.hpp"
#include "cdpr/io/solutions_csv.hpp"

namespace cdpr::io {

const char* status_name(solve::StopReason r) {
    return r == solve::StopReason::None ? "complete" : r == solve::StopReason::Interrupted ? "interrupted" : "incomplete";
}

namespace {

// An equilibrium on the border of two taut sets (a taut cable with tension 0, exactly at its
// length) is found by both searches, each reporting it with its boundary flag (tau3>=0 by the
// all-taut one, slack3>=0 by the one with cable 3 slack; or two two-taut searches with a
// tension 0 each): where two such flagged solutions of different searches have enclosures that
// meet in every coordinate, it is reported once, as the first found (the all-taut search's
// first; a certified one before an uncertain one), with both flags. Solutions without a flag
// are never merged.
void merge_border_duplicates(std::vector<model::ReportedSolution>& solutions) {
    std::vector<model::ReportedSolution> kept;
    for (model::ReportedSolution& s : solutions) {
        bool merged = false;
        for (model::ReportedSolution& k : kept) {
            if (s.boundary.empty() || k.boundary.empty() || s.slack_cable == k.slack_cable) continue;
            bool meet = true;
            for (int i = 0; i < model::kUnknowns && meet; ++i)
                meet = !interval::intersect(s.enclosure[i], k.enclosure[i]).is_empty();
            if (!meet) continue;
            std::string flags = k.boundary + ";" + s.boundary;
            if (s.status == solve::SolutionStatus::Certified && k.status != solve::SolutionStatus::Certified) k = s;
            k.boundary = std::move(flags);
            merged = true;
            break;
        }
        if (!merged) kept.push_back(std::move(s));
    }
    solutions = std::move(kept);
}

const char* limit_name(solve::StopReason r) {
    return r == solve::StopReason::MaxTime ? "max_time" : r == solve::StopReason::MaxBoxes ? "max_boxes" : "";
}

}  // namespace

RunReport report_run(const Config& config, const ProblemCache& problems, solve::BatchResult& result,
                     const ReportStop& stop) {
    RunReport out;
    RunSummary& summary = out.summary;
    const bool search_complete = result.complete();
    std::uint64_t lift_boxes = 0;      // of the instances lifted so far
    std::uint64_t instance_boxes = 0;  // of the instance being lifted, at its last check
    std::size_t lifting = 0;
    const model::LiftStop stop_lift = [&](std::uint64_t boxes) {
        instance_boxes = boxes;
        if (stop) result.stopped_by = stop(lifting, boxes, lift_boxes + boxes);
        return result.stopped_by != solve::StopReason::None;
    };
    const std::size_t per = config.problems_per_instance();
    out.solutions.resize(config.lengths.size());
    std::vector<InstanceSummary> instances(config.lengths.size());
    for (std::size_t k = 0; k < problems.size(); ++k) {
        solve::DriveResult& r = result.instances[k];
        std::vector<model::ReportedSolution> reported;
        lifting = k;
        std::optional<std::vector<solve::Solution>> lifted;
        // Built again if need be (a large batch keeps a few problems only); no solutions, no lift.
        std::shared_ptr<const model::DgpProblem> problem;
        if (!out.report_stopped && !r.solutions.empty()) problem = problems.problem(k);
        if (!out.report_stopped) {
            instance_boxes = 0;
            lifted = r.solutions.empty() ? std::vector<solve::Solution>{}
                     : search_complete   ? problem->lift_until(r.solutions, config.options, stop_lift)
                                         : problem->lift(r.solutions, config.options);
            out.report_stopped = !lifted;
            lift_boxes += instance_boxes;
        }
        for (std::size_t j = 0; !out.report_stopped && j < lifted->size(); ++j) {
            if (search_complete && stop_lift(0)) out.report_stopped = true;
            else if (std::optional<model::ReportedSolution> rep = problem->report((*lifted)[j]))
                reported.push_back(*rep);
        }
        if (out.report_stopped) {  // this search's solutions are not all reported
            r.stopped_by = result.stopped_by;
            reported.clear();
        }
        // Instance k / per gathers its searches (one, or four with slack cables).
        std::vector<model::ReportedSolution>& all = out.solutions[k / per];
        all.insert(all.end(), reported.begin(), reported.end());
        InstanceSummary& i = instances[k / per];
        if (k % per == 0) {
            i.lengths = config.lengths[k / per];
            i.status = status_name(r.stopped_by);
        } else if (r.stopped_by != solve::StopReason::None && i.status == "complete") {
            i.status = status_name(r.stopped_by);
        }
        i.boxes += r.stats.boxes;
        i.pending_boxes += r.pending_count();
        if (k % per != per - 1) continue;
        // The instance's last search: its solutions, border duplicates merged, counted.
        if (per > 1) merge_border_duplicates(all);
        sort_by_point(all);
        for (const model::ReportedSolution& s : all) {
            (s.status == solve::SolutionStatus::Certified ? i.certified : i.uncertain)++;
            if (!s.boundary.empty()) ++i.boundary;
            if (s.verified) ++i.verified;
            ++i.by_taut[static_cast<std::size_t>(s.slack_cable + 1)];
        }
    }
    for (const InstanceSummary& i : instances) {
        summary.certified += i.certified;
        summary.uncertain += i.uncertain;
        summary.boundary += i.boundary;
        summary.verified += i.verified;
        for (std::size_t t = 0; t < 4; ++t) summary.by_taut[t] += i.by_taut[t];
    }
    summary.slack_cables = config.slack_cables;
    if (config.slack_cables) {  // closed form: no search, nothing to stop
        for (std::size_t k = 0; k < config.lengths.size(); ++k) {
            out.families.push_back(model::one_taut_families(config.instance(k).instance));
            std::size_t arcs = 0;
            for (const model::OneTautFamily& f : out.families.back()) arcs += std::max<std::size_t>(1, f.arcs.size());
            instances[k].family_arcs = arcs;
            summary.family_arcs += arcs;
        }
    }
    if (config.trajectory) {  // links between consecutive instances, where both were reported
        std::vector<model::SegmentLinks> links;
        std::vector<bool> complete;
        for (const InstanceSummary& i : instances) complete.push_back(i.status == "complete");
        // The searched set as every instance has it: the tension bounds and the user's pose bounds
        // (the default pose bounds, the spheres' boxes, hold every root: no bound there).
        interval::Box searched = problems.problem(0)->requested_domain();
        for (int i = 0; i < 9; ++i)
            searched[i] = config.spec.domain[i].value_or(interval::Interval::entire());
        for (std::size_t k = 0; k + 1 < out.solutions.size(); ++k)
            links.push_back(model::link_segment(config.instance(k).instance, out.solutions[k],
                                                config.instance(k + 1).instance, out.solutions[k + 1], searched));
        out.branches = branch_rows(out.solutions, links, complete, summary.path);
        summary.trajectory = true;
    }
    if (config.batch) summary.instances = instances;
    const std::shared_ptr<const model::DgpProblem> first = problems.problem(0);
    summary.status = status_name(result.stopped_by);
    summary.stopped_in = out.report_stopped ? "report" : "search";
    summary.stopped_by = limit_name(result.stopped_by);
    summary.stats = result.stats();
    summary.solve_s = result.solve_s;
    summary.names.assign(model::kUnknownNames.begin(), model::kUnknownNames.end());
    summary.searched_canonical = first->searched_domain();
    summary.requested = first->requested_domain();
    summary.config = config.as_read;
    summary.formulation = model::to_string(config.spec.formulation);
    summary.formulation_chosen_by = config.formulation_chosen_by;
    summary.pending_boxes = result.pending();
    return out;
}

void write_output_files(const Config& config, const ProblemCache& problems, const RunReport& report,
                        const solve::BatchResult& result, const FileWriter& add) {
    const std::vector<std::string> names = problems.system(0)->names;
    std::vector<std::vector<interval::Box>> pending;  // a search not begun: its whole domain
    if (!result.complete())
        for (std::size_t k = 0; k < result.instances.size(); ++k)
            pending.push_back(result.instances[k].fresh ? std::vector{problems.domain(k)} : result.instances[k].pending);
    if (config.slack_cables) {
        if (config.batch) {
            add("solutions.csv", [&](std::ostream& o) { write_batch_solutions_csv(o, report.solutions, config.lengths); });
            add("instances.csv", [&](std::ostream& o) { write_instances_csv(o, report.summary.instances, true); });
            if (config.trajectory) add("branches.csv", [&](std::ostream& o) { write_branches_csv(o, report.branches); });
        } else {
            add("solutions.csv", [&](std::ostream& o) { write_solutions_csv(o, report.solutions[0]); });
        }
        std::vector<model::Instance> instances;
        for (std::size_t k = 0; k < config.lengths.size(); ++k) instances.push_back(config.instance(k).instance);
        add("families.csv", [&](std::ostream& o) { write_families_csv(o, report.families, instances, config.batch); });
        if (!result.complete())
            add("pending.csv", [&](std::ostream& o) { write_sub_problem_pending_csv(o, names, pending, config.batch); });
    } else if (config.batch) {
        add("solutions.csv", [&](std::ostream& o) { write_batch_solutions_csv(o, report.solutions, config.lengths); });
        add("instances.csv", [&](std::ostream& o) { write_instances_csv(o, report.summary.instances); });
        if (config.trajectory) add("branches.csv", [&](std::ostream& o) { write_branches_csv(o, report.branches); });
        if (!result.complete())
            add("pending.csv", [&](std::ostream& o) { write_batch_pending_csv(o, names, pending); });
    } else {
        add("solutions.csv", [&](std::ostream& o) { write_solutions_csv(o, report.solutions[0]); });
        if (!result.complete())
            add("pending.csv", [&](std::ostream& o) { write_pending_csv(o, names, pending[0]); });
    }
}

std::vector<std::pair<std::string, std::string>> output_files(const Config& config, const ProblemCache& problems,
                                                              const RunReport& report, const solve::BatchResult& result) {
    std::vector<std::pair<std::string, std::string>> files;
    write_output_files(config, problems, report, result, [&](const std::string& name, const std::function<void(std::ostream&)>& body) {
        std::ostringstream o;
        body(o);
        files.emplace_back(name, o.str());
    });
    return files;
}

std::string summary_text(const RunSummary& summary) { return summary_json(summary, provenance()).dump(2) + '\n'; }

}  // namespace cdpr::io
