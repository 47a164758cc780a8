#include "cdpr/io/summary_json.hpp"

#include "cdpr/io/solutions_csv.hpp"

namespace cdpr::io {

namespace {

nlohmann::ordered_json box_json(const std::vector<std::string>& names, const interval::Box& box) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < box.size() && i < names.size(); ++i)
        out[names[i]] = nlohmann::ordered_json::array({box[i].lo(), box[i].hi()});
    return out;
}

// {"123": n, "23": n, "13": n, "12": n}
nlohmann::ordered_json taut_counts(const std::array<std::size_t, 4>& by_taut) {
    nlohmann::ordered_json t;
    for (std::size_t k = 0; k < 4; ++k) t[kTautSets[k]] = by_taut[k];
    return t;
}

}  // namespace

nlohmann::ordered_json summary_json(const RunSummary& run, const nlohmann::ordered_json& provenance) {
    nlohmann::ordered_json j;
    j["schema"] = kSummarySchema;
    j["csv_schema"] = kSolutionsCsvSchema;
    j["status"] = run.status;
    j["counts"] = {{"solutions", run.certified + run.uncertain},
                   {"certified", run.certified},
                   {"uncertain", run.uncertain},
                   {"boundary", run.boundary},
                   {"verified", run.verified}};
    if (run.slack_cables) {
        j["counts"]["taut"] = taut_counts(run.by_taut);
        j["counts"]["family_arcs"] = run.family_arcs;
    }
    j["stats"] = {{"boxes", run.stats.boxes},
                  {"bisections", run.stats.bisections},
                  {"contractions", run.stats.contractions},
                  {"newton_steps", run.stats.newton_steps},
                  {"discarded", run.stats.discarded},
                  {"discarded_beyond_cap", run.stats.beyond_cap}};
    j["formulation"] = {{"used", run.formulation}, {"chosen_by", run.formulation_chosen_by}};
    j["time"] = {{"total_s", run.total_s}, {"solve_s", run.solve_s}};
    if (run.max_rss_kb > 0) j["memory"] = {{"max_rss_mb", static_cast<double>(run.max_rss_kb) / 1024.0}};
    j["domain"] = {{"searched_canonical", box_json(run.names, run.searched_canonical)},
                   {"requested", box_json(run.names, run.requested)}};
    if (run.status != "complete")
        j["pending"] = {{"boxes", run.pending_boxes},
                        {"file", "pending.csv"},
                        {"stopped_by", run.stopped_by},
                        {"stopped_in", run.stopped_in}};
    j["checkpoint"] = {{"file", run.checkpoint},
                       {"writes", run.checkpoint_writes},
                       {"bytes", run.checkpoint_bytes},
                       {"write_s", run.checkpoint_s},
                       {"resumed_from", run.resumed_from.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(run.resumed_from)}};
    if (!run.ranks.empty()) {
        nlohmann::ordered_json ranks = nlohmann::ordered_json::array();
        for (const parallel::RankStats& r : run.ranks)
            ranks.push_back({{"rank", r.rank},
                             {"role", r.rank == 0 ? "master" : "worker"},
                             {"jobs", r.jobs},
                             {"boxes", r.boxes},
                             {"busy_s", r.busy_s},
                             {"idle_s", r.idle_s},
                             {"cpu_s", r.cpu_s},
                             {"messages_sent", r.messages_sent},
                             {"bytes_sent", r.bytes_sent},
                             {"max_rss_mb", static_cast<double>(r.max_rss_kb) / 1024.0}});
        j["parallel"] = {{"ranks_total", run.ranks.size()},
                         {"bisections_per_job", run.parallel.bisections_per_job},
                         {"boxes_per_worker", run.parallel.boxes_per_worker},
                         {"trace", run.parallel.trace ? nlohmann::ordered_json("trace.csv") : nlohmann::ordered_json()},
                         {"master_s_per_job", run.master_s_per_job},
                         {"ranks", ranks}};
    }
    if (run.instance_count > 0 && run.instances.size() < run.instance_count) {
        j["instances"] = {{"count", run.instance_count}, {"file", "instances.csv"}};
    } else if (!run.instances.empty()) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (std::size_t k = 0; k < run.instances.size(); ++k) {
            const InstanceSummary& i = run.instances[k];
            list.push_back({{"instance", k},
                            {"lengths", i.lengths},
                            {"status", i.status},
                            {"solutions", i.certified + i.uncertain},
                            {"certified", i.certified},
                            {"uncertain", i.uncertain},
                            {"boundary", i.boundary},
                            {"verified", i.verified},
                            {"boxes", i.boxes},
                            {"pending_boxes", i.pending_boxes}});
            if (run.slack_cables) {
                list.back()["taut"] = taut_counts(i.by_taut);
                list.back()["family_arcs"] = i.family_arcs;
            }
        }
        j["instances"] = {{"count", run.instances.size()}, {"file", "instances.csv"}, {"list", list}};
    }
    if (run.trajectory)
        j["path"] = {{"file", "branches.csv"},
                     {"segments", run.path.segments},
                     {"links", run.path.links},
                     {"links_staying", run.path.links_staying},
                     {"branches", run.path.branches},
                     {"appears", run.path.appears},
                     {"vanishes", run.path.vanishes},
                     {"unmatched", run.path.unmatched},
                     {"stability_changes", run.path.stability_changes}};
    j["config"] = run.config;
    j["provenance"] = provenance;
    return j;
}

void write_instances_csv(std::ostream& out, const std::vector<InstanceSummary>& instances, bool slack_cables) {
    write_instances_header(out, slack_cables);
    for (std::size_t k = 0; k < instances.size(); ++k) write_instance_row(out, k, instances[k], slack_cables);
}

void write_instances_header(std::ostream& out, bool slack_cables) {
    out << "instance,rho1,rho2,rho3,status,solutions,certified,uncertain,boxes,pending_boxes";
    if (slack_cables)
        for (const char* t : kTautSets) out << ",taut" << t;
    out << '\n';
}

void write_instance_row(std::ostream& out, std::size_t k, const InstanceSummary& i, bool slack_cables) {
    out << k << ',' << csv_number(i.lengths[0]) << ',' << csv_number(i.lengths[1]) << ',' << csv_number(i.lengths[2]) << ','
        << i.status << ',' << i.certified + i.uncertain << ',' << i.certified << ',' << i.uncertain << ',' << i.boxes << ','
        << i.pending_boxes;
    if (slack_cables)
        for (std::size_t n : i.by_taut) out << ',' << n;
    out << '\n';
}

}  // namespace cdpr::io
