#pragma once
// The output folder of a run, written all at once: files go into a temporary sibling
// `DIR.tmp-XXXXXX`, and commit() moves it into place (replacing an earlier run's folder
// atomically where the file system allows), so DIR never holds half-written output. A folder
// that is dropped before commit() is removed.
// An existing DIR is replaced only when it looks like an earlier run's output (it holds a
// summary.json) or is empty: `--out ~` must not wipe a home folder.
#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace cdpr::io {

class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class OutputDir {
public:
    // Creates the temporary folder (and DIR's parent folders). Throws OutputError when DIR
    // exists and may not be replaced, or the folder cannot be created.
    explicit OutputDir(std::filesystem::path dir);
    ~OutputDir();
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    const std::filesystem::path& temp() const { return temp_; }

    // Writes temp()/name with `body`; throws std::runtime_error when it cannot be written.
    void write(const std::string& name, const std::function<void(std::ostream&)>& body) const;
    // Moves the folder into place, replacing an earlier run. Throws OutputError on failure.
    void commit();

private:
    std::filesystem::path dir_, temp_;
    bool committed_ = false;
};

// Throws OutputError when `dir` exists and is not an empty folder or an earlier run's output.
void check_replaceable(const std::filesystem::path& dir);

}  // namespace cdpr::io
