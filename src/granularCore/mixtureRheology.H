/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::mixtureRheology

Description
    The contact-probability mixture rheology of Cui et al.: mixture diameter
    and density (concentration-weighted, after Tripathi & Khakhar 2011),

        d = C_i d_i + C_r d_r,   rho = C_i rho_i + C_r rho_r,

    and the mixture mu(I) coefficients (Eq. 2) as the contact-probability
    weighted sum of the single-phase fits for ice-ice, rock-rock and rock-ice
    contacts:

        mu1bar = p_ii mu1_i + p_rr mu1_r + p_ri mu1_ri   (likewise mu2, I0)

    A one-species material is the special case of a mixture whose both
    species and all three contact laws are the same; oneSpecies() builds it.

    For comparison with the older rock-ice models (one species whose
    coefficients are the concentration-weighted sums of the single-phase
    ones, e.g. Pudasaini & Krautblatter 2014) the weights can be switched
    to the concentrations: mu1 = C_i mu1_i + C_r mu1_r (likewise mu2, I0);
    the rock-ice law is then unused.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_mixtureRheology_H
#define granularCore_mixtureRheology_H

#include "muILaw.H"
#include "contactProbability.H"

#include <string>

namespace granularCore
{

//- Diameter and density of one grain species
struct species
{
    double d = 0;
    double rho = 0;

    //- Throw inputError naming "<name>.d" / "<name>.rho" unless both > 0
    void validate(const std::string& name) const;
};


class mixtureRheology
{
public:

    //- Weights of the contact laws in the mixture law
    enum class weighting
    {
        contactProbability,     //!< Eq. 2 with Eqs. 3-5 (the default)
        concentration           //!< C_i law_ii + C_r law_rr
    };

private:

    species rock_, ice_;
    muILaw rockRock_, iceIce_, rockIce_;
    weighting weighting_ = weighting::contactProbability;

public:

    //- Construct and validate. Names in errors: species.rock.d,
    //  muI.rockRock.mu1, ... (the dictionary keys of granularProperties)
    mixtureRheology
    (
        const species& rock,
        const species& ice,
        const muILaw& rockRock,
        const muILaw& iceIce,
        const muILaw& rockIce
    );

    //- A single species: the same grain and law for every contact.
    //  grainName and lawName are the input names used in errors
    //  (for example "species.ice" and "muI.iceIce").
    static mixtureRheology oneSpecies
    (
        const species& grain,
        const muILaw& law,
        const std::string& grainName = "species.grain",
        const std::string& lawName = "muI.grain"
    );

    const species& rock() const noexcept { return rock_; }
    const species& ice() const noexcept { return ice_; }
    const muILaw& rockRock() const noexcept { return rockRock_; }
    const muILaw& iceIce() const noexcept { return iceIce_; }
    const muILaw& rockIce() const noexcept { return rockIce_; }

    //- Size ratio R = d_r/d_i
    double sizeRatio() const noexcept { return rock_.d/ice_.d; }

    //- Mixture diameter d(C_i)
    double diameter(double Ci) const noexcept
    {
        return Ci*ice_.d + (1 - Ci)*rock_.d;
    }

    //- Mixture grain density rho(C_i)
    double density(double Ci) const noexcept
    {
        return Ci*ice_.rho + (1 - Ci)*rock_.rho;
    }

    //- Contact probabilities, Eqs. 3-5
    contactProbability probabilities(double Ci) const noexcept
    {
        return contactProbability::compute(Ci, rock_.d, ice_.d);
    }

    //- Mixture mu(I) coefficients: Eq. 2 (or the concentration-weighted
    //  sum, see weighting)
    muILaw law(double Ci) const noexcept;

    weighting weights() const noexcept { return weighting_; }
    void setWeights(weighting w) noexcept { weighting_ = w; }

    //- Throw inputError("Ci", ...) unless 0 <= Ci <= 1
    static void validateConcentration(double Ci, const std::string& key = "Ci");
};

} // End namespace granularCore

#endif
