#include "drivers/strain_rate_control.hpp"

#include <algorithm>

namespace pendular::drivers {

double AdaptiveStrainRate::next(double rate, double unbalanced, double tolerance, double ceiling) {
    const double u = unbalanced / tolerance;
    double factor = 1.0;
    if (u > hard_brake_above)
        factor = hard_cut;
    else if (u > brake_above)
        factor = cut;
    else if (u < raise_below)
        factor = raise;
    return std::clamp(rate * factor, floor_ratio * ceiling, ceiling);
}

} // namespace pendular::drivers
