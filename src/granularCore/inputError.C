#include "inputError.H"

#include <cmath>
#include <sstream>

namespace granularCore
{

namespace
{
std::string str(double x)
{
    std::ostringstream os;
    os.precision(10);
    os << x;
    return os.str();
}
}


void requireFinite(const std::string& key, double value)
{
    if (!std::isfinite(value))
    {
        throw inputError(key, "must be a finite number, got " + str(value));
    }
}


void requirePositive(const std::string& key, double value)
{
    requireFinite(key, value);
    if (!(value > 0))
    {
        throw inputError(key, "must be > 0, got " + str(value));
    }
}


void requireInRange(const std::string& key, double value, double lo, double hi)
{
    requireFinite(key, value);
    if (value < lo || value > hi)
    {
        throw inputError
        (
            key,
            "must be in [" + str(lo) + ", " + str(hi) + "], got " + str(value)
        );
    }
}

} // End namespace granularCore
