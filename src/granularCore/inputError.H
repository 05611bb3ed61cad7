/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::inputError

Description
    The one exception type of granularCore. It carries the name of the input
    that was wrong (for example "muI.rockRock.mu1"), so that the OpenFOAM
    front ends can turn it into a FatalIOError naming the dictionary key and
    the file, and plain C++ callers can print a message that says which value
    was rejected and why.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_inputError_H
#define granularCore_inputError_H

#include <stdexcept>
#include <string>

namespace granularCore
{

class inputError
:
    public std::invalid_argument
{
    std::string key_;

public:

    inputError(const std::string& key, const std::string& what)
    :
        std::invalid_argument(key + ": " + what),
        key_(key)
    {}

    //- The name of the rejected input
    const std::string& key() const noexcept
    {
        return key_;
    }
};


//- Throw inputError(key, ...) unless value is finite and > 0
void requirePositive(const std::string& key, double value);

//- Throw inputError(key, ...) unless value is finite and in [lo, hi]
void requireInRange(const std::string& key, double value, double lo, double hi);

//- Throw inputError(key, ...) unless value is finite
void requireFinite(const std::string& key, double value);

} // End namespace granularCore

#endif
