#pragma once
// Private to io/: a YAML document as JSON, scalars typed the way YAML's core schema reads them
// (integers, finite floats, true/false, null; anything else, and every quoted scalar, a string).
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace cdpr::io::detail {

nlohmann::ordered_json yaml_to_json(const YAML::Node& node);

}  // namespace cdpr::io::detail
