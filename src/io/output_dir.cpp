#include "cdpr/io/output_dir.hpp"

#include <cstdio>  // renameat2, RENAME_EXCHANGE (glibc >= 2.28)
#include <fcntl.h>
#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace cdpr::io {

namespace fs = std::filesystem;

namespace {

std::string why(int err) { return std::strerror(err); }

// DIR without a trailing separator and with "." and ".." resolved, so DIR.tmp-* is a sibling.
fs::path normalised(const fs::path& dir) {
    fs::path p = fs::absolute(dir).lexically_normal();
    if (p.has_parent_path() && !p.has_filename()) p = p.parent_path();
    return p;
}

}  // namespace

void check_replaceable(const fs::path& dir) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(dir, ec);
    if (ec || !fs::exists(st)) return;
    if (!fs::is_directory(st))
        throw OutputError("output folder " + dir.string() + ": exists and is not a folder; remove it or choose another --out");
    if (fs::exists(dir / "summary.json", ec) || fs::is_empty(dir, ec)) return;
    throw OutputError("output folder " + dir.string() +
                      ": exists and is not an earlier cdpr-dgp output (no summary.json); refusing to replace it, choose another --out");
}

OutputDir::OutputDir(fs::path dir) : dir_(normalised(dir)) {
    if (dir_ == dir_.root_path() || !dir_.has_filename())
        throw OutputError("output folder " + dir.string() + ": cannot write into the root folder");
    check_replaceable(dir_);
    std::error_code ec;
    fs::create_directories(dir_.parent_path(), ec);
    if (ec) throw OutputError("output folder " + dir.string() + ": cannot create " + dir_.parent_path().string() + ": " + ec.message());
    std::string pattern = dir_.string() + ".tmp-XXXXXX";
    if (!mkdtemp(pattern.data()))
        throw OutputError("output folder " + dir.string() + ": cannot create a folder next to it: " + why(errno));
    temp_ = pattern;
}

OutputDir::~OutputDir() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(temp_, ec);
}

void OutputDir::write(const std::string& name, const std::function<void(std::ostream&)>& body) const {
    const fs::path file = temp_ / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + file.string() + ": " + why(errno));
    body(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + file.string() + ": write error (disk full?)");
}

void OutputDir::commit() {
    if (committed_) return;
    check_replaceable(dir_);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(dir_, ec))) {
        if (std::rename(temp_.c_str(), dir_.c_str()) != 0)
            throw OutputError("cannot move " + temp_.string() + " to " + dir_.string() + ": " + why(errno));
        committed_ = true;
        return;
    }
    // Swap the new folder with the old one in one step, then remove the old one.
    if (renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
        committed_ = true;
        fs::remove_all(temp_, ec);
        return;
    }
    // No atomic exchange on this file system: move the old folder aside first.
    std::string aside = dir_.string() + ".old-XXXXXX";
    if (!mkdtemp(aside.data())) throw OutputError("cannot replace " + dir_.string() + ": " + why(errno));
    const fs::path old = fs::path(aside) / "previous";
    if (std::rename(dir_.c_str(), old.c_str()) != 0) {
        const int err = errno;
        fs::remove_all(aside, ec);
        throw OutputError("cannot replace " + dir_.string() + ": " + why(err));
    }
    if (std::rename(temp_.c_str(), dir_.c_str()) != 0) {
        const int err = errno;
        std::rename(old.c_str(), dir_.c_str());  // put the earlier run back
        fs::remove_all(aside, ec);
        throw OutputError("cannot move " + temp_.string() + " to " + dir_.string() + ": " + why(err));
    }
    committed_ = true;
    fs::remove_all(aside, ec);
}

}  // namespace cdpr::io
