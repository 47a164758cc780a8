#pragma once
// The solutions as a table for the terminal. By default 99 columns wide: id, status, G (m), the
// platform's roll, pitch, yaw (degrees), the tensions (N), stability. `wide` (--wide): id,
// status, the 12 coordinates to 4 decimals, width, residual, stability and the eigenvalues of the
// reduced Hessian (N/m). Both end with the boundary flags of a solution that has them.
#include <ostream>
#include <vector>

#include "cdpr/io/summary_json.hpp"
#include "cdpr/model/dgp_problem.hpp"

namespace cdpr::app {

// Rows in the order given (pass them sorted, as solutions.csv is: ids match).
void print_solution_table(std::ostream& out, const std::vector<model::ReportedSolution>& solutions, bool wide = false);
// A batch run: one row per instance (lengths, status, solution counts, boxes), at most `rows`
// rows (then a line saying how many more are in instances.csv).
// The first `rows` of `instances` (the first of `count`).
void print_instance_table(std::ostream& out, const std::vector<io::InstanceSummary>& instances, std::size_t count,
                          std::size_t rows = 50);

}  // namespace cdpr::app
