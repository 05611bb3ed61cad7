#include "concentrationProfile.H"
#include "inputError.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granularCore
{

namespace
{
constexpr double inf = std::numeric_limits<double>::infinity();
}


double concentrationProfile::segment::at(double z) const
{
    if (!std::isfinite(z0) || !std::isfinite(z1) || z1 == z0)
    {
        return c0;  // constant segment (c0 == c1)
    }
    const double t = (z - z0)/(z1 - z0);
    return c0 + (c1 - c0)*std::clamp(t, 0.0, 1.0);
}


concentrationProfile::concentrationProfile(std::vector<segment> s)
:
    segments_(std::move(s))
{}


concentrationProfile concentrationProfile::uniform(double value)
{
    requireInRange("concentration.value", value, 0, 1);
    return concentrationProfile({{-inf, inf, value, value}});
}


concentrationProfile concentrationProfile::step
(
    double zStep,
    double below,
    double above
)
{
    requireFinite("concentration.zStep", zStep);
    requireInRange("concentration.below", below, 0, 1);
    requireInRange("concentration.above", above, 0, 1);
    return concentrationProfile
    ({
        {-inf, zStep, below, below},
        {zStep, inf, above, above}
    });
}


concentrationProfile concentrationProfile::table
(
    const std::vector<double>& z,
    const std::vector<double>& C,
    const std::string& source
)
{
    if (z.size() != C.size())
    {
        throw inputError(source, "z and C have different lengths");
    }
    if (z.empty())
    {
        throw inputError(source, "table is empty");
    }
    for (std::size_t k = 0; k < z.size(); ++k)
    {
        const std::string key = source + " entry " + std::to_string(k + 1);
        requireFinite(key + " (z)", z[k]);
        requireInRange(key + " (C_i)", C[k], 0, 1);
        if (k > 0 && !(z[k] > z[k-1]))
        {
            throw inputError(key + " (z)", "z must increase strictly");
        }
    }

    std::vector<segment> s;
    s.push_back({-inf, z.front(), C.front(), C.front()});
    for (std::size_t k = 0; k + 1 < z.size(); ++k)
    {
        s.push_back({z[k], z[k+1], C[k], C[k+1]});
    }
    s.push_back({z.back(), inf, C.back(), C.back()});
    return concentrationProfile(std::move(s));
}


const concentrationProfile::segment& concentrationProfile::find(double z) const
{
    // First segment whose end lies above z (right-continuous)
    auto it = std::upper_bound
    (
        segments_.begin(), segments_.end(), z,
        [](double v, const segment& sg) { return v < sg.z1; }
    );
    if (it == segments_.end())
    {
        --it;
    }
    return *it;
}


double concentrationProfile::value(double z) const
{
    return find(z).at(z);
}


double concentrationProfile::valueAbove(double z) const
{
    return find(z).at(z);
}


double concentrationProfile::valueBelow(double z) const
{
    // Last segment whose start lies below z
    auto it = std::lower_bound
    (
        segments_.begin(), segments_.end(), z,
        [](const segment& sg, double v) { return sg.z0 < v; }
    );
    if (it != segments_.begin())
    {
        --it;
    }
    return it->at(z);
}


double concentrationProfile::integral(double a, double b) const
{
    if (b < a)
    {
        return -integral(b, a);
    }
    // Start at the segment holding a and walk up to b: O(log n + k)
    auto it = std::upper_bound
    (
        segments_.begin(), segments_.end(), a,
        [](double v, const segment& sg) { return v < sg.z1; }
    );
    double sum = 0;
    for (; it != segments_.end() && it->z0 < b; ++it)
    {
        const double lo = std::max(a, it->z0);
        const double hi = std::min(b, it->z1);
        if (hi > lo)
        {
            // The segment is linear: the trapezoid rule is exact
            sum += 0.5*(it->at(lo) + it->at(hi))*(hi - lo);
        }
    }
    return sum;
}


std::vector<double> concentrationProfile::breakpoints(double a, double b) const
{
    std::vector<double> z;
    for (std::size_t k = 1; k < segments_.size(); ++k)
    {
        const double zk = segments_[k].z0;
        if (zk > a && zk < b)
        {
            z.push_back(zk);
        }
    }
    return z;
}


double concentrationProfile::minValue(double a, double b) const
{
    double m = std::min(valueAbove(a), valueBelow(b));
    for (double z : breakpoints(a, b))
    {
        m = std::min({m, valueBelow(z), valueAbove(z)});
    }
    return m;
}


double concentrationProfile::maxValue(double a, double b) const
{
    double m = std::max(valueAbove(a), valueBelow(b));
    for (double z : breakpoints(a, b))
    {
        m = std::max({m, valueBelow(z), valueAbove(z)});
    }
    return m;
}

} // End namespace granularCore
