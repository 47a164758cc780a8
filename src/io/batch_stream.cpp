#include "cdpr/io/batch_stream.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cdpr/io/families_csv.hpp"
#include "cdpr/io/fnv1a.hpp"
#include "cdpr/io/instance_rows.hpp"
#include "cdpr/io/solutions_csv.hpp"

namespace cdpr::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The terminal table's rows, when summary.json does not list every instance.
constexpr std::size_t kTableRows = 50;

json stats_json(const solve::SearchStats& s) {
    return {s.boxes, s.bisections, s.contractions, s.newton_steps, s.discarded, s.beyond_cap, s.certified, s.uncertain};
}

solve::SearchStats stats_from(const json& j) {
    solve::SearchStats s;
    std::uint64_t* fields[] = {&s.boxes,     &s.bisections, &s.contractions, &s.newton_steps,
                               &s.discarded, &s.beyond_cap, &s.certified,    &s.uncertain};
    for (std::size_t i = 0; i < 8; ++i) *fields[i] = j.at(i).get<std::uint64_t>();
    return s;
}

json instance_summary_json(const InstanceSummary& i) {
    return {{"lengths", i.lengths},         {"status", i.status},   {"certified", i.certified},
            {"uncertain", i.uncertain},     {"boundary", i.boundary}, {"verified", i.verified},
            {"boxes", i.boxes},             {"pending_boxes", i.pending_boxes}, {"by_taut", i.by_taut},
            {"family_arcs", i.family_arcs}};
}

InstanceSummary instance_summary_from(const json& j) {
    InstanceSummary i;
    j.at("lengths").get_to(i.lengths);
    j.at("status").get_to(i.status);
    j.at("certified").get_to(i.certified);
    j.at("uncertain").get_to(i.uncertain);
    j.at("boundary").get_to(i.boundary);
    j.at("verified").get_to(i.verified);
    j.at("boxes").get_to(i.boxes);
    j.at("pending_boxes").get_to(i.pending_boxes);
    j.at("by_taut").get_to(i.by_taut);
    j.at("family_arcs").get_to(i.family_arcs);
    return i;
}

[[noreturn]] void refuse(const fs::path& file, const std::string& why) {
    throw ConfigError("--resume: " + file.string() + " " + why +
                      ": the rows the checkpoint's run wrote are not there as it left them; restore the folder or start "
                      "the batch again without --resume");
}

// Copies the first `bytes` bytes of `from` to `to`, checking their hash.
void copy_prefix(const fs::path& from, const fs::path& to, const StreamState::File& f) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(from, ec);
    if (ec) refuse(from, "is missing");
    if (size < f.bytes) refuse(from, "is shorter than recorded (" + std::to_string(size) + " bytes, not " + std::to_string(f.bytes) + ")");
    std::FILE* in = std::fopen(from.c_str(), "rb");
    std::FILE* out = std::fopen(to.c_str(), "wb");
    if (!in || !out) {
        if (in) std::fclose(in);
        if (out) std::fclose(out);
        throw OutputError("--resume: cannot copy " + from.string() + " to " + to.string() + ": " + std::strerror(errno));
    }
    std::vector<char> buffer(1 << 20);
    std::uint64_t left = f.bytes, h = kFnv1aStart;
    bool ok = true;
    while (left > 0 && ok) {
        const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
        const std::size_t got = std::fread(buffer.data(), 1, want, in);
        ok = got == want && std::fwrite(buffer.data(), 1, got, out) == got;
        h = fnv1a64(h, std::string_view(buffer.data(), got));
        left -= got;
    }
    std::fclose(in);
    ok = std::fclose(out) == 0 && ok;
    if (!ok) throw OutputError("--resume: cannot copy " + from.string() + " to " + to.string());
    if (h != f.hash) refuse(from, "changed since the checkpoint was written (its first " + std::to_string(f.bytes) + " bytes differ)");
}

}  // namespace

std::string stream_state_text(const StreamState& s) {
    json files = json::array();
    for (const StreamState::File& f : s.files) files.push_back({{"name", f.name}, {"bytes", f.bytes}, {"hash", f.hash}});
    json listed = json::array();
    for (const InstanceSummary& i : s.totals.instances) listed.push_back(instance_summary_json(i));
    const RunSummary& t = s.totals;
    return json{{"dir", s.dir},
                {"folder", s.folder},
                {"instances", s.instances},
                {"files", files},
                {"certified", t.certified},
                {"uncertain", t.uncertain},
                {"boundary", t.boundary},
                {"verified", t.verified},
                {"by_taut", t.by_taut},
                {"family_arcs", t.family_arcs},
                {"stats", stats_json(t.stats)},
                {"listed", listed}}
        .dump();
}

StreamState stream_state_from_text(const std::string& text) {
    StreamState s;
    try {
        const json j = json::parse(text);
        j.at("dir").get_to(s.dir);
        j.at("folder").get_to(s.folder);
        j.at("instances").get_to(s.instances);
        for (const json& f : j.at("files"))
            s.files.push_back({f.at("name").get<std::string>(), f.at("bytes").get<std::uint64_t>(), f.at("hash").get<std::uint64_t>()});
        RunSummary& t = s.totals;
        j.at("certified").get_to(t.certified);
        j.at("uncertain").get_to(t.uncertain);
        j.at("boundary").get_to(t.boundary);
        j.at("verified").get_to(t.verified);
        j.at("by_taut").get_to(t.by_taut);
        j.at("family_arcs").get_to(t.family_arcs);
        t.stats = stats_from(j.at("stats"));
        for (const json& i : j.at("listed")) t.instances.push_back(instance_summary_from(i));
    } catch (const json::exception& e) {
        throw ConfigError(std::string("--resume: the checkpoint's record of the rows written cannot be read (") + e.what() + ")");
    }
    return s;
}

BatchStream::BatchStream(const Config& config, const ProblemCache& problems, OutputDir& out, const std::string& resumed,
                         Stop stop)
    : config_(config), problems_(problems), out_(out), stop_(std::move(stop)), per_(config.problems_per_instance()) {
    const std::vector<std::string> names = instance_row_files(config);
    if (resumed.empty()) {
        for (const std::string& n : names) state_.files.push_back({n, 0, kFnv1aStart});
        open_files(true);
        std::ostringstream head;
        write_batch_solutions_header(head);
        append(0, head.str());
        head.str("");
        write_instances_header(head, config.slack_cables);
        append(1, head.str());
        if (config.slack_cables) {
            head.str("");
            write_families_header(head, true);
            append(2, head.str());
        }
        return;
    }
    state_ = stream_state_from_text(resumed);
    if (state_.instances > config.lengths.size() || state_.files.size() != names.size())
        throw ConfigError("--resume: the checkpoint's record of the rows written does not fit this batch");
    for (std::size_t i = 0; i < names.size(); ++i)
        if (state_.files[i].name != names[i]) throw ConfigError("--resume: the checkpoint's record of the rows written does not fit this batch");
    // The killed run's folder (its DIR.tmp-*), else its DIR. The folder is removed once copied
    // when it is beside our DIR, whose lock we hold (no live run writes there).
    const fs::path killed = state_.folder, dir = state_.dir;
    std::error_code ec;
    const bool unfinished = killed.parent_path() == dir.parent_path() &&
                            killed.filename().string().rfind(dir.filename().string() + ".tmp-", 0) == 0 &&
                            killed != out.temp() && fs::is_directory(killed, ec);
    // File by file: a run killed while moving its files into DIR left some in each.
    for (const StreamState::File& f : state_.files)
        copy_prefix(unfinished && fs::exists(killed / f.name, ec) ? killed / f.name : dir / f.name, out.temp() / f.name, f);
    if (unfinished && dir == out.dir()) taken_over_ = killed;
    open_files(false);
}

BatchStream::~BatchStream() {
    for (Appender& a : files_)
        if (a.file) std::fclose(a.file);
}

void BatchStream::open_files(bool fresh) {
    for (StreamState::File& f : state_.files) {
        const fs::path path = out_.temp() / f.name;
        std::FILE* file = std::fopen(path.c_str(), fresh ? "wb" : "ab");
        if (!file) throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
        files_.push_back({file, &f});
    }
}

void BatchStream::append(std::size_t i, const std::string& text) {
    Appender& a = files_[i];
    if (std::fwrite(text.data(), 1, text.size(), a.file) != text.size())
        throw OutputError("cannot write " + (out_.temp() / a.record->name).string() + ": " + std::strerror(errno));
    a.record->bytes += text.size();
    a.record->hash = fnv1a64(a.record->hash, text);
}

void BatchStream::append_rows(const InstanceRows& rows, const std::vector<solve::DriveResult>& searches, RunSummary& totals,
                              std::uint64_t& written) {
    for (std::size_t f = 0; f < rows.files.size(); ++f) append(f, rows.files[f]);
    add_to_totals(rows.summary, totals);
    for (const solve::DriveResult& r : searches) totals.stats += r.stats;
    const std::size_t n = config_.lengths.size();
    if (totals.instances.size() < (n <= kListedInstances ? n : kTableRows)) totals.instances.push_back(rows.summary);
    ++written;
}

void BatchStream::add(std::size_t k, solve::DriveResult&& r) {
    held_.push_back(std::move(r));
    if (stopped_ != solve::StopReason::None || held_.size() < per_) return;
    const std::size_t instance = k / per_;
    std::optional<InstanceRows> rows;
    if (!held_.back().report.empty()) {  // reported by a worker
        rows = instance_rows_from_text(held_.back().report);
        if (rows->files.size() != files_.size()) throw ConfigError("an instance's rows from a worker do not fit this batch");
    } else {
        const model::LiftStop lift = [&](std::uint64_t boxes) {
            stopped_ = stop_ ? stop_(lift_boxes_ + boxes) : solve::StopReason::None;
            return stopped_ != solve::StopReason::None;
        };
        rows = make_instance_rows(config_, problems_, instance, held_, lift);
        if (!rows) return;  // held, for the checkpoint
    }
    lift_boxes_ += rows->lift_boxes;
    append_rows(*rows, held_, state_.totals, state_.instances);
    held_.clear();
    // A worker's lift is checked against the run's limits here, once made: the instances after
    // it are then held, as after a lift stopped here.
    if (stop_ && stopped_ == solve::StopReason::None) stopped_ = stop_(lift_boxes_);
}

void BatchStream::checkpointed() {
    out_.keep_on_failure();
    if (taken_over_.empty()) return;
    std::error_code ec;
    fs::remove_all(taken_over_, ec);
    taken_over_.clear();
}

std::string BatchStream::state() {
    for (Appender& a : files_)
        if (std::fflush(a.file) != 0 || ::fsync(::fileno(a.file)) != 0)
            throw OutputError("cannot write " + (out_.temp() / a.record->name).string() + ": " + std::strerror(errno));
    state_.dir = out_.dir().string();
    state_.folder = out_.temp().string();
    return stream_state_text(state_);
}

std::vector<solve::DriveState> BatchStream::unwritten(const std::vector<solve::DriveState>& all) const {
    std::vector<solve::DriveState> s;
    for (const solve::DriveResult& r : held_) s.push_back(r.state());
    s.insert(s.end(), all.begin(), all.end());
    return s;
}

void BatchStream::finish(const solve::BatchResult& result, RunSummary& summary) {
    RunSummary totals = state_.totals;
    std::uint64_t written = state_.instances;
    // The searches from first(): those held, then the driver's (a stopped search's, then those
    // it did not begin).
    std::vector<solve::DriveResult> searches;
    for (std::size_t k = first(); k < result.size; ++k) {
        const std::size_t j = k - first();
        searches.push_back(j < held_.size() ? held_[j] : result.instance(k));
        // After a stopped lift nothing more is lifted: those searches are not all reported.
        if (stopped_ != solve::StopReason::None) searches.back().stopped_by = stopped_;
        if (searches.size() < per_) continue;
        // A stopped search's lifts are not stoppable; after a stopped lift nothing is lifted.
        const std::optional<InstanceRows> rows =
            make_instance_rows(config_, problems_, k / per_, searches, {}, stopped_ == solve::StopReason::None);
        append_rows(*rows, searches, totals, written);
        searches.clear();
    }
    for (Appender& a : files_) {
        const bool ok = std::fclose(a.file) == 0;
        a.file = nullptr;
        if (!ok) throw OutputError("cannot write " + (out_.temp() / a.record->name).string() + ": " + std::strerror(errno));
        out_.add(a.record->name);
    }
    summary.certified = totals.certified, summary.uncertain = totals.uncertain;
    summary.boundary = totals.boundary, summary.verified = totals.verified;
    summary.by_taut = totals.by_taut, summary.family_arcs = totals.family_arcs;
    summary.stats = totals.stats;
    summary.instances = std::move(totals.instances);
    summary.instance_count = config_.lengths.size();
    summary.slack_cables = config_.slack_cables;
}

}  // namespace cdpr::io
