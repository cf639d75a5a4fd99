#pragma once
/// The adaptive axial strain rate of a quasi-static triaxial test, adapted at each equilibrium
/// check from the unbalanced force u (as a fraction of its tolerance): held while u is within
/// [0.3, 0.5], raised by 10 % below, cut to 0.7 of itself above 0.5 and to a quarter above 0.7.
///
/// The unbalanced force grows roughly in proportion to the rate, so the band holds it near 0.4
/// of the tolerance. The margin above it is for slip events, which lift the unbalanced force
/// by up to about half the tolerance for a few hundred steps whatever the rate; braking hard
/// from 0.7 on keeps the rate's share of a rising event small (a band of [0.4, 0.7] braking
/// hard only above the tolerance let the events of a 10 000-sphere triaxial reach 1.4 times
/// the tolerance: docs/decisions/adaptive-strain-rate.md).

namespace pendular::drivers {

struct AdaptiveStrainRate {
    static constexpr double raise_below = 0.3;      ///< u below which the rate rises
    static constexpr double brake_above = 0.5;      ///< u above which it is cut
    static constexpr double hard_brake_above = 0.7; ///< u above which it is cut hard
    static constexpr double raise = 1.1, cut = 0.7, hard_cut = 0.25; ///< factors per check
    static constexpr double floor_ratio = 1e-3; ///< floor of the rate / its ceiling: a slip
                                                ///< event cannot stall the test

    /// The rate after a check that measured `unbalanced` (1/s), from the current `rate`, the
    /// unbalanced-force `tolerance` and the largest rate allowed, `ceiling` (1/s).
    static double next(double rate, double unbalanced, double tolerance, double ceiling);
};

} // namespace pendular::drivers
