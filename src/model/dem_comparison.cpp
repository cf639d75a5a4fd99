#include "model/dem_comparison.hpp"

#include "core/math.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pendular::model {
using namespace pendular::core;

ModelConfig model_path_for(const DemCurves& run, ModelConfig base) {
    base.confining_pressure = run.confining_pressure;
    base.initial_pressure = run.confining_pressure;
    base.void_ratio_initial = run.void_ratio_initial();
    base.wet = run.wet;
    base.saturation_initial = run.wet ? std::clamp(run.saturation_initial, 0.0, 1.0) : 0.0;
    base.final_axial_strain = std::max(run.eps_axial.back(), 1e-4);
    return base;
}

std::vector<SeriesRow> triaxial_rows(const std::vector<SeriesRow>& rows) {
    std::vector<SeriesRow> out;
    for (const auto& r : rows)
        if (r.stage == "triaxial") out.push_back(r);
    return out;
}

CalibrationTarget calibration_target(const DemCurves& run, const ModelConfig& base, int points) {
    CalibrationTarget t;
    t.name = run.name;
    t.path = model_path_for(run, base);
    const double emax = run.eps_axial.back();
    for (int i = 1; i <= points; ++i) {
        const double e = emax * i / points;
        t.eps_axial.push_back(e);
        t.q.push_back(interpolate(run.eps_axial, run.q, e));
        t.eps_vol.push_back(interpolate(run.eps_axial, run.eps_vol, e));
    }
    return t;
}

std::vector<std::string> default_fit_keys(bool any_wet) {
    std::vector<std::string> keys{"phi_mu", "m", "lambda", "e_ref", "kn0", "kp0"};
    if (any_wet) {
        keys.push_back("f0");
        keys.push_back("c");
    }
    for (auto& k : keys) k = fit_parameter(k).key;
    return keys;
}

std::vector<std::string> parse_fit_keys(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    std::string k;
    while (std::getline(ss, k, ','))
        if (!k.empty()) out.push_back(fit_parameter(k).key);
    return out;
}

double scenario_value(const std::string& key, double si_value) {
    return key == "model.phi_mu" || key == "model.phi_0" ? rad_to_deg(si_value) : si_value;
}

Peak peak_of(const std::vector<double>& eps_axial, const std::vector<double>& q) {
    Peak p;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q[i] > p.q) p = {q[i], eps_axial[i]};
    return p;
}

double rms_q_difference(const DemCurves& run, const std::vector<SeriesRow>& model_rows) {
    std::vector<double> me, mq;
    for (const auto& r : model_rows) {
        me.push_back(r.eps_axial);
        mq.push_back(r.q);
    }
    double s2 = 0;
    for (std::size_t i = 0; i < run.eps_axial.size(); ++i) {
        const double dq = interpolate(me, mq, run.eps_axial[i]) - run.q[i];
        s2 += dq * dq;
    }
    return std::sqrt(s2 / static_cast<double>(run.eps_axial.size()));
}

} // namespace pendular::model
