/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::concentrationProfile

Description
    An ice concentration profile C_i(z) through a layer: uniform, a sharp
    step, or a table linearly interpolated between its points (held constant
    beyond its ends). Internally every kind is a piecewise-linear function
    that may jump at segment ends; breakpoints() lists those ends so that
    the column discretisation can integrate exactly across steps, and
    integral() is exact for the piecewise-linear shape, which the lithostatic
    pressure needs.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_concentrationProfile_H
#define granularCore_concentrationProfile_H

#include <string>
#include <vector>

namespace granularCore
{

class concentrationProfile
{
    //- Segment [z0, z1] on which C varies linearly from c0 to c1.
    //  Segments are contiguous; the first starts at -inf, the last ends at
    //  +inf (there C is constant).
    struct segment
    {
        double z0, z1, c0, c1;
        double at(double z) const;
    };

    std::vector<segment> segments_;

    explicit concentrationProfile(std::vector<segment> s);

    const segment& find(double z) const;

public:

    //- C_i = value everywhere
    static concentrationProfile uniform(double value);

    //- C_i = below for z < zStep, above for z > zStep
    static concentrationProfile step(double zStep, double below, double above);

    //- Linear interpolation in (z, C) with z strictly increasing;
    //  constant beyond the ends. Errors name "<source> line/entry k".
    static concentrationProfile table
    (
        const std::vector<double>& z,
        const std::vector<double>& C,
        const std::string& source = "table"
    );

    //- C_i at z (right-continuous at a step)
    double value(double z) const;

    //- One-sided values at z (they differ only at a step)
    double valueBelow(double z) const;
    double valueAbove(double z) const;

    //- Exact integral of C_i over [a, b]
    double integral(double a, double b) const;

    //- Segment ends strictly inside (a, b), ascending
    std::vector<double> breakpoints(double a, double b) const;

    //- Smallest and largest value over [a, b]
    double minValue(double a, double b) const;
    double maxValue(double a, double b) const;
};

} // End namespace granularCore

#endif
