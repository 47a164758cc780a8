#pragma once
// A double as the shortest text that reads back to the same value ("2.8", not
// "2.7999999999999998"; "0.1", "1e+300"): for echoing the user's own numbers. The CSVs keep 17
// significant digits for computed ones.
#include <charconv>
#include <string>

namespace cdpr::io {

inline std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace cdpr::io
