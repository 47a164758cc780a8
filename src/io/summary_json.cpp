#include "cdpr/io/summary_json.hpp"

namespace cdpr::io {

namespace {

nlohmann::ordered_json box_json(const std::vector<std::string>& names, const interval::Box& box) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < box.size() && i < names.size(); ++i)
        out[names[i]] = nlohmann::ordered_json::array({box[i].lo(), box[i].hi()});
    return out;
}

}  // namespace

nlohmann::ordered_json summary_json(const RunSummary& run, const nlohmann::ordered_json& provenance) {
    nlohmann::ordered_json j;
    j["schema"] = kSummarySchema;
    j["status"] = run.status;
    j["counts"] = {{"solutions", run.certified + run.uncertain},
                   {"certified", run.certified},
                   {"uncertain", run.uncertain}};
    j["stats"] = {{"boxes", run.stats.boxes},
                  {"bisections", run.stats.bisections},
                  {"contractions", run.stats.contractions},
                  {"newton_steps", run.stats.newton_steps},
                  {"discarded", run.stats.discarded}};
    j["time"] = {{"total_s", run.total_s}, {"solve_s", run.solve_s}};
    j["domain"] = {{"searched_canonical", box_json(run.names, run.searched_canonical)},
                   {"requested", box_json(run.names, run.requested)}};
    if (run.status != "complete")
        j["pending"] = {{"boxes", run.pending_boxes}, {"file", "pending.csv"}, {"stopped_by", run.stopped_by}};
    j["config"] = run.config;
    j["provenance"] = provenance;
    return j;
}

}  // namespace cdpr::io
