#include "cdpr/solve/solution_set.hpp"

#include <algorithm>

namespace cdpr::solve {

using interval::Box;

namespace {
bool same_certified(const Solution& a, const Solution& b) {
    return a.enclosure.subset_of(b.unique_region) || b.enclosure.subset_of(a.unique_region);
}
}  // namespace

void SolutionSet::add(const Solution& s) {
    if (s.status == SolutionStatus::Certified) {
        for (Solution& t : certified_) {
            if (!same_certified(s, t)) continue;
            if (s.enclosure.max_width() < t.enclosure.max_width()) {
                // t's region may be the wider, but it must hold s's enclosure too.
                const bool take_t = t.unique_region.max_width() > s.unique_region.max_width() && s.enclosure.subset_of(t.unique_region);
                const Box wider = take_t ? t.unique_region : s.unique_region;
                t = s;
                t.unique_region = wider;
            }
            return;
        }
        std::erase_if(uncertain_, [&](const Solution& u) { return u.enclosure.subset_of(s.unique_region); });
        certified_.push_back(s);
        return;
    }
    if (covers(s.enclosure)) return;
    Solution merged = s;
    for (bool again = true; again;) {
        again = false;
        for (auto it = uncertain_.begin(); it != uncertain_.end(); ++it) {
            if (!it->enclosure.intersects(merged.enclosure)) continue;
            merged.enclosure = interval::hull(merged.enclosure, it->enclosure);
            merged.residual = std::max(merged.residual, it->residual);
            uncertain_.erase(it);
            again = true;
            break;
        }
    }
    merged.unique_region = merged.enclosure;
    merged.point.resize(merged.enclosure.size());
    merged.enclosure.midpoint(merged.point);
    uncertain_.push_back(merged);
}

bool SolutionSet::covers(const Box& box) const {
    return std::any_of(certified_.begin(), certified_.end(),
                       [&](const Solution& c) { return box.subset_of(c.unique_region); });
}

std::vector<Solution> SolutionSet::sorted() const {
    std::vector<Solution> all = certified_;
    all.insert(all.end(), uncertain_.begin(), uncertain_.end());
    std::sort(all.begin(), all.end(), [](const Solution& a, const Solution& b) { return a.point < b.point; });
    return all;
}

std::vector<Solution> merge_duplicate_roots(std::vector<Solution> sorted,
                                            const std::function<bool(const Box&)>& proves_unique) {
    auto certified = [](const Solution& s) { return s.status == SolutionStatus::Certified; };
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (!certified(sorted[i])) continue;
        for (std::size_t j = i + 1; j < sorted.size();) {
            Solution& a = sorted[i];
            const Solution& b = sorted[j];
            if (!certified(b) || !a.enclosure.intersects(b.enclosure)) {
                ++j;
                continue;
            }
            const Box hull = interval::hull(a.enclosure, b.enclosure);
            if (!proves_unique(hull)) {
                ++j;
                continue;
            }
            Box widest = hull;
            if (a.unique_region.max_width() > widest.max_width()) widest = a.unique_region;
            if (b.unique_region.max_width() > widest.max_width()) widest = b.unique_region;
            if (b.enclosure.max_width() < a.enclosure.max_width()) {
                a.point = b.point;
                a.residual = b.residual;
            }
            a.enclosure = interval::intersect(a.enclosure, b.enclosure);
            for (std::size_t k = 0; k < a.point.size(); ++k)
                a.point[k] = std::clamp(a.point[k], a.enclosure[k].lo(), a.enclosure[k].hi());
            a.unique_region = widest;
            sorted.erase(sorted.begin() + static_cast<long>(j));
            j = i + 1;  // the narrower enclosure may now meet others differently: look again
        }
    }
    std::sort(sorted.begin(), sorted.end(), [](const Solution& a, const Solution& b) { return a.point < b.point; });
    return sorted;
}

const char* to_string(SolutionStatus s) { return s == SolutionStatus::Certified ? "certified" : "uncertain"; }

}  // namespace cdpr::solve
