#include "io/vtk_writer.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <type_traits>

namespace pendular::io {
using namespace pendular::core;

namespace {

const char* const parts[3] = {"spheres", "interactions", "walls"};

std::string frame_name(const char* part, long step) {
    return fmt::format("vtk/{}_{:010d}.vtp", part, step);
}

std::ofstream open_out(const std::filesystem::path& path) {
    std::ofstream out(path);
    if (!out) throw OutputError(path.string(), std::strerror(errno));
    return out;
}

void head(std::ostream& o, std::size_t points, const char* cell_kind, std::size_t cells) {
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n"
      << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
                     "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                     points, std::string(cell_kind) == "Verts" ? cells : 0,
                     std::string(cell_kind) == "Lines" ? cells : 0,
                     std::string(cell_kind) == "Polys" ? cells : 0);
}

void tail(std::ostream& o) {
    o << "</Piece>\n</PolyData>\n</VTKFile>\n";
}

void vec_array(std::ostream& o, const char* name, const std::vector<Vec3>& v) {
    o << "<DataArray type=\"Float64\" Name=\"" << name
      << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& x : v) o << fmt::format("{:.17g} {:.17g} {:.17g}\n", x[0], x[1], x[2]);
    o << "</DataArray>\n";
}

template <class T>
void scalar_array(std::ostream& o, const char* type, const char* name, const std::vector<T>& v) {
    o << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (const T& x : v) {
        if constexpr (std::is_integral_v<T>)
            o << x << "\n";
        else
            o << fmt::format("{:.17g}\n", x);
    }
    o << "</DataArray>\n";
}

void points(std::ostream& o, const std::vector<Vec3>& x) {
    o << "<Points>\n";
    vec_array(o, "Points", x);
    o << "</Points>\n";
}

void cells(std::ostream& o, const char* kind, const std::vector<std::int64_t>& conn,
           const std::vector<std::int64_t>& offsets) {
    o << "<" << kind << ">\n";
    scalar_array(o, "Int64", "connectivity", conn);
    scalar_array(o, "Int64", "offsets", offsets);
    o << "</" << kind << ">\n";
}

void write_spheres(const std::filesystem::path& path, const Simulation& sim) {
    const auto& p = sim.particles;
    const auto& t = sim.pairs;
    std::vector<std::int64_t> coordination(p.size(), 0), conn(p.size()), off(p.size());
    for (std::size_t c = 0; c < t.size(); ++c)
        if (t.gap[c] < 0.0) ++coordination[t.i[c]], ++coordination[t.j[c]];
    for (std::size_t k = 0; k < p.size(); ++k)
        conn[k] = std::int64_t(k), off[k] = std::int64_t(k + 1);
    auto o = open_out(path);
    head(o, p.size(), "Verts", p.size());
    points(o, p.x);
    o << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    scalar_array(o, "Float64", "radius", p.radius);
    vec_array(o, "velocity", p.v);
    vec_array(o, "force", p.f);
    scalar_array(o, "Int64", "coordination", coordination);
    o << "</PointData>\n";
    cells(o, "Verts", conn, off);
    tail(o);
    require_written(o, path.string());
}

void write_interactions(const std::filesystem::path& path, const Simulation& sim) {
    const auto& p = sim.particles;
    const auto& t = sim.pairs;
    std::vector<std::int64_t> conn, off, kind;
    std::vector<Vec3> fc;
    std::vector<double> fcap, vol;
    for (std::size_t c = 0; c < t.size(); ++c) {
        const int k = (t.gap[c] < 0.0 ? vtk_contact : 0) | (t.bridge[c] ? vtk_meniscus : 0);
        if (k == 0) continue;
        conn.push_back(t.i[c]);
        conn.push_back(t.j[c]);
        off.push_back(std::int64_t(conn.size()));
        kind.push_back(k);
        fc.push_back(t.contact_force(c));
        fcap.push_back(t.f_cap[c]);
        vol.push_back(t.bridge_volume[c]);
    }
    auto o = open_out(path);
    head(o, p.size(), "Lines", kind.size());
    points(o, p.x);
    o << "<CellData Scalars=\"kind\" Vectors=\"contact_force\">\n";
    vec_array(o, "contact_force", fc);
    scalar_array(o, "Float64", "capillary_force", fcap);
    scalar_array(o, "Float64", "bridge_volume", vol);
    scalar_array(o, "Int64", "kind", kind);
    o << "</CellData>\n";
    cells(o, "Lines", conn, off);
    tail(o);
    require_written(o, path.string());
}

void write_walls(const std::filesystem::path& path, const Simulation& sim) {
    const WallSet& w = sim.walls;
    std::vector<Vec3> x;
    std::vector<std::int64_t> conn, off;
    std::vector<double> stress, force;
    for (int k = 0; k < WallSet::count; ++k) {
        const int a = WallSet::axis_of(k), b = (a + 1) % 3, c = (a + 2) % 3;
        const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (const auto& uv : corners) {
            Vec3 q;
            q[a] = w.position[k];
            q[b] = w.position[2 * b + int(uv[0])];
            q[c] = w.position[2 * c + int(uv[1])];
            if (w.periodic()) { // the cell's faces, tilted: o + H s
                Vec3 s;
                s[a] = WallSet::side_of(k);
                s[b] = uv[0];
                s[c] = uv[1];
                q = Vec3(w.position[0], w.position[2], w.position[4]) + w.cell_matrix() * s;
            }
            conn.push_back(std::int64_t(x.size()));
            x.push_back(q);
        }
        off.push_back(std::int64_t(conn.size()));
        stress.push_back(w.stress(k));
        force.push_back(w.force[k]);
    }
    auto o = open_out(path);
    head(o, x.size(), "Polys", WallSet::count);
    points(o, x);
    o << "<CellData Scalars=\"stress\">\n";
    scalar_array(o, "Float64", "stress", stress);
    scalar_array(o, "Float64", "force", force);
    o << "</CellData>\n";
    cells(o, "Polys", conn, off);
    tail(o);
    require_written(o, path.string());
}

} // namespace

VtkWriter::VtkWriter(std::filesystem::path outdir) : outdir_(std::move(outdir)) {
    std::filesystem::create_directories(outdir_ / "vtk");
}

void VtkWriter::write(const Simulation& sim) {
    write_spheres(outdir_ / frame_name(parts[0], sim.step), sim);
    write_interactions(outdir_ / frame_name(parts[1], sim.step), sim);
    write_walls(outdir_ / frame_name(parts[2], sim.step), sim);
    while (!frames_.empty() && frames_.back().first >= sim.step) frames_.pop_back();
    frames_.emplace_back(sim.step, sim.time);
    write_collections();
}

std::vector<std::filesystem::path> VtkWriter::collections() const {
    std::vector<std::filesystem::path> out;
    for (const char* part : parts) out.push_back(outdir_ / (std::string(part) + ".pvd"));
    return out;
}

void VtkWriter::write_collections() const {
    for (const char* part : parts) {
        const std::filesystem::path path = outdir_ / (std::string(part) + ".pvd");
        auto o = open_out(path);
        o << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          << "<Collection>\n";
        for (const auto& [step, time] : frames_)
            o << fmt::format("<DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                             time, frame_name(part, step));
        o << "</Collection>\n</VTKFile>\n";
        require_written(o, path.string());
    }
}

} // namespace pendular::io
