#include "granpress/io/packing.hpp"

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/csv.hpp"

namespace granpress::io {

std::vector<dem::SphereSpec> read_packing_csv(const std::string& path) {
    const CsvData data = read_csv(path);
    const auto x = data.numbers("x_m"), y = data.numbers("y_m"), z = data.numbers("z_m"), r = data.numbers("radius_m");
    std::vector<dem::SphereSpec> out;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (!(r[k] > 0.0)) throw InputError(fmt::format("{}:{}: radius_m must be positive", path, k + 2));
        out.push_back({{x[k], y[k], z[k]}, r[k]});
    }
    if (out.empty()) throw InputError(fmt::format("{}: no spheres", path));
    return out;
}

void write_packing_csv(const std::string& path, const std::vector<dem::SphereSpec>& bed) {
    CsvTable t{{"x_m", "y_m", "z_m", "radius_m"}, {}};
    for (const auto& s : bed) t.add_row({s.position.x, s.position.y, s.position.z, s.radius});
    write_csv(path, t);
}

void write_lammps_data(const std::string& path, const std::vector<dem::SphereSpec>& bed, double die_radius,
                       double height, double density, const std::string& title) {
    AtomicFile f(path);
    auto& o = f.stream();
    // LAMMPS "units si", atom_style sphere: atom-ID atom-type diameter density x y z.
    o << fmt::format("LAMMPS data file (atom_style sphere, units si): {}\n\n", title);
    o << fmt::format("{} atoms\n1 atom types\n\n", bed.size());
    o << fmt::format("{:.17g} {:.17g} xlo xhi\n", -die_radius, die_radius);
    o << fmt::format("{:.17g} {:.17g} ylo yhi\n", -die_radius, die_radius);
    o << fmt::format("{:.17g} {:.17g} zlo zhi\n\n", 0.0, height);
    o << "Atoms # sphere\n\n";
    for (std::size_t k = 0; k < bed.size(); ++k)
        o << fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", k + 1, 2.0 * bed[k].radius, density,
                         bed[k].position.x, bed[k].position.y, bed[k].position.z);
    f.commit();
}

}  // namespace granpress::io
