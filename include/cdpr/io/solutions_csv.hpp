#pragma once
// solutions.csv: one row per solution in the input frame, sorted lexicographically by point
// (x1, y1, ..., tau3), ids from 1, numbers with 17 significant digits (they read back exactly).
// Columns: id, the 12 coordinates, status, width, residual, then lo and hi of each coordinate,
// then stability, eig1..eig3 (reduced Hessian, N/m), roll, pitch, yaw (degrees, about the base
// frame's axes), gx, gy, gz (G in the input frame, m) and boundary (the requested bounds the
// enclosure straddles, ';'-separated, e.g. "tau3>=0;x3>=4"; empty when inside), taut (the taut
// cables: 123, or 23, 13, 12 with search.slack_cables), slack1..slack3 (rho_j - |b_j - A_j| (m)
// of the slack cable, 0 for taut ones) and eig4 (the fourth eigenvalue with a slack cable, nan
// otherwise). New columns are
// appended, never inserted; kSolutionsCsvSchema counts the changes (summary.json "csv_schema").
// A batch run's file has four more columns first: instance (from 0), rho1, rho2, rho3 (its cable
// lengths); ids then count from 1 within each instance.
#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "cdpr/model/dgp_problem.hpp"

namespace cdpr::io {

// 2: the boundary column; 3: taut, slack1..slack3, eig4.
inline constexpr int kSolutionsCsvSchema = 3;

// Lexicographic order of the points (ties: certified first, then narrower).
void sort_by_point(std::vector<model::ReportedSolution>& solutions);

std::string solutions_csv_header();

// Writes the header and the rows, sorted by point whatever the order given.
void write_solutions_csv(std::ostream& out, std::vector<model::ReportedSolution> solutions);
// A batch: the solutions of instance k (sorted by point) have cable lengths lengths[k].
void write_batch_solutions_csv(std::ostream& out, const std::vector<std::vector<model::ReportedSolution>>& solutions,
                               const std::vector<std::array<double, 3>>& lengths);
// The same file a piece at a time: the header line, then each instance's rows (`sorted` by point).
void write_batch_solutions_header(std::ostream& out);
void write_instance_solutions(std::ostream& out, std::size_t instance, const std::array<double, 3>& lengths,
                              const std::vector<model::ReportedSolution>& sorted);

// A double with 17 significant digits (round-trip), as in every CSV this tool writes.
std::string csv_number(double v);

}  // namespace cdpr::io
