#include "yaml_to_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace cdpr::io::detail {

namespace {

nlohmann::ordered_json scalar_to_json(const YAML::Node& node) {
    std::string s = node.Scalar();
    if (node.Tag() == "!") return s;  // quoted: a string whatever it looks like
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
    std::string digits = (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') ? s.substr(1) : s;
    const char* first = digits.data();
    const char* last = digits.data() + digits.size();
    std::int64_t i = 0;
    if (auto [p, ec] = std::from_chars(first, last, i); ec == std::errc() && p == last) return i;
    double d = 0.0;
    if (auto [p, ec] = std::from_chars(first, last, d); ec == std::errc() && p == last && std::isfinite(d)) return d;
    return s;
}

}  // namespace

nlohmann::ordered_json yaml_to_json(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Map: {
            nlohmann::ordered_json out = nlohmann::ordered_json::object();
            for (const auto& kv : node)
                out[kv.first.IsScalar() ? kv.first.Scalar() : std::string("?")] = yaml_to_json(kv.second);
            return out;
        }
        case YAML::NodeType::Sequence: {
            nlohmann::ordered_json out = nlohmann::ordered_json::array();
            for (const YAML::Node& item : node) out.push_back(yaml_to_json(item));
            return out;
        }
        case YAML::NodeType::Scalar: return scalar_to_json(node);
        default: return nullptr;
    }
}

}  // namespace cdpr::io::detail
