#include "io/fabric_writer.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>

namespace pendular::io {
using namespace pendular::core;

void write_fabric_csv(const std::string& path, const FabricSnapshot& f, double eps_axial) {
    std::ofstream out(path);
    if (!out) throw OutputError(path, std::strerror(errno));
    out << fmt::format("# fabric at eps_axial = {:.6g}; theta = angle of the normal from Y; "
                       "{} contacts, {} menisci\n",
                       eps_axial, f.contacts.total, f.menisci.total);
    out << "theta_min,theta_max,theta_mid,contacts_count,contacts_p,contacts_p_error,contacts_fl,"
           "menisci_count,menisci_p,menisci_p_error,menisci_fl\n";
    const auto& c = f.contacts;
    const auto& m = f.menisci;
    for (std::size_t b = 0; b + 1 < c.theta_edges.size(); ++b) {
        out << fmt::format("{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g}\n",
                           c.theta_edges[b], c.theta_edges[b + 1],
                           0.5 * (c.theta_edges[b] + c.theta_edges[b + 1]), c.count[b],
                           c.density[b], c.density_error[b], c.mean_fl[b], m.count[b], m.density[b],
                           m.density_error[b], m.mean_fl[b]);
    }
    require_written(out, path);
}

} // namespace pendular::io
