#include "granpress/io/vtu.hpp"

#include <fmt/format.h>

#include "granpress/io/atomic_file.hpp"

namespace granpress::io {

void write_particles_vtu(const std::string& path, const dem::ParticleSnapshot& s) {
    AtomicFile f(path);
    auto& o = f.stream();
    const std::size_t n = s.radius.size();
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n";
    o << fmt::format("<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\">{:.17g}</DataArray>"
                     "<DataArray type=\"Float64\" Name=\"relative_density\" NumberOfTuples=\"1\">{:.17g}</DataArray>"
                     "</FieldData>\n", s.time, s.relative_density);
    o << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
    o << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& x : s.position) o << fmt::format("{:.10g} {:.10g} {:.10g}\n", x.x, x.y, x.z);
    o << "</DataArray></Points>\n";
    o << "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) o << k << '\n';
    o << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) o << k + 1 << '\n';
    o << "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) o << "1\n";  // VTK_VERTEX
    o << "</DataArray></Cells>\n";
    o << "<PointData Scalars=\"radius_m\" Vectors=\"velocity_m_per_s\" Tensors=\"stress_Pa\">\n";
    o << "<DataArray type=\"Float64\" Name=\"radius_m\" format=\"ascii\">\n";
    for (double r : s.radius) o << fmt::format("{:.10g}\n", r);
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity_m_per_s\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& v : s.velocity) o << fmt::format("{:.10g} {:.10g} {:.10g}\n", v.x, v.y, v.z);
    o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"coordination_number\" format=\"ascii\">\n";
    for (int c : s.coordination) o << c << '\n';
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"max_overlap_ratio\" format=\"ascii\">\n";
    for (double r : s.max_overlap_ratio) o << fmt::format("{:.10g}\n", r);
    // Per-particle Love–Weber stress, compression positive.
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"stress_Pa\" NumberOfComponents=\"9\" format=\"ascii\">\n";
    for (const auto& t : s.stress)
        o << fmt::format("{:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g}\n", t[0], t[1], t[2],
                         t[3], t[4], t[5], t[6], t[7], t[8]);
    o << "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    f.commit();
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
    AtomicFile f(path);
    auto& o = f.stream();
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& e : entries)
        o << fmt::format("<DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
    o << "</Collection>\n</VTKFile>\n";
    f.commit();
}

}  // namespace granpress::io
