#include "cdpr/io/pending_csv.hpp"

#include "cdpr/io/solutions_csv.hpp"

namespace cdpr::io {

void write_pending_csv(std::ostream& out, const std::vector<std::string>& names,
                       const std::vector<interval::Box>& boxes) {
    for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i] << "_lo," << names[i] << "_hi";
    out << '\n';
    for (const interval::Box& b : boxes) {
        for (std::size_t i = 0; i < b.size(); ++i)
            out << (i ? "," : "") << csv_number(b[i].lo()) << ',' << csv_number(b[i].hi());
        out << '\n';
    }
}

}  // namespace cdpr::io
