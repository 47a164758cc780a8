#pragma once
// families.csv (search.slack_cables): the one-cable families (model/one_taut_families.hpp), one
// row per arc: family (from 1, per instance), cable (the taut one, 1..3), kind (hanging,
// inverted, free: G' = B_i', any orientation about b_i), status (certified, uncertain), full (1:
// the whole circle), theta_from_lo, theta_from_hi, theta_to_lo, theta_to_hi (the arc runs
// counterclockwise about the load from `from` to `to`, radians, enclosures), then the pose at the
// arc's middle: x1..z3, tau1..tau3 (the taut cable's is |load|), gx, gy, gz, roll, pitch, yaw, and
// stability (hanging: neutral, stable in tilt and free to turn about the cable's line; inverted:
// unstable; free: neutral). A batch run's file has instance, rho1, rho2, rho3 first.
#include <array>
#include <ostream>
#include <vector>

#include "cdpr/model/one_taut_families.hpp"

namespace cdpr::io {

void write_families_csv(std::ostream& out, const std::vector<std::vector<model::OneTautFamily>>& families,
                        const std::vector<model::Instance>& instances, bool batch);
// The same file a piece at a time: the header line, then each instance's rows.
void write_families_header(std::ostream& out, bool batch);
void write_instance_families(std::ostream& out, std::size_t k, const std::vector<model::OneTautFamily>& families,
                             const model::Instance& instance, bool batch);

}  // namespace cdpr::io
