#pragma once
// Where a result came from: the build (version, git commit, compiler, flags, build type), the
// host and the date (UTC, ISO 8601), for summary.json's "provenance".
#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

namespace cdpr::io {

nlohmann::ordered_json provenance(std::chrono::system_clock::time_point when = std::chrono::system_clock::now());

// "2024-05-01T12:34:56Z"
std::string iso8601_utc(std::chrono::system_clock::time_point when);

// "cdpr-dgp 0.1.0 (git abc123, GNU 12.2.0, Release)"
std::string version_line();

}  // namespace cdpr::io
