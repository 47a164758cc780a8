// IEEE 1788 test vectors (ITF1788, see tests/data/itf1788/README.md) for the interval core.
//
// The ITL files are parsed at run time. For every kept case our result must contain the
// tightest result the file expects, and an expected empty result must be empty here too. How
// much wider ours is gets measured in ulps per bound and printed (run the binary to see it).
//
// Mapping of the ITL operations onto the core:
//   add sub mul div sqr sqrt neg   -> + - * / sqr sqrt unary -
//   sqrRevBin c x                  -> project_sqr(c, x)        hull{x in x : x^2 in c}
//   sqrRev c                       -> project_sqr(c, entire)   (ITL: sqrRevBin with x = entire)
//   mulRevTen b c x                -> project_mul(c, x, b)     hull{x in x : exists b in b, x*b in c}
//   mulRev b c                     -> project_mul(c, entire, b)
//   mulRevToPair b c               -> div_extended(c, b)       the two pieces of c / b
// The unary reverse forms pass the implicit x = entire.
//
// Statements with an empty or unbounded input are run like the others (counted in the table as
// 'unb'): the solver itself only builds bounded, non-empty intervals, but the core must stay
// sound for an overflowed bound or an empty operand. None may be skipped ('skip:unb' must be 0).
// Skipped (counted): decorated literals, and `/` of a non-empty interval by one containing 0,
// which is documented to give the whole line here.
//
// As an extra check the forward vectors also drive the projections: for z = op(x, y) with z the
// expected tightest result, every (x, y) satisfies the relation, so project_op(z, x, y) must
// leave x and y unchanged.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cdpr/interval/extended_division.hpp"
#include "cdpr/interval/interval.hpp"
#include "cdpr/interval/projections.hpp"

using cdpr::interval::Interval;
namespace ci = cdpr::interval;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// From this magnitude up, one ulp is >= 2^-1022, so the absolute term of down()/up() adds at
// most one ulp and the widening is the relative term's (|r|*2^-51: 2 to 4 ulps). Below it the
// absolute term dominates: up to 2^52 ulps for an exact 0 or subnormal bound.
constexpr double kRelativeRegime = 0x1p-969;

// ---------------------------------------------------------------------------------------------
// ITL parsing

struct Literal {
    Interval value = Interval::empty();
    bool decorated = false;  // `[..]_com`, `[nai]`, ...
};

struct Case {
    std::string where;  // file:line testcase
    std::string text;   // the statement as written
    std::string op;
    std::vector<Literal> in, out;
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

bool parse_number(const std::string& tok, double& out) {
    const std::string t = trim(tok);
    if (t == "infinity" || t == "+infinity") { out = kInf; return true; }
    if (t == "-infinity") { out = -kInf; return true; }
    if (t.empty()) return false;
    // Decimal literals are read with round-to-nearest, as the generators of these files did
    // (libieeep1788's C++ tests and ITF1788's back ends pass them as double literals); hex
    // literals here are all exact.
    char* end = nullptr;
    out = std::strtod(t.c_str(), &end);
    return end == t.c_str() + t.size() && !std::isnan(out);
}

// Parses one `[...]` literal (with an optional `_dec` suffix) starting at s[pos]; advances pos.
bool parse_literal(const std::string& s, std::size_t& pos, Literal& lit, std::string& err) {
    const auto close = s.find(']', pos);
    if (s[pos] != '[' || close == std::string::npos) { err = "expected [..]"; return false; }
    const std::string body = trim(s.substr(pos + 1, close - pos - 1));
    pos = close + 1;
    if (pos < s.size() && s[pos] == '_') {  // decoration: _com, _dac, _def, _trv, _ill
        lit.decorated = true;
        while (pos < s.size() && (std::isalnum((unsigned char)s[pos]) || s[pos] == '_')) ++pos;
    }
    if (body == "empty") { lit.value = Interval::empty(); return true; }
    if (body == "entire") { lit.value = Interval::entire(); return true; }
    if (body == "nai") { lit.decorated = true; lit.value = Interval::empty(); return true; }
    const auto comma = body.find(',');
    double lo = 0, hi = 0;
    if (comma == std::string::npos) {  // point literal [x]
        if (!parse_number(body, lo)) { err = "bad number '" + body + "'"; return false; }
        hi = lo;
    } else if (!parse_number(body.substr(0, comma), lo) ||
               !parse_number(body.substr(comma + 1), hi)) {
        err = "bad bounds '" + body + "'";
        return false;
    }
    if (!(lo <= hi) || lo == kInf || hi == -kInf) { err = "invalid interval '" + body + "'"; return false; }
    lit.value = Interval(lo == 0.0 ? 0.0 : lo, hi == 0.0 ? 0.0 : hi);  // -0 -> +0
    return true;
}

// One statement `op lit lit ... = lit [lit];`.
bool parse_statement(const std::string& stmt, Case& c, std::string& err) {
    std::size_t pos = 0;
    auto skip_ws = [&] { while (pos < stmt.size() && std::isspace((unsigned char)stmt[pos])) ++pos; };
    skip_ws();
    const std::size_t op_begin = pos;
    while (pos < stmt.size() && (std::isalnum((unsigned char)stmt[pos]) || stmt[pos] == '_')) ++pos;
    c.op = stmt.substr(op_begin, pos - op_begin);
    if (c.op.empty()) { err = "no operation name"; return false; }
    bool after_eq = false;
    for (;;) {
        skip_ws();
        if (pos >= stmt.size()) break;
        if (stmt[pos] == '=') {
            if (after_eq) { err = "two '='"; return false; }
            after_eq = true;
            ++pos;
            continue;
        }
        Literal lit;
        if (!parse_literal(stmt, pos, lit, err)) return false;
        (after_eq ? c.out : c.in).push_back(lit);
    }
    if (!after_eq || c.in.empty() || c.out.empty()) { err = "expected 'op args = result'"; return false; }
    return true;
}

struct ParsedFile {
    bool found = false;
    std::vector<Case> cases;
    std::vector<std::string> errors;
};

ParsedFile parse_itl(const std::string& path, const std::string& label) {
    ParsedFile pf;
    std::ifstream in(path);
    if (!in) return pf;
    pf.found = true;
    std::stringstream ss;
    ss << in.rdbuf();
    std::string src = ss.str();

    // Blank out comments (keeping newlines, for line numbers).
    for (std::size_t i = 0; i + 1 < src.size(); ++i) {
        if (src[i] == '/' && src[i + 1] == '*') {
            const auto e = src.find("*/", i + 2);
            const std::size_t stop = e == std::string::npos ? src.size() : e + 2;
            for (std::size_t k = i; k < stop; ++k)
                if (src[k] != '\n') src[k] = ' ';
            i = stop - 1;
        } else if (src[i] == '/' && src[i + 1] == '/') {
            for (; i < src.size() && src[i] != '\n'; ++i) src[i] = ' ';
        }
    }
    auto line_of = [&](std::size_t p) { return 1 + std::count(src.begin(), src.begin() + p, '\n'); };

    std::size_t pos = 0;
    for (;;) {
        const auto t = src.find_first_not_of(" \t\r\n", pos);
        if (t == std::string::npos) break;
        if (src.compare(t, 8, "testcase") != 0) {
            pf.errors.push_back(label + ":" + std::to_string(line_of(t)) + ": expected 'testcase'");
            break;
        }
        const auto open = src.find('{', t);
        const auto close = open == std::string::npos ? open : src.find('}', open);
        if (close == std::string::npos) {
            pf.errors.push_back(label + ":" + std::to_string(line_of(t)) + ": unterminated testcase");
            break;
        }
        const std::string name = trim(src.substr(t + 8, open - t - 8));
        std::size_t s = open + 1;
        for (;;) {
            const auto semi = src.find(';', s);
            if (semi == std::string::npos || semi > close) {
                if (!trim(src.substr(s, close - s)).empty())
                    pf.errors.push_back(label + ":" + std::to_string(line_of(s)) + ": missing ';'");
                break;
            }
            const std::string stmt = src.substr(s, semi - s);
            const std::size_t first = s + stmt.find_first_not_of(" \t\r\n");
            Case c;
            c.where = label + ":" + std::to_string(line_of(first)) + " " + name;
            c.text = trim(stmt);
            std::string err;
            if (parse_statement(stmt, c, err))
                pf.cases.push_back(std::move(c));
            else
                pf.errors.push_back(c.where + ": " + err + " in '" + trim(stmt) + "'");
            s = semi + 1;
        }
        pos = close + 1;
    }
    return pf;
}

// ---------------------------------------------------------------------------------------------
// Widening in ulps

// A monotone map of doubles to integers, one step per representable number (-0 and +0 share 0).
std::int64_t ordered(double x) {
    if (x == 0.0) return 0;
    std::int64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b < 0 ? -(b & INT64_MAX) : b;
}
// Number of doubles from a up to b (b >= a); exact up to 2^64.
double ulps_between(double a, double b) {
    return (double)((std::uint64_t)ordered(b) - (std::uint64_t)ordered(a));
}

struct OpStats {
    int checked = 0;
    int skipped_decorated = 0, skipped_unbounded = 0, skipped_documented = 0;
    int unbounded_checked = 0;        // checked cases with an empty or unbounded input
    std::vector<double> widen;        // ulps, one per non-empty expected bound
    std::vector<double> widen_rel;    // bounds in the relative regime (see kRelativeRegime)
    int empty_expected = 0;           // checked cases whose expected result (or a piece) is empty
    int projection_checked = 0;
};

std::string show(const Interval& x) {
    if (x.is_empty()) return "[empty]";
    std::ostringstream os;
    os << std::hexfloat << '[' << x.lo() << ", " << x.hi() << ']';
    return os.str();
}

bool bounded_nonempty(const Interval& x) {
    return !x.is_empty() && std::isfinite(x.lo()) && std::isfinite(x.hi());
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double maximum(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

// Checks `ours` against `expected`; on success records the widening of both bounds.
bool contains_expected(const Interval& ours, const Interval& expected, OpStats& st) {
    if (expected.is_empty()) {
        ++st.empty_expected;
        return ours.is_empty();
    }
    if (ours.is_empty() || !(ours.lo() <= expected.lo() && expected.hi() <= ours.hi())) return false;
    const double w[2] = {ulps_between(ours.lo(), expected.lo()), ulps_between(expected.hi(), ours.hi())};
    const double e[2] = {expected.lo(), expected.hi()};
    for (int k = 0; k < 2; ++k) {
        st.widen.push_back(w[k]);
        if (!std::isfinite(e[k]) || std::fabs(e[k]) >= kRelativeRegime) st.widen_rel.push_back(w[k]);
    }
    return true;
}

struct Arity {
    std::size_t in, out;
};
const std::map<std::string, Arity> kOps = {
    {"add", {2, 1}},    {"sub", {2, 1}},       {"mul", {2, 1}},       {"div", {2, 1}},
    {"sqr", {1, 1}},    {"sqrt", {1, 1}},      {"neg", {1, 1}},       {"sqrRev", {1, 1}},
    {"sqrRevBin", {2, 1}}, {"mulRev", {2, 1}}, {"mulRevTen", {3, 1}}, {"mulRevToPair", {2, 2}},
};

// The fewest cases each operation must have checked: the counts of the kept files (see
// tests/data/itf1788/README.md). Fewer means a file or case went missing.
const std::map<std::string, int> kMinChecked = {
    {"add", 50},       {"sub", 50},     {"mul", 162},     {"div", 108},
    {"sqr", 42},       {"sqrt", 43},    {"neg", 11},      {"sqrRev", 10},
    {"sqrRevBin", 11}, {"mulRev", 172}, {"mulRevTen", 5}, {"mulRevToPair", 172},
};
// Of those, the cases with an empty or unbounded input (all of them: none is skipped).
const std::map<std::string, int> kMinUnboundedChecked = {
    {"add", 20},      {"sub", 20},      {"mul", 85},      {"div", 68},
    {"sqr", 3},       {"sqrt", 4},      {"neg", 4},       {"sqrRev", 2},
    {"sqrRevBin", 4}, {"mulRev", 136},  {"mulRevTen", 2}, {"mulRevToPair", 136},
};

}  // namespace

TEST_CASE("ITF1788 vectors: our results contain the tightest ones", "[interval][itf1788]") {
    const std::string dir = std::string(CDPR_TEST_DATA_DIR) + "/itf1788/";
    const char* files[] = {"libieeep1788_elem.itl", "fi_lib.itl", "libieeep1788_rev.itl",
                           "libieeep1788_mul_rev.itl"};
    std::vector<Case> cases;
    std::vector<std::string> parse_errors, missing;
    for (const char* f : files) {
        ParsedFile pf = parse_itl(dir + f, f);
        if (!pf.found) missing.push_back(dir + f);
        parse_errors.insert(parse_errors.end(), pf.errors.begin(), pf.errors.end());
        cases.insert(cases.end(), pf.cases.begin(), pf.cases.end());
    }
    for (const auto& m : missing) std::cout << "ITF1788: missing file " << m << '\n';
    for (const auto& e : parse_errors) std::cout << "ITF1788: parse error " << e << '\n';
    REQUIRE(missing.empty());
    REQUIRE(parse_errors.empty());

    std::map<std::string, OpStats> stats;
    std::vector<std::string> failures;
    for (const auto& c : cases) {
        const auto ar = kOps.find(c.op);
        if (ar == kOps.end()) {
            failures.push_back(c.where + ": operation not kept: " + c.text);
            continue;
        }
        if (c.in.size() != ar->second.in || c.out.size() != ar->second.out) {
            failures.push_back(c.where + ": wrong number of operands: " + c.text);
            continue;
        }
        OpStats& st = stats[c.op];
        const bool decorated = std::any_of(c.in.begin(), c.in.end(), [](auto& l) { return l.decorated; }) ||
                               std::any_of(c.out.begin(), c.out.end(), [](auto& l) { return l.decorated; });
        if (decorated) { ++st.skipped_decorated; continue; }
        const bool unbounded_input =
            !std::all_of(c.in.begin(), c.in.end(), [](auto& l) { return bounded_nonempty(l.value); });
        const Interval a = c.in[0].value;
        const Interval b = c.in.size() > 1 ? c.in[1].value : Interval::empty();
        if (c.op == "div" && !a.is_empty() && b.contains_zero()) {
            // Skipped as a vector, but the documented result is checked.
            ++st.skipped_documented;
            const Interval q = a / b;
            if (!(q.lo() == -kInf && q.hi() == kInf))
                failures.push_back(c.where + ": documented whole line not given: " + c.text +
                                   "  ours: " + show(q));
            continue;
        }

        std::vector<Interval> ours;
        if (c.op == "add") ours = {a + b};
        else if (c.op == "sub") ours = {a - b};
        else if (c.op == "mul") ours = {a * b};
        else if (c.op == "div") ours = {a / b};
        else if (c.op == "sqr") ours = {sqr(a)};
        else if (c.op == "sqrt") ours = {sqrt(a)};
        else if (c.op == "neg") ours = {-a};
        else if (c.op == "sqrRev" || c.op == "sqrRevBin") {
            Interval x = c.op == "sqrRev" ? Interval::entire() : b;
            const bool ok = ci::project_sqr(a, x);
            ours = {ok ? x : Interval::empty()};
        } else if (c.op == "mulRev" || c.op == "mulRevTen") {
            Interval x = c.op == "mulRev" ? Interval::entire() : c.in[2].value;
            Interval y = a;
            const bool ok = ci::project_mul(b, x, y);
            ours = {ok ? x : Interval::empty()};
        } else if (c.op == "mulRevToPair") {
            const ci::DivisionPieces q = ci::div_extended(b, a);
            ours = {q.first, q.second};
        }

        ++st.checked;
        if (unbounded_input) ++st.unbounded_checked;
        bool ok = true;
        for (std::size_t k = 0; k < c.out.size(); ++k)
            ok = contains_expected(ours[k], c.out[k].value, st) && ok;
        if (!ok) {
            std::string got;
            for (const auto& r : ours) got += show(r) + " ";
            failures.push_back(c.where + ": " + c.text + "  ours: " + got);
        }

        // Projections keep every point of the relation z = op(x, y) when z is the exact hull.
        const Interval z = c.out[0].value;
        if (z.is_empty() || !std::isfinite(z.lo()) || !std::isfinite(z.hi())) continue;
        Interval x = a, y = b;
        bool kept = true;
        if (c.op == "add") kept = ci::project_add(z, x, y);
        else if (c.op == "sub") kept = ci::project_sub(z, x, y);
        else if (c.op == "mul") kept = ci::project_mul(z, x, y);
        else if (c.op == "div") kept = ci::project_div(z, x, y);
        else if (c.op == "sqr") kept = ci::project_sqr(z, x);
        else if (c.op == "neg") kept = ci::project_neg(z, x);
        else if (c.op == "sqrt" && a.lo() >= 0.0) kept = ci::project_sqrt(z, x);
        else continue;
        ++st.projection_checked;
        const bool same = kept && x.lo() == a.lo() && x.hi() == a.hi() &&
                          (c.in.size() < 2 || (y.lo() == b.lo() && y.hi() == b.hi()));
        if (!same)
            failures.push_back(c.where + ": projection of " + c.op + " removed points: " + c.text +
                               "  x: " + show(x) + (c.in.size() > 1 ? "  y: " + show(y) : ""));
    }

    // Report.
    std::cout << "\nITF1788 (" << cases.size() << " statements parsed from " << dir << ")\n"
              << "widening = doubles between the expected tightest bound and ours, per bound;\n"
              << "'max rel' leaves out bounds below 2^-969 in magnitude (0, subnormal, tiny normal),\n"
              << "where the absolute term 2^-1022 of down()/up() dominates ('max all' has them).\n"
              << "'empty': cases (or mulRevToPair pieces) expected empty, matched by an empty result.\n"
              << "'unb': checked cases with an empty or unbounded input (none may be skipped: 'skip:unb').\n";
    std::cout << std::left << std::setw(13) << "op" << std::right << std::setw(8) << "checked"
              << std::setw(6) << "unb" << std::setw(10) << "skip:unb" << std::setw(10) << "skip:doc"
              << std::setw(10) << "skip:dec" << std::setw(8) << "proj" << std::setw(9) << "median" << std::setw(12)
              << "max rel" << std::setw(12) << "max all" << std::setw(10) << "tight" << std::setw(7) << "empty"
              << '\n';
    OpStats total;
    auto print_row = [](const std::string& op, const OpStats& st) {
        const auto tight = std::count(st.widen.begin(), st.widen.end(), 0.0);
        std::cout << std::left << std::setw(13) << op << std::right << std::setw(8) << st.checked
                  << std::setw(6) << st.unbounded_checked << std::setw(10) << st.skipped_unbounded
                  << std::setw(10) << st.skipped_documented
                  << std::setw(10) << st.skipped_decorated << std::setw(8) << st.projection_checked
                  << std::setw(9) << median(st.widen) << std::setw(12) << std::setprecision(4)
                  << maximum(st.widen_rel) << std::setw(12) << maximum(st.widen)
                  << std::setw(6) << tight << '/' << std::left << std::setw(3) << st.widen.size()
                  << std::right << std::setw(7) << st.empty_expected << std::setprecision(6) << '\n';
    };
    for (const auto& [op, ar] : kOps) {
        (void)ar;
        const OpStats& st = stats[op];
        print_row(op, st);
        total.checked += st.checked;
        total.unbounded_checked += st.unbounded_checked;
        total.skipped_unbounded += st.skipped_unbounded;
        total.skipped_documented += st.skipped_documented;
        total.skipped_decorated += st.skipped_decorated;
        total.projection_checked += st.projection_checked;
        total.empty_expected += st.empty_expected;
        total.widen.insert(total.widen.end(), st.widen.begin(), st.widen.end());
        total.widen_rel.insert(total.widen_rel.end(), st.widen_rel.begin(), st.widen_rel.end());
    }
    print_row("total", total);
    for (const auto& f : failures) std::cout << "ITF1788 FAILED " << f << '\n';
    std::cout << std::flush;

    for (const auto& [op, min] : kMinChecked) {
        INFO("operation " << op << ": checked " << stats[op].checked << ", expected at least " << min);
        CHECK(stats[op].checked >= min);
    }
    // Statements with an empty or unbounded input are run, not skipped; the second check fails
    // if they go missing some other way (a file or test case lost, a filter put back).
    for (const auto& [op, min] : kMinUnboundedChecked) {
        INFO("operation " << op << ": " << stats[op].skipped_unbounded
                          << " statements with an empty or unbounded input skipped, "
                          << stats[op].unbounded_checked << " checked, expected at least " << min);
        CHECK(stats[op].skipped_unbounded == 0);
        CHECK(stats[op].unbounded_checked >= min);
    }
    CHECK(total.skipped_unbounded == 0);
    INFO(failures.size() << " failing ITF1788 cases (listed on stdout), first: "
                         << (failures.empty() ? std::string("-") : failures.front()));
    REQUIRE(failures.size() == 0);
}
