#pragma once
// A box: one interval per unknown. Fixed capacity (kMaxDim) so that boxes are trivially
// copyable values: pushing one on the search stack or into an MPI message allocates nothing.
#include <array>
#include <cassert>
#include <cstddef>
#include <utility>

#include "cdpr/interval/interval.hpp"

namespace cdpr::interval {

inline constexpr std::size_t kMaxDim = 16;

class Box {
public:
    Box() = default;
    explicit Box(std::size_t n) : n_(n) { assert(n <= kMaxDim); }

    std::size_t size() const { return n_; }
    Interval& operator[](std::size_t i) { return v_[i]; }
    const Interval& operator[](std::size_t i) const { return v_[i]; }
    const Interval* begin() const { return v_.data(); }
    const Interval* end() const { return v_.data() + n_; }

    bool is_empty() const {
        for (std::size_t i = 0; i < n_; ++i)
            if (v_[i].is_empty()) return true;
        return false;
    }
    // Every bound finite (a search without a tension cap starts with unbounded tensions).
    bool bounded() const {
        for (std::size_t i = 0; i < n_; ++i)
            if (!std::isfinite(v_[i].lo()) || !std::isfinite(v_[i].hi())) return false;
        return true;
    }
    double max_width() const {
        double w = 0.0;
        for (std::size_t i = 0; i < n_; ++i) w = std::max(w, v_[i].width());
        return w;
    }
    std::size_t widest() const {
        std::size_t k = 0;
        for (std::size_t i = 1; i < n_; ++i)
            if (v_[i].width() > v_[k].width()) k = i;
        return k;
    }
    template <class Point>
    void midpoint(Point& m) const {
        for (std::size_t i = 0; i < n_; ++i) m[i] = v_[i].mid();
    }
    template <class Point>
    bool contains(const Point& p) const {
        for (std::size_t i = 0; i < n_; ++i)
            if (!v_[i].contains(p[i])) return false;
        return true;
    }
    bool subset_of(const Box& outer) const {
        for (std::size_t i = 0; i < n_; ++i)
            if (!v_[i].subset_of(outer[i])) return false;
        return true;
    }
    bool intersects(const Box& other) const {
        for (std::size_t i = 0; i < n_; ++i)
            if (intersect(v_[i], other[i]).is_empty()) return false;
        return true;
    }
    // Whether variable k can be split: its midpoint lies strictly inside (not so for an
    // interval a few ulps wide, or one with an infinite bound the midpoint rounds to).
    bool splittable(std::size_t k) const {
        const double m = v_[k].mid();
        return v_[k].lo() < m && m < v_[k].hi() && std::isfinite(m);
    }
    // Splits variable k at its midpoint: {lower half, upper half}, sharing the midpoint.
    std::pair<Box, Box> bisect(std::size_t k) const {
        std::pair<Box, Box> halves{*this, *this};
        const double m = v_[k].mid();
        halves.first[k] = {v_[k].lo(), m};
        halves.second[k] = {m, v_[k].hi()};
        return halves;
    }

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & n_;
        for (std::size_t i = 0; i < n_; ++i) {
            double lo = v_[i].lo(), hi = v_[i].hi();
            ar & lo & hi;
            v_[i] = {lo, hi};
        }
    }

private:
    std::size_t n_ = 0;
    std::array<Interval, kMaxDim> v_{};
};

inline Box intersect(const Box& a, const Box& b) {
    Box r(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) r[i] = intersect(a[i], b[i]);
    return r;
}
inline Box hull(const Box& a, const Box& b) {
    Box r(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) r[i] = hull(a[i], b[i]);
    return r;
}

}  // namespace cdpr::interval
