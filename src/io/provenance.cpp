#include "cdpr/io/provenance.hpp"

#include <unistd.h>

#include <ctime>

#include "cdpr/build_info.hpp"
#include "cdpr/git_commit.hpp"

namespace cdpr::io {

std::string iso8601_utc(std::chrono::system_clock::time_point when) {
    const std::time_t t = std::chrono::system_clock::to_time_t(when);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

nlohmann::ordered_json provenance(std::chrono::system_clock::time_point when) {
    char host[256] = {};
    if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    return {{"version", build_info::kVersion},
            {"git_commit", build_info::kGitCommit},
            {"compiler", build_info::kCompiler},
            {"flags", build_info::kFlags},
            {"build_type", build_info::kBuildType},
            {"host", host[0] ? host : "unknown"},
            {"date", iso8601_utc(when)}};
}

std::string version_line() {
    return std::string("cdpr-dgp ") + build_info::kVersion + " (git " + build_info::kGitCommit + ", " +
           build_info::kCompiler + ", " + build_info::kBuildType + ")";
}

}  // namespace cdpr::io
