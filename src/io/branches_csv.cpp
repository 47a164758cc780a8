#include "cdpr/io/branches_csv.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace cdpr::io {

namespace {

// Every solution certified, and none straddling a bound (its root may lie outside the searched
// set, and one found by two searches of a slack-cable run is listed once): then the list holds
// exactly the roots in the searched set.
bool exactly_the_roots(const std::vector<model::ReportedSolution>& s) {
    return std::all_of(s.begin(), s.end(), [](const model::ReportedSolution& r) {
        return r.status == solve::SolutionStatus::Certified && r.boundary.empty();
    });
}

bool all_linked(const std::vector<int>& to) {
    return std::all_of(to.begin(), to.end(), [](int j) { return j >= 0; });
}

bool decided(model::Stability s) { return s == model::Stability::Stable || s == model::Stability::Unstable; }

}  // namespace

std::vector<BranchRow> branch_rows(const std::vector<std::vector<model::ReportedSolution>>& solutions,
                                   const std::vector<model::SegmentLinks>& links, const std::vector<bool>& complete,
                                   PathSummary& summary) {
    summary = {};
    summary.segments = links.size();
    std::vector<std::vector<BranchRow>> rows(solutions.size());
    for (std::size_t k = 0; k < solutions.size(); ++k)
        for (std::size_t i = 0; i < solutions[k].size(); ++i) {
            BranchRow r;
            r.instance = k, r.id = i + 1, r.stability = solutions[k][i].stability;
            rows[k].push_back(r);
        }
    for (std::size_t k = 0; k < links.size(); ++k) {
        const model::SegmentLinks& l = links[k];
        // Only then does a missing link tell that the branch leaves the searched set.
        const bool clean = complete[k] && complete[k + 1] && exactly_the_roots(solutions[k]) &&
                           exactly_the_roots(solutions[k + 1]);
        for (std::size_t i = 0; i < l.next.size(); ++i) {
            BranchRow& r = rows[k][i];
            if (l.next[i] >= 0) {
                r.next = std::to_string(l.next[i] + 1);
                r.stays = l.stays.size() > i && l.stays[i] ? "1" : "0";
                ++summary.links;
                summary.links_staying += r.stays == "1";
                const model::Stability after = rows[k + 1][static_cast<std::size_t>(l.next[i])].stability;
                if (decided(r.stability) && decided(after) && after != r.stability) r.change = "stability", ++summary.stability_changes;
            } else {
                r.next = clean && all_linked(l.previous) ? "vanishes" : "unmatched";
            }
        }
        for (std::size_t j = 0; j < l.previous.size(); ++j)
            rows[k + 1][j].previous = l.previous[j] >= 0         ? std::to_string(l.previous[j] + 1)
                                      : clean && all_linked(l.next) ? "appears"
                                                                    : "unmatched";
    }
    std::vector<BranchRow> out;
    for (std::size_t k = 0; k < rows.size(); ++k)
        for (BranchRow& r : rows[k]) {
            const bool continues = k > 0 && !r.previous.empty() && std::isdigit(static_cast<unsigned char>(r.previous[0]));
            r.branch = continues ? rows[k - 1][std::stoul(r.previous) - 1].branch : ++summary.branches;
            summary.appears += r.previous == "appears";
            summary.vanishes += r.next == "vanishes";
            summary.unmatched += (r.previous == "unmatched") + (r.next == "unmatched");
            out.push_back(r);
        }
    return out;
}

void write_branches_csv(std::ostream& out, const std::vector<BranchRow>& rows) {
    out << "instance,id,branch,previous,next,stays,stability,change\n";
    for (const BranchRow& r : rows)
        out << r.instance << ',' << r.id << ',' << r.branch << ',' << r.previous << ',' << r.next << ',' << r.stays << ','
            << model::to_string(r.stability) << ',' << r.change << '\n';
}

}  // namespace cdpr::io
