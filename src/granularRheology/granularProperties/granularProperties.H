/*---------------------------------------------------------------------------*\
  rockIceFoam: granularRheology

Class
    Foam::granularProperties

Description
    The scene's granular description, read from one dictionary
    (constant/granularProperties): which effects are simulated and the
    material data they need. It is the single place where a case names its
    effects; everything that is off allocates nothing and solves nothing.

    \verbatim
    rheology    nonLocal;            // a granularRheologyModel: local
                                     // (Eq. 1) | nonLocal (Eqs. 6-9)
                                     // | none (no granular phase)
    mixture     contactProbability;  // oneSpecies | contactProbability (Eqs. 2-5)
                                     // | concentrationWeighted
    segregation none;                // a segregationModel name

    phi         0.6;                 // solid volume fraction (pressure of
                                     // the steady column, Cui et al. 3.3)
    species
    {
        rock { d 0.005;  rho 2500; }
        ice  { d 0.005;  rho 1000; }
    }
    muI                              // Eq. 1 coefficients per contact type
    {
        rockRock { mu1 0.38;  mu2 0.74; I0 0.412; }
        iceIce   { mu1 0.144; mu2 0.44; I0 0.147; }
        rockIce  { mu1 0.144; mu2 0.44; I0 0.147; }
    }
    oneSpeciesCoeffs { species rock; }  // mixture oneSpecies: which grain
    nonLocalCoeffs   { lambda 0.4; }    // <rheology>Coeffs: read by the
                                     // selected rheology model itself
                                     // (nonLocalFluidity.H)

    // Optional (defaults shown): regularisation of the viscous forms
    // (granularCore/granularViscosity.H) and the viscosity cap
    regularisation
    {
        pMin        1;       // [Pa]   P -> max(P, pMin)
        gammaDotMin 1e-6;    // [1/s]  gammaDot -> max(gammaDot, gammaDotMin)
        muEpsilon   1e-3;    // [-]    mu -> min(mu, mu2bar - muEpsilon)
        nuMax       1e3;     // [m2/s] kinematic viscosity cap
    }
    // Optional (default interpolated): the solver's face viscosity of the
    // granular phase, interpolated from the cells (fvSchemes
    // interpolate(nu1)) or faceRheology, the rheology evaluated on the
    // faces with the face strain rate (where the selected rheology model
    // has a face form: local, localMuI.H)
    faceViscosity interpolated;
    // Optional (defaults shown): names of the fields the models use
    fields
    {
        p       p;              // pressure of the solver (granular P >= 0)
        alpha   alpha.granular; // phase fraction of the granular phase
        Ci      Ci;             // ice concentration (mixtures only)
        G       G;              // fluidity (nonLocal only)
    }
    \endverbatim

    mixture concentrationWeighted is the one-species law of the older
    rock-ice models: a single mu(I) law whose coefficients are the
    concentration-weighted sums of the single-phase fits,
        mu1 = C_i mu1_ii + (1 - C_i) mu1_rr   (likewise mu2, I0),
    (granularCore::mixtureRheology, weighting concentration). Older
    rock-ice models let the friction vary with the ice volume fraction
    (Pudasaini & Krautblatter 2014, J. Geophys. Res. Earth Surf.,
    doi:10.1002/2014JF003183; checked against its abstract only: the linear
    C_i weighting of mu1, mu2 and I0 here is the comparison law of validation/profiles,
    not that paper's equations). It has both species and the C_i field
    like contactProbability; muI.rockIce is not used (optional).

    A segregation model other than none needs a two-species mixture
    (contactProbability or concentrationWeighted); its coefficients are
    read from the subdictionary <segregation>Coeffs.

    A one-species scene needs only its own species and contact law
    (rock: species.rock and muI.rockRock; ice: species.ice and muI.iceIce).
    Every value is checked (mu1 < mu2, I0 > 0, d, rho > 0, 0 < phi <= 1);
    a wrong, missing or unknown entry is a FatalIOError that names the key
    and the file (an unknown key also the nearest valid one). The
    rheology's and the segregation model's <type>Coeffs belong to those
    models: each reads and checks its own in its read().

    One object per mesh database: granularProperties::New(db) reads
    constant/granularProperties once, registers it, and re-parses it when
    the file changes (runTimeModifiable); the solver, the viscosity model
    and the segregation model share it. revision() counts the parses, so
    that a model knows when to re-read its coefficients.

SourceFiles
    granularProperties.C

\*---------------------------------------------------------------------------*/

#ifndef granularProperties_H
#define granularProperties_H

#include "dictionary.H"
#include "Enum.H"
#include "MinMax.H"
#include "mixtureRheology.H"
#include "granularViscosity.H"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{

class objectRegistry;

class granularProperties
{
public:

    enum class mixtureType { oneSpecies, contactProbability, concentrationWeighted };

    static const Enum<mixtureType> mixtureTypeNames;

private:

    //- The dictionary as last parsed (the models' <type>Coeffs live here)
    dictionary dict_;
    label revision_;
    word rheology_;
    mixtureType mixture_;
    word segregation_;
    word oneSpeciesName_;
    scalar phi_;
    std::unique_ptr<granularCore::mixtureRheology> mixtureRheology_;
    granularCore::regularisation regularisation_;
    scalar nuMax_;
    scalar viscosityAlpha_;
    bool faceRheology_;
    word pName_;
    word alphaName_;
    word CiName_;
    word GName_;

public:

    //- Read from the dictionary (its name is the file used in errors)
    explicit granularProperties(const dictionary& dict);

    virtual ~granularProperties() = default;

    //- The scene of the mesh database db: constant/granularProperties,
    //  read and registered on the first call (MUST_READ_IF_MODIFIED)
    static const granularProperties& New(const objectRegistry& db);

    //- Re-read everything; FatalIOError on bad input
    void read(const dictionary& dict);

    //- Number of parses so far (a model re-reads its coefficients when
    //  this has changed)
    label revision() const noexcept { return revision_; }

    //- The dictionary as parsed
    const dictionary& dict() const noexcept { return dict_; }

    //- The subdictionary <model>Coeffs (empty, named so for error
    //  messages, when absent)
    dictionary coeffsDict(const word& model) const
    {
        return dict_.subOrEmptyDict(model + "Coeffs");
    }

    //- Name of the selected rheology model (a granularRheologyModel
    //  type, or none: no granular rheology, the first phase of
    //  transportProperties keeps its own viscosity model, as in the
    //  verification cases of the flow solver)
    const word& rheology() const noexcept { return rheology_; }
    bool hasRheology() const noexcept { return rheology_ != "none"; }
    mixtureType mixture() const noexcept { return mixture_; }
    //- Two species with a C_i field (contactProbability or
    //  concentrationWeighted)
    bool isMixture() const noexcept
    {
        return mixture_ != mixtureType::oneSpecies;
    }

    //- Name of the selected segregation model ("none" when off)
    const word& segregation() const noexcept { return segregation_; }

    //- Coefficients of the segregation model (<segregation>Coeffs; empty
    //  when absent)
    dictionary segregationCoeffs() const
    {
        return coeffsDict(segregation_);
    }

    //- "rock" or "ice" for a one-species scene
    const word& oneSpeciesName() const noexcept { return oneSpeciesName_; }

    //- Ice concentration that a one-species scene stands for (0 or 1)
    scalar oneSpeciesConcentration() const noexcept
    {
        return oneSpeciesName_ == "ice" ? 1 : 0;
    }

    scalar phi() const noexcept { return phi_; }

    //- The mixture (a one-species scene is a mixture of one grain)
    const granularCore::mixtureRheology& mixtureRheology() const
    {
        return *mixtureRheology_;
    }

    //- Bulk density of the granular phase, phi rho(C_i) [kg/m3]
    scalar bulkDensity(scalar Ci) const
    {
        return phi_*mixtureRheology_->density(Ci);
    }

    //- The bulk density a granular phase's transport entry rho must have:
    //  phi rho of the species (one species) or of rock (mixture: C_i = 0;
    //  rockIceFoam adds alpha C_i phi (rho_i - rho_r))
    scalar referenceBulkDensity() const
    {
        return bulkDensity(isMixture() ? 0 : oneSpeciesConcentration());
    }

    //- Regularisation of P, gammaDot and mu
    const granularCore::regularisation& regularisation() const noexcept
    {
        return regularisation_;
    }

    //- Kinematic viscosity cap [m2/s]
    scalar nuMax() const noexcept { return nuMax_; }

    //- The granular fraction from which a cell or face carries the full
    //  granular viscosity in the mixture's (the weight min(alpha/a, 1)
    //  instead of alpha; 1, the default, is interFoam's alpha weighting)
    scalar viscosityAlpha() const noexcept { return viscosityAlpha_; }

    //- faceViscosity faceRheology: the solver's face viscosity from the
    //  rheology at the faces, not interpolated from the cells (the
    //  viscosity model checks that the rheology has a face form)
    bool faceRheology() const noexcept { return faceRheology_; }

    //- Field names
    const word& pName() const noexcept { return pName_; }
    const word& alphaName() const noexcept { return alphaName_; }
    const word& CiName() const noexcept { return CiName_; }
    const word& GName() const noexcept { return GName_; }

    //- One line per active effect, for the solver's start-up log
    void writeSummary(Ostream& os) const;
};


//- Run f; turn a granularCore::inputError into a FatalIOError on dict that
//  names the full key (dotted path below dict) and dict's file and line
template<class Function>
auto checkedInput(const dictionary& dict, Function&& f) -> decltype(f());

//- The subdictionary reached by the dotted path in key as far as it exists
const dictionary& dictionaryOfKey(const dictionary& dict, const std::string& key);

//- The key of valid nearest to key in edit distance (Levenshtein:
//  insertions, deletions, substitutions; the first of equals), to name the
//  key a misspelt one was meant to be
std::string nearestKey(const std::string& key, const std::vector<std::string>& valid);

//- FatalIOError for an entry of dict that is not one of known (naming it,
//  the file and the nearest known key); with anyCoeffs, <model>Coeffs
//  subdictionaries are also accepted. A misspelt key would otherwise be
//  ignored and its default used.
void checkKeys
(
    const dictionary& dict,
    std::initializer_list<const char*> known,
    const bool anyCoeffs = false
);

} // End namespace Foam

#include "granularPropertiesTemplates.C"

#endif
