#include "cdpr/io/pending_csv.hpp"

#include "cdpr/io/solutions_csv.hpp"
#include "cdpr/io/summary_json.hpp"

namespace cdpr::io {

namespace {

void write_header(std::ostream& out, const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i] << "_lo," << names[i] << "_hi";
    out << '\n';
}

void write_box(std::ostream& out, const interval::Box& b) {
    for (std::size_t i = 0; i < b.size(); ++i) out << (i ? "," : "") << csv_number(b[i].lo()) << ',' << csv_number(b[i].hi());
    out << '\n';
}

}  // namespace

void write_pending_csv(std::ostream& out, const std::vector<std::string>& names,
                       const std::vector<interval::Box>& boxes) {
    write_header(out, names);
    for (const interval::Box& b : boxes) write_box(out, b);
}

void write_batch_pending_csv(std::ostream& out, const std::vector<std::string>& names, std::size_t count,
                             const BoxesOf& boxes) {
    out << "instance,";
    write_header(out, names);
    for (std::size_t k = 0; k < count; ++k)
        for (const interval::Box& b : boxes(k)) {
            out << k << ',';
            write_box(out, b);
        }
}

void write_sub_problem_pending_csv(std::ostream& out, const std::vector<std::string>& names, std::size_t count,
                                   const BoxesOf& boxes, bool batch) {
    out << (batch ? "instance,taut," : "taut,");
    write_header(out, names);
    for (std::size_t p = 0; p < count; ++p)
        for (const interval::Box& b : boxes(p)) {
            if (batch) out << p / 4 << ',';
            out << kTautSets[p % 4] << ',';
            write_box(out, b);
        }
}

}  // namespace cdpr::io
