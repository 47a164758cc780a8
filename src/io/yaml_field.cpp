#include "yaml_field.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "cdpr/io/config.hpp"

namespace cdpr::io::detail {

namespace {

// A scalar shown in a one-line message: control characters replaced, long values cut.
std::string shown(const std::string& s) {
    std::string out;
    for (char c : s) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
    if (out.size() > 40) out = out.substr(0, 37) + "...";
    return "'" + out + "'";
}

bool quoted(const YAML::Node& n) { return n.Tag() == "!"; }

enum class Parsed { Ok, NotANumber, NonFinite, OutOfRange };

Parsed parse_double(std::string s, double& out) {
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.erase(0, 1);
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (lower == ".inf" || lower == "-.inf" || lower == ".nan") return Parsed::NonFinite;
    if (s.empty()) return Parsed::NotANumber;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
    if (ec == std::errc::result_out_of_range && ptr == last) return Parsed::OutOfRange;
    if (ec != std::errc() || ptr != last) return Parsed::NotANumber;
    if (!std::isfinite(out)) return Parsed::NonFinite;
    return Parsed::Ok;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string nearest(const std::string& name, const std::vector<std::string>& valid) {
    std::string best;
    std::size_t best_d = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const std::string& v : valid) {
        const std::size_t d = edit_distance(name, v);
        if (d < best_d) best_d = d, best = v;
    }
    return best;
}

std::string join(const std::vector<std::string>& words, const char* separator) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) out += (i ? separator : "") + words[i];
    return out;
}

YamlField::YamlField(YAML::Node root, std::string file, std::map<std::string, int>* lines)
    : YamlField(root, "", root.Mark().is_null() ? 1 : root.Mark().line + 1,
                std::make_shared<const std::string>(std::move(file)), lines) {}

YamlField::YamlField(YAML::Node node, std::string path, int line, std::shared_ptr<const std::string> file,
                     std::map<std::string, int>* lines)
    : node_(std::move(node)), path_(std::move(path)), line_(line), file_(std::move(file)), lines_(lines) {
    if (lines_ && !path_.empty()) lines_->emplace(path_, line_);
}

std::string located_at(const std::string& file, int line) {
    return file.empty() ? std::string() : file + ":" + std::to_string(line) + ": ";
}

void YamlField::fail(const std::string& what) const {
    throw ConfigError(located_at(*file_, line_) + (path_.empty() ? "top level" : path_) + ": " + what);
}

std::string YamlField::describe() const {
    switch (node_.Type()) {
        case YAML::NodeType::Null:
        case YAML::NodeType::Undefined: return "nothing (an empty value)";
        case YAML::NodeType::Map: return "a map";
        case YAML::NodeType::Sequence:
            return "a list of " + std::to_string(node_.size()) + (node_.size() == 1 ? " item" : " items");
        case YAML::NodeType::Scalar:
            return (quoted(node_) ? "the string " : "") + shown(node_.Scalar());
    }
    return "an unknown YAML node";
}

void YamlField::expect_map(const std::vector<std::string>& valid) const {
    if (!node_.IsMap()) fail("expected a map with keys " + join(valid) + ", got " + describe());
    std::set<std::string> seen;
    for (const auto& kv : node_) {
        const YAML::Node& k = kv.first;
        const YamlField key(k, path_, k.Mark().is_null() ? line_ : k.Mark().line + 1, file_, nullptr);
        if (!k.IsScalar()) key.fail("a key must be a plain name, got " + key.describe());
        const std::string name = k.Scalar();
        const std::string here = path_.empty() ? name : path_ + "." + name;
        const YamlField at(k, here, key.line(), file_, nullptr);
        if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
            const std::string near = nearest(name, valid);
            at.fail("unknown key" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
                    "; valid keys here: " + join(valid));
        }
        if (!seen.insert(name).second) at.fail("duplicate key");
    }
}

std::optional<YamlField> YamlField::optional(const std::string& key) const {
    for (const auto& kv : node_) {
        if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
        const YAML::Node& v = kv.second;
        // A null value's mark points past it: use the key's line instead.
        const int line = (v.IsNull() || v.Mark().is_null()) ? kv.first.Mark().line + 1 : v.Mark().line + 1;
        return YamlField(v, path_.empty() ? key : path_ + "." + key, line, file_, lines_);
    }
    return std::nullopt;
}

YamlField YamlField::required(const std::string& key) const {
    std::optional<YamlField> f = optional(key);
    if (!f) {
        const YamlField missing(node_, path_.empty() ? key : path_ + "." + key, line_, file_, nullptr);
        missing.fail("missing required key" + (path_.empty() ? std::string() : " (in the map '" + path_ + "')"));
    }
    return *f;
}

std::vector<std::string> YamlField::keys() const {
    std::vector<std::string> out;
    for (const auto& kv : node_) out.push_back(kv.first.Scalar());
    return out;
}

double YamlField::number() const {
    if (!node_.IsScalar()) fail("expected a number, got " + describe());
    if (quoted(node_)) fail("expected a number, got " + describe() + " (remove the quotes)");
    double v = 0.0;
    switch (parse_double(node_.Scalar(), v)) {
        case Parsed::Ok: return v;
        case Parsed::NonFinite: fail("expected a finite number, got " + describe());
        case Parsed::OutOfRange: fail("the number " + describe() + " is out of the range of a double");
        case Parsed::NotANumber: break;
    }
    fail("expected a number, got " + describe());
}

double YamlField::positive_number() const {
    const double v = number();
    if (!(v > 0.0)) fail("must be > 0, got " + describe());
    return v;
}

std::uint64_t YamlField::positive_integer() const {
    const double v = number();
    if (!(v >= 1.0) || v != std::floor(v)) fail("expected a whole number >= 1, got " + describe());
    if (v > 9.0e18) fail("the number " + describe() + " is too large (at most 9e18)");
    std::uint64_t n = 0;
    const std::string& s = node_.Scalar();
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (ec == std::errc() && ptr == s.data() + s.size()) return n;  // exact for large integers
    return static_cast<std::uint64_t>(v);
}

bool YamlField::boolean() const {
    if (node_.IsScalar() && !quoted(node_)) {
        std::string s = node_.Scalar();
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        if (s == "true" || s == "yes" || s == "on") return true;
        if (s == "false" || s == "no" || s == "off") return false;
    }
    fail("expected true or false, got " + describe());
}

std::string YamlField::string() const {
    if (!node_.IsScalar()) fail("expected a name, got " + describe());
    return node_.Scalar();
}

std::vector<YamlField> YamlField::items(std::size_t n, const char* what) const {
    if (!node_.IsSequence() || node_.size() != n) fail(std::string("expected ") + what + ", got " + describe());
    std::vector<YamlField> out;
    for (std::size_t i = 0; i < n; ++i) {
        const YAML::Node item = node_[i];
        const int line = (item.IsNull() || item.Mark().is_null()) ? line_ : item.Mark().line + 1;
        out.push_back(YamlField(item, path_ + "[" + std::to_string(i) + "]", line, file_, nullptr));
    }
    return out;
}

std::vector<std::string> YamlField::strings(const char* what) const {
    if (!node_.IsSequence() || node_.size() == 0) fail(std::string("expected ") + what + ", got " + describe());
    std::vector<std::string> out;
    for (const YamlField& item : items(node_.size(), what)) out.push_back(item.string());
    return out;
}

std::vector<double> YamlField::numbers(std::size_t n, const char* what) const {
    std::vector<double> out;
    for (const YamlField& item : items(n, what)) out.push_back(item.number());
    return out;
}

}  // namespace cdpr::io::detail
