// The output folder appears whole or not at all, replaces an earlier run, and never replaces
// a folder that is not an earlier run's output.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <stdlib.h>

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
