#include "cdpr/model/one_taut_families.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "cdpr/interval/angles.hpp"
#include "cdpr/interval/fp_state.hpp"

namespace cdpr::model {

using interval::Interval;

namespace {

using IVec = std::array<Interval, 3>;

IVec ivec(const Vec3& v) { return {Interval(v(0)), Interval(v(1)), Interval(v(2))}; }
IVec operator-(const IVec& a, const IVec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
IVec operator+(const IVec& a, const IVec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
IVec operator*(const Interval& s, const IVec& a) { return {s * a[0], s * a[1], s * a[2]}; }
Interval dot(const IVec& a, const IVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
IVec cross(const IVec& a, const IVec& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Interval norm(const IVec& a) { return interval::sqrt(dot(a, a)); }
IVec unit(const IVec& a) { return (Interval(1.0) / norm(a)) * a; }
Interval imin(const Interval& a, const Interval& b) { return {std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi())}; }

// The base frame's axis least aligned with the load (x, y, z on ties).
int least_aligned_axis(const Vec3& load) {
    int m = 0;
    for (int k = 1; k < 3; ++k)
        if (std::fabs(load(k)) < std::fabs(load(m))) m = k;
    return m;
}

// The slack condition of one cable over theta: all of it, none, or one arc.
struct Condition {
    enum Kind { All, None, Arc } kind = All;
    ThetaArc arc;
};

// R cos(theta - beta) <= q (R >= 0). When it cannot be decided at this precision the answer
// that keeps more (all, or an arc rather than none) is taken and `certain` cleared.
Condition slack_condition(const Interval& R, const Interval& beta, const Interval& q, bool& certain) {
    Condition c;
    if (q.lo() >= R.hi()) return c;  // holds for every theta
    if (q.hi() < -R.hi()) return c.kind = Condition::None, c;
    if (!(R.lo() > 0.0)) {  // R may be 0: then 0 <= q decides, and q straddles 0 here or R is tiny
        certain = false;
        return c;
    }
    const Interval x = q / R;
    if (x.hi() >= 1.0) certain = false;   // may hold everywhere (a tangency)
    if (x.lo() <= -1.0) certain = false;  // may hold nowhere
    const Interval alpha = interval::acos(x);
    c.kind = Condition::Arc;
    c.arc.from = beta + alpha;
    c.arc.to = beta + interval::two_pi_enclosure() - alpha;
    return c;
}

// Shifts an arc by a whole number of turns so that `from` starts in [0, 2 pi).
ThetaArc normalised(ThetaArc a) {
    const double turns = std::floor(a.from.mid() / (2 * std::numbers::pi));
    const Interval shift = Interval(turns) * interval::two_pi_enclosure();
    a.from = a.from - shift;
    a.to = a.to - shift;
    return a;
}

// The intersection of two arcs on the circle: at most two arcs. Where it cannot be decided
// whether a piece exists, it is kept and `certain` cleared.
std::vector<ThetaArc> intersect_arcs(ThetaArc a, ThetaArc b, bool& certain) {
    a = normalised(a);
    b = normalised(b);
    const Interval turn = interval::two_pi_enclosure();
    if (b.from.mid() < a.from.mid()) b.from = b.from + turn, b.to = b.to + turn;  // b starts in [a, a + 2 pi)
    std::vector<ThetaArc> out;
    auto piece = [&](const Interval& from, const Interval& to_a, const Interval& to_b, const Interval& start_b,
                     const Interval& end_a) {
        // Exists when start_b < end_a.
        if (start_b.lo() >= end_a.hi()) return;
        if (!(start_b.hi() < end_a.lo())) certain = false;
        ThetaArc p;
        p.from = from;
        p.to = imin(to_a, to_b);
        out.push_back(p);
    };
    piece(b.from, a.to, b.to, b.from, a.to);                          // b's start inside a
    piece(a.from, a.to, b.to - turn, a.from, b.to - turn);            // b wraps round past a's start
    return out;
}

struct Frame {
    Interval Q;      // |load|
    IVec lhat;       // load / |load|
    IVec e1, e2;     // the plane perpendicular to the load, e2 = lhat x e1
};

Frame load_frame(const Vec3& load) {
    Frame f;
    const IVec L = ivec(load);
    f.Q = norm(L);
    f.lhat = (Interval(1.0) / f.Q) * L;
    IVec axis{Interval(0.0), Interval(0.0), Interval(0.0)};
    axis[least_aligned_axis(load)] = Interval(1.0);
    f.e1 = unit(axis - dot(axis, f.lhat) * f.lhat);
    f.e2 = cross(f.lhat, f.e1);
    return f;
}

std::optional<OneTautFamily> family(const Instance& in, int i, bool hanging) {
    const Robot& r = in.robot;
    OneTautFamily f;
    f.cable = i;
    f.hanging = hanging;
    const Frame fr = load_frame(r.load);
    const Interval sigma(hanging ? 1.0 : -1.0);
    const IVec bi = ivec(r.base[i]) + Interval(in.lengths[i]) * fr.lhat;
    if (r.center_of_mass == r.platform[i]) {
        // G' = B_i': every orientation about b_i. (Hanging and inverted coincide: reported once.)
        if (!hanging) return std::nullopt;
        f.free_rotation = true;
        return f;
    }
    const IVec g = ivec(r.center_of_mass) - ivec(r.platform[i]);
    const IVec u = unit(g);
    struct Offset { Interval along, radius; IVec perp; };
    std::array<Offset, 3> off;
    int k0 = -1;
    for (int k = 0; k < 3; ++k) {
        if (k == i) continue;
        const IVec w = ivec(r.platform[k]) - ivec(r.platform[i]);
        off[k].along = dot(w, u);
        off[k].perp = w - off[k].along * u;
        off[k].radius = norm(off[k].perp);
        if (k0 < 0 && off[k].radius.lo() > 0.0) k0 = k;
    }
    if (k0 < 0) {  // both other points on the line at this precision: cannot place the angle
        f.certified = false;
        f.arcs.push_back({Interval(0.0), interval::two_pi_enclosure(), true});
        return f;
    }
    bool all_so_far = true;
    std::vector<ThetaArc> arcs;
    for (int k = 0; k < 3; ++k) {
        if (k == i) continue;
        // delta: the angle from k0's offset to k's about u (platform frame).
        const Interval delta = k == k0 ? Interval(0.0)
                                       : interval::atan2(dot(u, cross(off[k0].perp, off[k].perp)), dot(off[k0].perp, off[k].perp));
        const IVec c = bi - ivec(r.base[k]) + (sigma * off[k].along) * fr.lhat;
        const Interval c1 = dot(c, fr.e1), c2 = dot(c, fr.e2);
        const Interval R = Interval(2.0) * off[k].radius * interval::sqrt(interval::sqr(c1) + interval::sqr(c2));
        const Interval q = interval::sqr(Interval(in.lengths[k])) - (dot(c, c) + interval::sqr(off[k].radius));
        const Interval beta = interval::atan2(c2, c1) - sigma * delta;
        const Condition cond = slack_condition(R, beta, q, f.certified);
        if (cond.kind == Condition::None) return std::nullopt;
        if (cond.kind == Condition::All) continue;
        if (all_so_far) {
            arcs = {cond.arc};
            all_so_far = false;
        } else {
            std::vector<ThetaArc> next;
            for (const ThetaArc& a : arcs)
                for (const ThetaArc& p : intersect_arcs(a, cond.arc, f.certified)) next.push_back(p);
            arcs = next;
        }
    }
    if (all_so_far) arcs = {{Interval(0.0), interval::two_pi_enclosure(), true}};
    if (arcs.empty()) return std::nullopt;
    for (ThetaArc& a : arcs)
        if (!a.full) a = normalised(a);
    f.arcs = arcs;
    return f;
}

}  // namespace

std::vector<OneTautFamily> one_taut_families(const Instance& instance) {
    const interval::ScopedFpState fp;
    std::vector<OneTautFamily> out;
    for (int i = 0; i < 3; ++i)
        for (const bool hanging : {true, false})
            if (std::optional<OneTautFamily> f = family(instance, i, hanging)) out.push_back(*f);
    return out;
}

std::array<Vec3, 3> one_taut_pose(const Instance& in, const OneTautFamily& f, double theta) {
    const Robot& r = in.robot;
    const int i = f.cable;
    const Vec3 lhat = r.load.normalized();
    Vec3 axis = Vec3::Zero();
    axis(least_aligned_axis(r.load)) = 1.0;
    const Vec3 e1 = (axis - axis.dot(lhat) * lhat).normalized(), e2 = lhat.cross(e1);
    const double sigma = f.hanging ? 1.0 : -1.0;
    const Vec3 bi = r.base[i] + in.lengths[i] * lhat;
    std::array<Vec3, 3> b;
    b[i] = bi;
    if (f.free_rotation) {  // any orientation: the platform as given, translated
        for (int k = 0; k < 3; ++k)
            if (k != i) b[k] = bi + (r.platform[k] - r.platform[i]);
        return b;
    }
    const Vec3 u = (r.center_of_mass - r.platform[i]).normalized();
    int k0 = -1;
    Vec3 n1;
    for (int k = 0; k < 3 && k0 < 0; ++k) {
        if (k == i) continue;
        const Vec3 w = r.platform[k] - r.platform[i];
        const Vec3 perp = w - w.dot(u) * u;
        if (perp.norm() > 0.0) k0 = k, n1 = perp.normalized();
    }
    const Vec3 d = std::cos(theta) * e1 + std::sin(theta) * e2, t = sigma * lhat;
    Eigen::Matrix3d from, to;
    from << u, n1, u.cross(n1);
    to << t, d, t.cross(d);
    const Eigen::Matrix3d R = to * from.transpose();
    for (int k = 0; k < 3; ++k)
        if (k != i) b[k] = bi + R * (r.platform[k] - r.platform[i]);
    return b;
}

}  // namespace cdpr::model
