#include "cdpr/io/output_dir.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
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

mode_t current_umask() {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
}

std::string host_name() {
    char host[256] = {};
    if (gethostname(host, sizeof host - 1) != 0) return "unknown";
    return host;
}

// The lock: flock on DIR.lock (released by the kernel when the process ends, however it ends).
// Retried when the file was replaced between open and flock (a finishing run removes it).
int take_lock(const fs::path& lock, const fs::path& dir) {
    for (int attempt = 0; attempt < 5; ++attempt) {
        const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0) throw OutputError("output folder " + dir.string() + ": cannot create its lock " + lock.string() + ": " + why(errno));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            char text[512] = {};
            const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
            ::close(fd);
            std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string("another process");
            holder.erase(std::remove(holder.begin(), holder.end(), '\n'), holder.end());
            throw OutputError("output folder " + dir.string() + ": another cdpr-dgp run is writing into it (" + holder +
                              "); wait for it to end or choose another --out");
        }
        struct stat by_fd{}, by_path{};
        if (::fstat(fd, &by_fd) == 0 && ::stat(lock.c_str(), &by_path) == 0 && by_fd.st_ino == by_path.st_ino &&
            by_fd.st_dev == by_path.st_dev) {
            char text[512];
            const std::time_t now = std::time(nullptr);
            char date[32];
            std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
            const int len = std::snprintf(text, sizeof text, "pid %ld on host %s, since %s\n", static_cast<long>(::getpid()),
                                          host_name().c_str(), date);
            if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text, static_cast<std::size_t>(len), 0) != len) {
                // The lock holds without its text; only the message of a second run loses it.
            }
            return fd;
        }
        ::close(fd);
    }
    throw OutputError("output folder " + dir.string() + ": cannot take its lock " + lock.string() + " (it keeps changing)");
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
                      ": exists and is not an earlier cdpr-dgp output (no summary.json); refusing to write into it, choose another --out");
}

OutputDir::OutputDir(fs::path dir) : dir_(normalised(dir)) {
    if (dir_ == dir_.root_path() || !dir_.has_filename())
        throw OutputError("output folder " + dir.string() + ": cannot write into the root folder");
    std::error_code ec;
    fs::create_directories(dir_.parent_path(), ec);
    if (ec) throw OutputError("output folder " + dir.string() + ": cannot create " + dir_.parent_path().string() + ": " + ec.message());
    lock_ = dir_.string() + ".lock";
    lock_fd_ = take_lock(lock_, dir_);
    try {
        check_replaceable(dir_);
        std::string pattern = dir_.string() + ".tmp-XXXXXX";
        if (!mkdtemp(pattern.data()))
            throw OutputError("output folder " + dir.string() + ": cannot create a folder next to it: " + why(errno));
        temp_ = pattern;
        ::chmod(temp_.c_str(), 0777 & ~current_umask());  // mkdtemp makes it 0700
    } catch (...) {
        ::unlink(lock_.c_str());
        ::close(lock_fd_);
        throw;
    }
}

OutputDir::~OutputDir() {
    std::error_code ec;
    if (!committed_ && !keep_) fs::remove_all(temp_, ec);
    ::unlink(lock_.c_str());  // while still held: a run waiting on the old file retries on a new one
    ::close(lock_fd_);
}

void OutputDir::write(const std::string& name, const std::function<void(std::ostream&)>& body) {
    const fs::path file = temp_ / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + file.string() + ": " + why(errno));
    body(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + file.string() + ": write error (disk full?)");
    add(name);
}

void OutputDir::add(const std::string& name) {
    if (std::find(written_.begin(), written_.end(), name) == written_.end()) written_.push_back(name);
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
    // An earlier run's folder: its files of a run that this one did not write go first (a stale
    // pending.csv must not outlive a complete run), then this run's, summary.json last, which
    // marks the folder as this run's; every other file stays.
    for (const std::string& name : kRunFiles)
        if (std::find(written_.begin(), written_.end(), name) == written_.end()) fs::remove(dir_ / name, ec);
    std::vector<std::string> order = written_;
    std::stable_partition(order.begin(), order.end(), [](const std::string& n) { return n != "summary.json"; });
    for (const std::string& name : order)
        if (std::rename((temp_ / name).c_str(), (dir_ / name).c_str()) != 0)
            throw OutputError("cannot move " + (temp_ / name).string() + " into " + dir_.string() + ": " + why(errno));
    committed_ = true;
    fs::remove_all(temp_, ec);
}

}  // namespace cdpr::io
