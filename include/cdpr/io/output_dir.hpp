#pragma once
// The output folder of a run. Files are first written into a temporary sibling `DIR.tmp-XXXXXX`;
// commit() then moves it into place when DIR does not exist, or else moves each file into DIR
// (one rename per file, summary.json last), removes the files of an earlier run that this one did
// not write (kRunFiles: e.g. pending.csv of a run that was stopped), and keeps every other file
// (pictures from plot_poses, a user's notes). A folder dropped before commit() is removed.
// An existing DIR is used only when it looks like an earlier run's output (it holds a
// summary.json) or is empty: `--out ~` must not fill a home folder.
// One run at a time: the constructor takes a lock, `DIR.lock` beside DIR (flock, held until the
// destructor; its text names the pid and host), so a second run into the same folder fails with
// an OutputError naming the first; a lock left by a killed run is released by the kernel and
// taken over. The folders created respect the umask (mkdtemp alone would make them drwx------).
#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cdpr::io {

class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Every file a solve may write into its output folder.
inline const std::vector<std::string> kRunFiles = {"solutions.csv", "instances.csv", "branches.csv", "families.csv", "pending.csv", "trace.csv",
                                                   "summary.json"};

class OutputDir {
public:
    // Takes the lock and creates the temporary folder (and DIR's parent folders). Throws
    // OutputError when another run holds the lock, DIR exists and may not be used, or the folder
    // cannot be created.
    explicit OutputDir(std::filesystem::path dir);
    ~OutputDir();
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    const std::filesystem::path& temp() const { return temp_; }

    // Writes temp()/name with `body`; throws std::runtime_error when it cannot be written.
    void write(const std::string& name, const std::function<void(std::ostream&)>& body);
    // From now on a run that fails before commit() leaves temp() in place (a checkpoint names
    // the rows there, for --resume), as a killed run does.
    void keep_on_failure() { keep_ = true; }
    // Registers temp()/name, written by the caller (e.g. appended to as a batch goes on).
    void add(const std::string& name);
    // Moves the files into place, replacing an earlier run's. Throws OutputError on failure.
    void commit();

private:
    std::filesystem::path dir_, temp_, lock_;
    int lock_fd_ = -1;
    std::vector<std::string> written_;
    bool committed_ = false;
    bool keep_ = false;
};

// Throws OutputError when `dir` exists and is not an empty folder or an earlier run's output.
void check_replaceable(const std::filesystem::path& dir);

}  // namespace cdpr::io
