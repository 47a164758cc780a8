#include "cdpr/parallel/checkpoint.hpp"

#include "cdpr/io/fnv1a.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <boost/archive/archive_exception.hpp>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cdpr::parallel {

namespace fs = std::filesystem;

namespace {

const std::string kMagic = "cdpr-dgp checkpoint 6\n";  // 1: one instance only, never released; 2: tensions in N; 3: no discarded_beyond_cap; 4: no fresh flag; 5: every state in full, no stream

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
    throw CheckpointError(file.string() + ": " + what);
}

void write_all(int fd, const std::string& bytes, const fs::path& file) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;  // a signal (e.g. the one that asked for this checkpoint)
        if (n < 0) fail(file, std::string("cannot write the checkpoint: ") + std::strerror(errno));
        done += static_cast<std::size_t>(n);
    }
}

std::uint64_t fnv1a64(const std::string& bytes) { return io::fnv1a64(io::kFnv1aStart, bytes); }

}  // namespace

std::size_t write_checkpoint(const fs::path& file, const Checkpoint& checkpoint) {
    std::ostringstream payload(std::ios::binary);
    {
        boost::archive::binary_oarchive ar(payload);
        std::size_t kept = checkpoint.states.size();  // the searches not begun at the end: a count
        auto unbegun = [](const solve::DriveState& s) {  // stored as a count
            return s.fresh && s.boxes.empty() && s.solutions.empty() && s.stats.boxes == 0;
        };
        while (kept > 0 && unbegun(checkpoint.states[kept - 1])) --kept;
        const std::uint64_t count = kept, fresh_tail = checkpoint.states.size() - kept + checkpoint.not_begun;
        ar << checkpoint.problem << checkpoint.config << checkpoint.first << checkpoint.output << count;
        for (std::size_t k = 0; k < kept; ++k) ar << checkpoint.states[k];
        ar << fresh_tail;
    }
    const std::string body = payload.str();
    std::string bytes = kMagic + body;
    std::uint64_t h = fnv1a64(body);
    for (int i = 0; i < 8; ++i, h >>= 8) bytes.push_back(static_cast<char>(h & 0xff));

    const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    std::error_code ec;
    fs::create_directories(dir, ec);
    const fs::path temp = dir / (file.filename().string() + ".tmp-" + std::to_string(::getpid()));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail(file, std::string("cannot write the checkpoint: ") + std::strerror(errno));
    try {
        write_all(fd, bytes, file);
        if (::fsync(fd) != 0) fail(file, std::string("cannot write the checkpoint (fsync): ") + std::strerror(errno));
    } catch (...) {
        ::close(fd);
        fs::remove(temp, ec);
        throw;
    }
    ::close(fd);
    if (std::rename(temp.c_str(), file.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        fs::remove(temp, ec);
        fail(file, "cannot write the checkpoint (rename): " + why);
    }
    // The rename itself is durable only once the folder is on disk.
    if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return bytes.size();
}

Checkpoint read_checkpoint(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) fail(file, "cannot read the checkpoint: no such file");
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) fail(file, std::string("cannot read the checkpoint: ") + std::strerror(errno));
    const std::string bytes = text.str();
    if (bytes.compare(0, kMagic.size(), kMagic) != 0) fail(file, "not a cdpr-dgp checkpoint (or of another version)");
    if (bytes.size() < kMagic.size() + 8) fail(file, "the checkpoint is damaged (truncated)");
    const std::string body = bytes.substr(kMagic.size(), bytes.size() - kMagic.size() - 8);
    std::uint64_t stored = 0;
    for (int i = 7; i >= 0; --i) stored = (stored << 8) | static_cast<unsigned char>(bytes[kMagic.size() + body.size() + i]);
    if (stored != fnv1a64(body)) fail(file, "the checkpoint is damaged (its checksum does not match)");
    Checkpoint c;
    try {
        std::istringstream payload(body, std::ios::binary);
        boost::archive::binary_iarchive ar(payload);
        std::uint64_t count = 0, fresh_tail = 0;
        ar >> c.problem >> c.config >> c.first >> c.output >> count;
        if (count > body.size()) fail(file, "the checkpoint is damaged (too many searches)");
        c.states.resize(count);
        for (solve::DriveState& s : c.states) ar >> s;
        ar >> fresh_tail;  // not begun: left out (a driver begins the searches after the last given)
        if (fresh_tail > (std::uint64_t{1} << 40) || c.first > (std::uint64_t{1} << 40))
            fail(file, "the checkpoint is damaged (too many searches)");
        c.not_begun = fresh_tail;
    } catch (const std::exception& e) {
        fail(file, std::string("the checkpoint cannot be read (") + e.what() + ")");
    }
    for (const solve::DriveState& s : c.states)  // a search not begun holds no box
        if (s.fresh && !s.boxes.empty()) fail(file, "the checkpoint is damaged (a search not begun holds boxes)");
    return c;
}

}  // namespace cdpr::parallel
