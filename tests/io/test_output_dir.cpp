// The output folder appears whole or not at all, replaces an earlier run, and never replaces
// a folder that is not an earlier run's output.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cdpr/io/output_dir.hpp"

namespace fs = std::filesystem;
using cdpr::io::OutputDir;
using cdpr::io::OutputError;

namespace {

struct Scratch {
    fs::path root;
    Scratch() {
        std::string pattern = (fs::temp_directory_path() / "cdpr-test-outdir-XXXXXX").string();
        REQUIRE(mkdtemp(pattern.data()) != nullptr);
        root = pattern;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    std::size_t entries() const { return std::distance(fs::directory_iterator(root), fs::directory_iterator()); }
};

std::string read(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("files appear in DIR only at commit", "[io][output]") {
    Scratch s;
    const fs::path dir = s.root / "nested" / "run";
    {
        OutputDir out(dir);
        CHECK(out.temp().parent_path() == dir.parent_path());
        CHECK(out.temp().filename().string().rfind("run.tmp-", 0) == 0);
        out.write("summary.json", [](std::ostream& o) { o << "{}\n"; });
        out.write("a.csv", [](std::ostream& o) { o << "first\n"; });
        CHECK_FALSE(fs::exists(dir));
        out.commit();
    }
    CHECK(read(dir / "a.csv") == "first\n");
    CHECK(std::distance(fs::directory_iterator(dir.parent_path()), fs::directory_iterator()) == 1);
}

TEST_CASE("a dropped output folder leaves nothing behind", "[io][output]") {
    Scratch s;
    {
        OutputDir out(s.root / "run");
        out.write("a.csv", [](std::ostream& o) { o << "x\n"; });
    }
    CHECK(s.entries() == 0);
}

TEST_CASE("an earlier run is replaced whole", "[io][output]") {
    Scratch s;
    const fs::path dir = s.root / "run";
    for (const char* text : {"first\n", "second\n"}) {
        OutputDir out(dir);
        out.write("summary.json", [&](std::ostream& o) { o << text; });
        if (std::string(text) == "first\n") out.write("pending.csv", [](std::ostream& o) { o << "p\n"; });
        out.commit();
    }
    CHECK(read(dir / "summary.json") == "second\n");
    CHECK_FALSE(fs::exists(dir / "pending.csv"));  // nothing of the first run survives
    CHECK(s.entries() == 1);
}

TEST_CASE("a folder that is not an earlier run's output is never replaced", "[io][output]") {
    Scratch s;
    const fs::path dir = s.root / "precious";
    fs::create_directories(dir);
    std::ofstream(dir / "thesis.tex") << "work\n";
    CHECK_THROWS_AS(OutputDir(dir), OutputError);
    CHECK(read(dir / "thesis.tex") == "work\n");
    std::ofstream(s.root / "file") << "x\n";
    CHECK_THROWS_AS(OutputDir(s.root / "file"), OutputError);
    CHECK(s.entries() == 2);  // no temporary folder left either
    // An empty folder may be used.
    fs::create_directories(s.root / "empty");
    OutputDir out(s.root / "empty/");
    out.write("summary.json", [](std::ostream& o) { o << "{}\n"; });
    out.commit();
    CHECK(fs::exists(s.root / "empty" / "summary.json"));
}

TEST_CASE("a rerun replaces only the files a run writes and keeps the user's", "[io][output]") {
    Scratch s;
    const fs::path dir = s.root / "run";
    {
        OutputDir out(dir);
        out.write("summary.json", [](std::ostream& o) { o << "first\n"; });
        out.write("pending.csv", [](std::ostream& o) { o << "p\n"; });
        out.commit();
    }
    fs::create_directories(dir / "poses");
    std::ofstream(dir / "poses" / "pose1.png") << "png\n";
    std::ofstream(dir / "notes.txt") << "mine\n";
    {
        OutputDir out(dir);
        out.write("summary.json", [](std::ostream& o) { o << "second\n"; });
        out.write("solutions.csv", [](std::ostream& o) { o << "s\n"; });
        out.commit();
    }
    CHECK(read(dir / "summary.json") == "second\n");
    CHECK(read(dir / "solutions.csv") == "s\n");
    CHECK_FALSE(fs::exists(dir / "pending.csv"));  // the earlier run's, not written by this one
    CHECK(read(dir / "notes.txt") == "mine\n");
    CHECK(read(dir / "poses" / "pose1.png") == "png\n");
    CHECK(s.entries() == 1);  // no temporary folder, no lock left
}

TEST_CASE("one run at a time writes into a folder: a second one is refused, naming the first", "[io][output]") {
    Scratch s;
    const fs::path dir = s.root / "run";
    OutputDir first(dir);
    CHECK(fs::exists(s.root / "run.lock"));
    try {
        OutputDir second(dir);
        FAIL("the second run got the folder");
    } catch (const OutputError& e) {
        const std::string m = e.what();
        CHECK(m.find("another cdpr-dgp run is writing into it") != std::string::npos);
        CHECK(m.find("pid " + std::to_string(::getpid())) != std::string::npos);
    }
    first.write("summary.json", [](std::ostream& o) { o << "{}\n"; });
    first.commit();
    CHECK(read(dir / "summary.json") == "{}\n");
}

TEST_CASE("a lock left by a run that died is taken over", "[io][output]") {
    Scratch s;
    const fs::path dir = s.root / "run";
    std::ofstream(s.root / "run.lock") << "pid 999999 on host elsewhere, since 2026-01-01T00:00:00Z\n";  // no flock held
    OutputDir out(dir);
    out.write("summary.json", [](std::ostream& o) { o << "{}\n"; });
    out.commit();
    CHECK(read(dir / "summary.json") == "{}\n");
}

TEST_CASE("output folders respect the umask", "[io][output]") {
    Scratch s;
    for (const mode_t mask : {mode_t(022), mode_t(077)}) {
        const mode_t before = ::umask(mask);
        const fs::path dir = s.root / ("run" + std::to_string(mask));
        {
            OutputDir out(dir);
            out.write("summary.json", [](std::ostream& o) { o << "{}\n"; });
            out.commit();
        }
        ::umask(before);
        const auto perms = fs::status(dir).permissions();
        INFO("umask " << std::oct << mask);
        CHECK((perms & fs::perms::all) == (fs::perms(0777 & ~mask) & fs::perms::all));
        CHECK((fs::status(dir / "summary.json").permissions() & fs::perms::all) == (fs::perms(0666 & ~mask) & fs::perms::all));
    }
}
