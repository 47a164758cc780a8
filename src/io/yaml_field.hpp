#pragma once
// Private to io/: one node of a YAML document together with its key path and line, and the
// checked readers the config loader is built from. Every failure throws ConfigError with the
// message `<file>:<line>: <key path>: <what>`.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace cdpr::io::detail {

class YamlField {
public:
    // The document root; `lines` (may be null) collects the line of every key visited.
    YamlField(YAML::Node root, std::string file, std::map<std::string, int>* lines);

    const std::string& path() const { return path_; }
    int line() const { return line_; }
    const YAML::Node& node() const { return node_; }
    bool is_null() const { return node_.IsNull(); }

    [[noreturn]] void fail(const std::string& what) const;

    // This field must be a map whose keys are all among `valid` (no duplicates).
    void expect_map(const std::vector<std::string>& valid) const;
    // A key of this map: required throws when it is missing (line of this map).
    YamlField required(const std::string& key) const;
    std::optional<YamlField> optional(const std::string& key) const;
    // The keys of this map, in file order (call expect_map first).
    std::vector<std::string> keys() const;

    double number() const;                 // a finite number
    double positive_number() const;        // a finite number > 0
    std::uint64_t positive_integer() const;
    bool boolean() const;
    std::string string() const;            // a plain or quoted scalar
    // A list of exactly n finite numbers.
    std::vector<double> numbers(std::size_t n, const char* what) const;
    // A list of exactly n items.
    std::vector<YamlField> items(std::size_t n, const char* what) const;
    // A non-empty list of names, any length.
    std::vector<std::string> strings(const char* what) const;

private:
    YamlField(YAML::Node node, std::string path, int line, std::shared_ptr<const std::string> file,
              std::map<std::string, int>* lines);
    std::string describe() const;  // "a map", "the string 'abc'", ...

    YAML::Node node_;
    std::string path_;
    int line_;
    std::shared_ptr<const std::string> file_;
    std::map<std::string, int>* lines_;
};

// "<file>:<line>: ", the prefix that locates a message; "" for a document with no file (one
// given as text, e.g. by the Python module: its messages start with the key path).
std::string located_at(const std::string& file, int line);

// The valid name nearest to `name` (edit distance), or "" when none is close.
std::string nearest(const std::string& name, const std::vector<std::string>& valid);
std::string join(const std::vector<std::string>& words, const char* separator = ", ");

}  // namespace cdpr::io::detail
