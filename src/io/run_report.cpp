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

std::optional<std::vector<model::ReportedSolution>> report_search(const Config& config, const ProblemCache& problems,
                                                                  std::size_t k, const std::vector<solve::Solution>& found,
                                                                  const model::LiftStop& stop) {
    std::vector<model::ReportedSolution> reported;
    if (found.empty()) return reported;  // no solutions, no lift (and no problem built)
    // Built again if need be: a large batch keeps a few problems only.
    const std::shared_ptr<const model::DgpProblem> problem = problems.problem(k);
    const std::optional<std::vector<solve::Solution>> lifted =
        stop ? problem->lift_until(found, config.options, stop) : problem->lift(found, config.options);
    if (!lifted) return std::nullopt;
    for (const solve::Solution& s : *lifted) {
        if (stop && stop(0)) return std::nullopt;
        if (std::optional<model::ReportedSolution> rep = problem->report(s)) reported.push_back(*rep);
    }
    return reported;
}

void add_search(const Config& config, std::size_t k, const solve::DriveResult& r,
                const std::vector<model::ReportedSolution>& reported, InstanceReport& into) {
    const std::size_t per = config.problems_per_instance();
    into.solutions.insert(into.solutions.end(), reported.begin(), reported.end());
    InstanceSummary& i = into.summary;
    if (k % per == 0) {
        i.lengths = config.lengths[k / per];
        i.status = status_name(r.stopped_by);
    } else if (r.stopped_by != solve::StopReason::None && i.status == "complete") {
        i.status = status_name(r.stopped_by);
    }
    i.boxes += r.stats.boxes;
    i.pending_boxes += r.pending_count();
}

void finish_instance(const Config& config, std::size_t instance, InstanceReport& into) {
    if (config.problems_per_instance() > 1) merge_border_duplicates(into.solutions);
    sort_by_point(into.solutions);
    InstanceSummary& i = into.summary;
    for (const model::ReportedSolution& s : into.solutions) {
        (s.status == solve::SolutionStatus::Certified ? i.certified : i.uncertain)++;
        if (!s.boundary.empty()) ++i.boundary;
        if (s.verified) ++i.verified;
        ++i.by_taut[static_cast<std::size_t>(s.slack_cable + 1)];
    }
    if (config.slack_cables) {  // closed form: no search, nothing to stop
        into.families = model::one_taut_families(config.instance(instance).instance);
        for (const model::OneTautFamily& f : into.families) i.family_arcs += std::max<std::size_t>(1, f.arcs.size());
    }
}

void add_to_totals(const InstanceSummary& i, RunSummary& summary) {
    summary.certified += i.certified;
    summary.uncertain += i.uncertain;
    summary.boundary += i.boundary;
    summary.verified += i.verified;
    for (std::size_t t = 0; t < 4; ++t) summary.by_taut[t] += i.by_taut[t];
    summary.family_arcs += i.family_arcs;
}

RunReport report_run(const Config& config, const ProblemCache& problems, solve::BatchResult& result,
                     const ReportStop& stop) {
    RunReport out;
    RunSummary& summary = out.summary;
    result.fill();  // nothing is handed over without a stream: every instance from 0 on
    const bool search_complete = result.complete();
    std::uint64_t lift_boxes = 0;      // of the instances lifted so far
    std::uint64_t instance_boxes = 0;  // of the instance being lifted, at its last check
    std::size_t lifting = 0;
    const model::LiftStop stop_lift = [&](std::uint64_t boxes) {
        instance_boxes = std::max(instance_boxes, boxes);  // polled with 0 between solutions too
        if (stop) result.stopped_by = stop(lifting, boxes, lift_boxes + boxes);
        return result.stopped_by != solve::StopReason::None;
    };
    const std::size_t per = config.problems_per_instance();
    out.solutions.resize(config.lengths.size());
    std::vector<InstanceSummary> instances(config.lengths.size());
    InstanceReport current;
    for (std::size_t k = 0; k < problems.size(); ++k) {
        solve::DriveResult& r = result.instances[k];
        lifting = k;
        std::optional<std::vector<model::ReportedSolution>> reported;
        if (!out.report_stopped) {
            instance_boxes = 0;
            // After a complete search the lift obeys `stop`; after a stopped one it is not stoppable.
            reported = report_search(config, problems, k, r.solutions, search_complete ? stop_lift : model::LiftStop{});
            out.report_stopped = !reported;
            lift_boxes += instance_boxes;
        }
        if (out.report_stopped) r.stopped_by = result.stopped_by;  // this search's solutions are not all reported
        add_search(config, k, r, reported.value_or(std::vector<model::ReportedSolution>{}), current);
        if (k % per != per - 1) continue;
        finish_instance(config, k / per, current);  // the instance's last search
        out.solutions[k / per] = std::move(current.solutions);
        instances[k / per] = current.summary;
        if (config.slack_cables) out.families.push_back(std::move(current.families));
        current = {};
    }
    for (const InstanceSummary& i : instances) add_to_totals(i, summary);
    summary.slack_cables = config.slack_cables;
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
    if (config.batch) summary.instance_count = instances.size(), summary.instances = std::move(instances);
    summary.stats = result.stats();
    describe_run(config, problems, result, out.report_stopped, summary);
    return out;
}

void describe_run(const Config& config, const ProblemCache& problems, const solve::BatchResult& result, bool report_stopped,
                  RunSummary& summary) {
    const std::shared_ptr<const model::DgpProblem> first = problems.problem(0);
    summary.status = status_name(result.stopped_by);
    summary.stopped_in = report_stopped ? "report" : "search";
    summary.stopped_by = limit_name(result.stopped_by);
    summary.solve_s = result.solve_s;
    summary.names.assign(model::kUnknownNames.begin(), model::kUnknownNames.end());
    summary.searched_canonical = first->searched_domain();
    summary.requested = first->requested_domain();
    summary.config = config.as_read;
    summary.formulation = model::to_string(config.spec.formulation);
    summary.formulation_chosen_by = config.formulation_chosen_by;
    summary.pending_boxes = result.pending();
}

void write_output_files(const Config& config, const ProblemCache& problems, const RunReport& report,
                        const solve::BatchResult& result, const FileWriter& add) {
    if (config.batch) {
        add("solutions.csv", [&](std::ostream& o) { write_batch_solutions_csv(o, report.solutions, config.lengths); });
        add("instances.csv", [&](std::ostream& o) { write_instances_csv(o, report.summary.instances, config.slack_cables); });
        if (config.trajectory) add("branches.csv", [&](std::ostream& o) { write_branches_csv(o, report.branches); });
    } else {
        add("solutions.csv", [&](std::ostream& o) { write_solutions_csv(o, report.solutions[0]); });
    }
    if (config.slack_cables) {
        std::vector<model::Instance> instances;
        for (std::size_t k = 0; k < config.lengths.size(); ++k) instances.push_back(config.instance(k).instance);
        add("families.csv", [&](std::ostream& o) { write_families_csv(o, report.families, instances, config.batch); });
    }
    write_pending_file(config, problems, result, add);
}

void write_pending_file(const Config& config, const ProblemCache& problems, const solve::BatchResult& result,
                        const FileWriter& add) {
    if (result.complete()) return;
    const std::vector<std::string> names = problems.system(0)->names;
    const BoxesOf boxes = [&](std::size_t k) {  // handed over: none; not begun: its whole domain
        if (k < result.first) return std::vector<interval::Box>{};
        if (k - result.first < result.instances.size() && !result.instances[k - result.first].fresh)
            return result.instances[k - result.first].pending;
        return std::vector{problems.domain(k)};
    };
    const std::size_t n = result.size;
    if (config.slack_cables)
        add("pending.csv", [&](std::ostream& o) { write_sub_problem_pending_csv(o, names, n, boxes, config.batch); });
    else if (config.batch)
        add("pending.csv", [&](std::ostream& o) { write_batch_pending_csv(o, names, n, boxes); });
    else
        add("pending.csv", [&](std::ostream& o) { write_pending_csv(o, names, boxes(0)); });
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
