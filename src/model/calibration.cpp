#include "model/calibration.hpp"

#include "core/error.hpp"
#include "model/loading_path.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace pendular::model {
using namespace pendular::core;

const std::vector<FitParameter>& fit_parameter_table() {
    static const std::vector<FitParameter> table = {
        {"model.phi_mu", &ModelConfig::phi_mu, deg_to_rad(5), deg_to_rad(60), false},
        {"model.phi_0", &ModelConfig::phi_0, deg_to_rad(1), deg_to_rad(60), false},
        {"model.m", &ModelConfig::m, 0.01, 10.0, true},
        {"model.lambda", &ModelConfig::lambda, 1e-4, 1.0, true},
        {"model.e_ref", &ModelConfig::e_ref, 0.1, 3.0, true},
        {"model.kn0", &ModelConfig::kn0, 1.0, 1e9, true},
        {"model.kp0", &ModelConfig::kp0, 1e-3, 1e9, true},
        {"model.f0", &ModelConfig::f0, 1e-9, 1.0, true},
        {"model.c", &ModelConfig::c, 1e-3, 100.0, true},
    };
    return table;
}

const FitParameter& fit_parameter(const std::string& key) {
    const std::string k = key.rfind("model.", 0) == 0 ? key : "model." + key;
    for (const auto& p : fit_parameter_table())
        if (p.key == k) return p;
    std::string known;
    for (const auto& p : fit_parameter_table()) known += (known.empty() ? "" : ", ") + p.key;
    throw InputError("--fit", "unknown parameter '" + key + "'; known: " + known);
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi) {
    if (x.empty()) return 0.0;
    if (xi <= x.front()) return y.front();
    if (xi >= x.back()) return y.back();
    const auto it = std::upper_bound(x.begin(), x.end(), xi);
    const std::size_t j = static_cast<std::size_t>(it - x.begin());
    const double t = (xi - x[j - 1]) / (x[j] - x[j - 1]);
    return y[j - 1] + t * (y[j] - y[j - 1]);
}

namespace {
/// Copies the fitted fields of `params` into the path set-up of a target.
ModelConfig merge(const ModelConfig& path, const ModelConfig& params,
                  const std::vector<FitParameter>& all) {
    ModelConfig c = path;
    for (const auto& p : all) c.*p.field = params.*p.field;
    return c;
}
} // namespace

std::vector<double> calibration_residuals(const ModelConfig& cfg,
                                          const std::vector<CalibrationTarget>& targets,
                                          const CalibrationOptions& opt,
                                          std::vector<TargetFit>* stats) {
    std::vector<double> r;
    if (stats) stats->clear();
    for (const auto& t : targets) {
        ModelConfig c = merge(t.path, cfg, fit_parameter_table());
        c.strain_increment = opt.strain_increment;
        c.output_every = 1;
        double emax = 0;
        for (double e : t.eps_axial) emax = std::max(emax, e);
        c.final_axial_strain = std::max(emax, 1e-4);
        double qs = 1e-30, vs = 1e-3;
        for (std::size_t i = 0; i < t.q.size(); ++i) {
            qs = std::max(qs, std::abs(t.q[i]));
            vs = std::max(vs, std::abs(t.eps_vol[i]));
        }
        TargetFit tf;
        tf.name = t.name;
        std::vector<double> x, q, v;
        try {
            const TestResult res = run_test(c);
            for (const auto& row : res.rows)
                if (row.stage == "triaxial") {
                    x.push_back(row.eps_axial);
                    q.push_back(row.q);
                    v.push_back(row.eps_vol);
                }
        } catch (const NumericalError&) {
            tf.ok = false;
        }
        double sq = 0, sv = 0;
        for (std::size_t i = 0; i < t.eps_axial.size(); ++i) {
            if (!tf.ok) {
                r.push_back(10.0);
                r.push_back(10.0);
                continue;
            }
            const double dq = interpolate(x, q, t.eps_axial[i]) - t.q[i];
            const double dv = interpolate(x, v, t.eps_axial[i]) - t.eps_vol[i];
            sq += dq * dq;
            sv += dv * dv;
            r.push_back(dq / qs);
            r.push_back(opt.volume_weight * dv / vs);
        }
        const double n = static_cast<double>(std::max<std::size_t>(1, t.eps_axial.size()));
        tf.rms_q = tf.ok ? std::sqrt(sq / n) : NAN;
        tf.rms_eps_vol = tf.ok ? std::sqrt(sv / n) : NAN;
        if (stats) stats->push_back(tf);
    }
    return r;
}

CalibrationResult calibrate(const ModelConfig& start, const std::vector<CalibrationTarget>& targets,
                            const CalibrationOptions& options) {
    if (targets.empty()) throw InputError("DEM_OUTDIR", "at least one triaxial curve is needed");
    std::vector<const FitParameter*> fp;
    for (const auto& k : options.keys) fp.push_back(&fit_parameter(k));
    const int np = static_cast<int>(fp.size());
    const bool tie =
        options.phi0_follows_phi_mu &&
        std::find(options.keys.begin(), options.keys.end(), "model.phi_0") == options.keys.end() &&
        std::find(options.keys.begin(), options.keys.end(), "phi_0") == options.keys.end();
    auto to_x = [&](const ModelConfig& c) {
        Eigen::VectorXd x(np);
        for (int i = 0; i < np; ++i) {
            double v = std::clamp(c.*fp[i]->field, fp[i]->lo, fp[i]->hi);
            x[i] = fp[i]->log_scale ? std::log(v) : v;
        }
        return x;
    };
    auto to_cfg = [&](const Eigen::VectorXd& x) {
        ModelConfig c = start;
        for (int i = 0; i < np; ++i) {
            const double v = fp[i]->log_scale ? std::exp(x[i]) : x[i];
            c.*fp[i]->field = std::clamp(v, fp[i]->lo, fp[i]->hi);
        }
        if (tie) c.phi_0 = c.phi_mu;
        return c;
    };
    auto residual = [&](const Eigen::VectorXd& x) {
        const auto r = calibration_residuals(to_cfg(x), targets, options);
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.data(), r.size()));
    };
    CalibrationResult res;
    Eigen::VectorXd x = to_x(start);
    for (int i = 0; i < np; ++i) res.start.push_back(start.*fp[i]->field);
    Eigen::VectorXd r = residual(x);
    double cost = 0.5 * r.squaredNorm();
    res.cost_start = cost;
    double mu = 1e-2;
    std::vector<bool> dead(np, false);
    for (int it = 0; it < options.max_iterations; ++it) {
        res.iterations = it + 1;
        Eigen::MatrixXd jac(r.size(), np);
        for (int i = 0; i < np; ++i) {
            Eigen::VectorXd xp = x;
            const double h = fp[i]->log_scale ? 1e-3 : 1e-3 * std::max(std::abs(x[i]), 1e-2);
            xp[i] += h;
            jac.col(i) = (residual(xp) - r) / h;
            dead[i] = jac.col(i).norm() < 1e-10;
        }
        const Eigen::MatrixXd jtj = jac.transpose() * jac;
        const Eigen::VectorXd g = jac.transpose() * r;
        bool improved = false;
        for (int tries = 0; tries < 10 && !improved; ++tries) {
            Eigen::MatrixXd a = jtj;
            for (int i = 0; i < np; ++i)
                a(i, i) += mu * std::max(jtj(i, i), 1e-12) + (dead[i] ? 1.0 : 0.0);
            const Eigen::VectorXd dx = a.ldlt().solve(-g);
            const Eigen::VectorXd xn = to_x(to_cfg(x + dx));
            const Eigen::VectorXd rn = residual(xn);
            const double cn = 0.5 * rn.squaredNorm();
            if (cn < cost) {
                improved = (cost - cn) > 1e-12 * cost;
                x = xn;
                r = rn;
                const double old = cost;
                cost = cn;
                mu = std::max(mu / 3.0, 1e-7);
                if (!improved || (old - cn) < 1e-9 * old) it = options.max_iterations;
                improved = true;
            } else {
                mu *= 4.0;
            }
        }
        if (!improved || g.norm() < 1e-12) break;
    }
    res.cost = cost;
    res.fitted = to_cfg(x);
    for (int i = 0; i < np; ++i) {
        res.values.push_back(res.fitted.*fp[i]->field);
        if (dead[i]) res.unidentified.push_back(fp[i]->key);
    }
    calibration_residuals(res.fitted, targets, options, &res.targets);
    return res;
}

} // namespace pendular::model
