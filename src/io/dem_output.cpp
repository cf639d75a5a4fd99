#include "io/dem_output.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <toml++/toml.h>

namespace pendular::io {
using namespace pendular::core;

namespace {
std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
}
std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '"')) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || s[i] == '"')) ++i;
    return s.substr(i);
}
double number(const std::string& s) {
    try {
        return std::stod(s);
    } catch (...) {
        return NAN;
    }
}
} // namespace

int CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

CsvTable read_csv(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string(), "cannot read this file");
    CsvTable t;
    std::string line;
    while (std::getline(in, line)) {
        if (trim(line).empty() || line[0] == '#') continue;
        auto cells = split(line);
        for (auto& c : cells) c = trim(c);
        if (t.header.empty())
            t.header = cells;
        else
            t.rows.push_back(cells);
    }
    if (t.header.empty()) throw InputError(path.string(), "empty CSV file (no header row)");
    return t;
}

model::DemCurves read_dem_run(const std::filesystem::path& dir) {
    model::DemCurves run;
    run.dir = dir;
    run.name = std::filesystem::path(dir).lexically_normal().filename().string();
    if (run.name.empty()) run.name = std::filesystem::path(dir).parent_path().filename().string();
    const auto series = dir / "series.csv";
    const CsvTable t = read_csv(series);
    const int c_eps = t.column("eps_axial"), c_q = t.column("q");
    if (c_eps < 0 || c_q < 0)
        throw InputError(series.string(), "needs the columns eps_axial and q");
    const int c_stage = t.column("stage"), c_ev = t.column("eps_vol"),
              c_sr = t.column("saturation"), c_por = t.column("porosity"),
              c_c1 = t.column("cap_s1"), c_c2 = t.column("cap_s2"), c_wx = t.column("wall_xx"),
              c_wz = t.column("wall_zz");
    auto cell = [&](std::size_t i, int c) {
        return c >= 0 && static_cast<int>(t.rows[i].size()) > c ? number(t.rows[i][c]) : NAN;
    };
    std::vector<std::size_t> sel;
    if (c_stage >= 0) {
        for (std::size_t i = 0; i < t.rows.size(); ++i)
            if (static_cast<int>(t.rows[i].size()) > c_stage && t.rows[i][c_stage] == "triaxial")
                sel.push_back(i);
    }
    if (sel.empty()) {
        for (std::size_t i = 0; i < t.rows.size(); ++i)
            if (cell(i, c_eps) > 0) {
                if (sel.empty() && i > 0) sel.push_back(i - 1);
                sel.push_back(i);
            }
    }
    if (sel.size() < 2) throw InputError(series.string(), "fewer than two triaxial rows");
    const double e0 = cell(sel[0], c_eps), v0 = c_ev >= 0 ? cell(sel[0], c_ev) : 0.0;
    for (std::size_t i : sel) {
        const double e = cell(i, c_eps) - e0;
        if (std::isnan(e) || std::isnan(cell(i, c_q))) continue;           // incomplete row
        if (!run.eps_axial.empty() && e <= run.eps_axial.back()) continue; // keep increasing
        run.eps_axial.push_back(e);
        run.q.push_back(cell(i, c_q));
        run.eps_vol.push_back(c_ev >= 0 ? cell(i, c_ev) - v0 : 0.0);
        run.saturation.push_back(c_sr >= 0 ? cell(i, c_sr) : 0.0);
        if (c_c1 >= 0 && c_c2 >= 0) {
            run.cap_s1.push_back(cell(i, c_c1));
            run.cap_s2.push_back(cell(i, c_c2));
        }
    }
    // Initial state: summary.json, else the first triaxial row.
    run.porosity_initial = cell(sel[0], c_por);
    run.saturation_initial = c_sr >= 0 ? cell(sel[0], c_sr) : 0.0;
    std::string mode;
    if (std::ifstream js(dir / "summary.json"); js) {
        try {
            nlohmann::json j = nlohmann::json::parse(js);
            if (j.contains("porosity_initial") && std::isnan(run.porosity_initial))
                run.porosity_initial = j["porosity_initial"].get<double>();
            if (j.contains("saturation_initial") && c_sr < 0)
                run.saturation_initial = j["saturation_initial"].get<double>();
        } catch (const std::exception&) {
            throw InputError((dir / "summary.json").string(), "is not valid JSON");
        }
    }
    if (std::filesystem::exists(dir / "scenario.resolved.toml")) {
        try {
            const auto tbl = toml::parse_file((dir / "scenario.resolved.toml").string());
            // A [[stage]] list's last triaxial stage sets its own lateral stress; else the
            // protocol's confining pressure is the triaxial's.
            if (auto v = tbl["protocol"]["confining_pressure"].value<double>())
                run.confining_pressure = *v;
            if (const auto* stages = tbl["stage"].as_array())
                for (const auto& st : *stages)
                    if (const auto* stage = st.as_table();
                        stage && (*stage)["kind"].value<std::string>() == std::string("triaxial"))
                        if (auto v = (*stage)["lateral_stress"].value<double>())
                            run.confining_pressure = *v;
            if (auto v = tbl["capillary"]["mode"].value<std::string>()) mode = *v;
        } catch (const toml::parse_error& e) {
            throw InputError((dir / "scenario.resolved.toml").string(),
                             std::string("TOML error: ") + std::string(e.description()));
        }
    }
    if (run.confining_pressure <= 0 && c_wx >= 0 && c_wz >= 0)
        run.confining_pressure = 0.5 * (cell(sel[0], c_wx) + cell(sel[0], c_wz));
    if (!(run.confining_pressure > 0))
        throw InputError(dir.string(), "confining pressure not found (scenario.resolved.toml "
                                       "protocol.confining_pressure or wall_xx/wall_zz columns)");
    if (std::isnan(run.porosity_initial))
        throw InputError(dir.string(), "initial porosity not found (porosity column or "
                                       "summary.json porosity_initial)");
    if (std::isnan(run.saturation_initial)) run.saturation_initial = 0.0;
    run.wet = mode.empty() ? run.saturation_initial > 0 : mode != "dry";
    return run;
}

} // namespace pendular::io
