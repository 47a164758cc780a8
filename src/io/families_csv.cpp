#include "cdpr/io/families_csv.hpp"

#include "cdpr/model/platform_pose.hpp"
#include "cdpr/io/solutions_csv.hpp"

namespace cdpr::io {

void write_families_csv(std::ostream& out, const std::vector<std::vector<model::OneTautFamily>>& families,
                        const std::vector<model::Instance>& instances, bool batch) {
    write_families_header(out, batch);
    for (std::size_t k = 0; k < families.size(); ++k) write_instance_families(out, k, families[k], instances[k], batch);
}

void write_families_header(std::ostream& out, bool batch) {
    if (batch) out << "instance,rho1,rho2,rho3,";
    out << "family,cable,kind,status,full,theta_from_lo,theta_from_hi,theta_to_lo,theta_to_hi";
    for (const char* n : model::kUnknownNames) out << ',' << n;
    out << ",gx,gy,gz,roll,pitch,yaw,stability\n";
}

void write_instance_families(std::ostream& out, std::size_t k, const std::vector<model::OneTautFamily>& families,
                             const model::Instance& in, bool batch) {
    for (std::size_t id = 0; id < families.size(); ++id) {
        const model::OneTautFamily& f = families[id];
        for (const model::ThetaArc& a : f.arcs.empty() ? std::vector<model::ThetaArc>{model::ThetaArc{}} : f.arcs) {
            if (batch)
                out << k << ',' << csv_number(in.lengths[0]) << ',' << csv_number(in.lengths[1]) << ','
                    << csv_number(in.lengths[2]) << ',';
            const double mid = f.free_rotation ? 0.0 : a.full ? 0.0 : 0.5 * (a.from.mid() + a.to.mid());
            const std::array<model::Vec3, 3> b = model::one_taut_pose(in, f, mid);
            out << id + 1 << ',' << f.cable + 1 << ',' << (f.free_rotation ? "free" : f.hanging ? "hanging" : "inverted")
                << ',' << (f.certified ? "certified" : "uncertain") << ',' << (a.full || f.free_rotation ? 1 : 0);
            for (const double v : {a.from.lo(), a.from.hi(), a.to.lo(), a.to.hi()}) out << ',' << csv_number(v);
            for (const model::Vec3& p : b)
                for (int c = 0; c < 3; ++c) out << ',' << csv_number(p(c));
            for (int i = 0; i < 3; ++i) out << ',' << csv_number(i == f.cable ? in.robot.load.norm() : 0.0);
            const Eigen::Matrix3d R = model::platform_rotation(in.robot.platform, b);
            const model::Vec3 g = b[0] + R * (in.robot.center_of_mass - in.robot.platform[0]);
            for (int c = 0; c < 3; ++c) out << ',' << csv_number(g(c));
            const model::Vec3 rpy = model::roll_pitch_yaw(R) * model::kDegreesPerRadian;
            for (int c = 0; c < 3; ++c) out << ',' << csv_number(rpy(c));
            out << ',' << (f.hanging || f.free_rotation ? "neutral" : "unstable") << '\n';
        }
    }
}

}  // namespace cdpr::io
