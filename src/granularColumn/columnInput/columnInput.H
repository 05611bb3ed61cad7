/*---------------------------------------------------------------------------*\
  rockIceFoam: granularRheology

Class
    Foam::columnInput

Description
    The input of the 1D column utilities (ngfColumn, segregatingColumn),
    read in one place: the case's constant/granularProperties (material and
    effects, granularProperties), the column dictionary (system/<utility>Dict
    or -dict) and the column entries both utilities share:

    \verbatim
    theta       16;          // slope [deg] (slopeFromGravity: default from
                             // the direction of constant/g, z the layer normal)
    H           0.1;         // layer thickness [m]
    g           9.81;        // optional; default |constant/g| or 9.81
    nCells      400;         // default and upper limit set by the utility
    mesh        uniform;     // uniform | surfaceGraded
    pressure    lithostatic; // lithostatic | localDensity
    baseFluidity zero;       // NGF base condition: zero (G = 0, the paper's)
                             // | local (G = G_loc) | zeroGradient
    \endverbatim

    and the profiles in [0, 1] over the layer (C_i(z), phi(z)):

    \verbatim
    concentration { type uniform; value 0.5; }
    concentration { type step; zStep 0.05; below 0.3; above 0.95; }
    concentration { type table; file "constant/CiProfile"; normalised false; }
                             // table: rows 'z C_i' (whitespace or comma
                             // separated, '#' comments); normalised: z/H
    \endverbatim

    Deprecated (one release): the column dictionary's
    'mixtureWeights concentration' is read with a Warning; the mixture law is
    now chosen in granularProperties (mixture concentrationWeighted).

    Bad input is a FatalError or FatalIOError that names the key (or the
    table line) and the file, raised before anything is written.

SourceFiles
    columnInput.C

\*---------------------------------------------------------------------------*/

#ifndef columnInput_H
#define columnInput_H

#include "granularProperties.H"
#include "concentrationProfile.H"
#include "inclinedColumn.H"
#include "fileName.H"
#include "argList.H"
#include "Enum.H"

namespace Foam
{

class columnInput
{
    fileName caseDir_;
    fileName propsFile_;
    fileName columnFile_;
    dictionary propsDict_;
    dictionary columnDict_;
    granularProperties props_;

public:

    static const Enum<granularCore::columnSettings::meshGrading> meshNames;
    static const Enum<granularCore::columnSettings::pressureModel> pressureNames;
    static const Enum<granularCore::mixtureRheology::weighting> weightNames;

    //- Read a dictionary file; FatalError naming the file when it is missing
    static dictionary readDictionary(const fileName& file);

    //- Read caseDir/constant/granularProperties and the column dictionary
    //  columnFile
    columnInput(const fileName& caseDir, const fileName& columnFile);

    //- The same for a utility's arguments: the case of args, the column
    //  dictionary from -dict or else system/<dictName>
    columnInput(const argList& args, const word& dictName);

    const fileName& caseDir() const noexcept { return caseDir_; }
    const fileName& propsFile() const noexcept { return propsFile_; }
    const fileName& columnFile() const noexcept { return columnFile_; }
    const dictionary& propsDict() const noexcept { return propsDict_; }
    const dictionary& columnDict() const noexcept { return columnDict_; }
    const granularProperties& props() const noexcept { return props_; }

    //- The NGF lambda of the selected rheology (nonLocalCoeffs, read as
    //  the nonLocal model reads it; 0 for local); FatalIOError for a
    //  rheology the column does not have
    scalar lambda() const;

    //- The shared column entries (theta, H, g, nCells, mesh, pressure) and
    //  phi, lambda from granularProperties. nCells defaults to nCellsDefault
    //  and must lie in [2, nCellsMax]. slopeFromGravity: theta may be left
    //  out when constant/g gives it (and g defaults to |constant/g|).
    granularCore::columnSettings settings
    (
        label nCellsDefault,
        label nCellsMax,
        bool slopeFromGravity
    ) const;

    //- A profile in [0, 1] from a subdictionary of the column dictionary:
    //  uniform | step | table (layer thickness H for step and table)
    granularCore::concentrationProfile profile
    (
        const dictionary& dict,
        double H
    ) const;

    //- C_i(z): the concentration subdictionary for a mixture, the one
    //  species' 0 (rock) or 1 (ice) otherwise
    granularCore::concentrationProfile concentration(double H) const;

    //- The mixture law of granularProperties, with the deprecated
    //  mixtureWeights of the column dictionary applied (Warning); a
    //  mixtureWeights that contradicts granularProperties' mixture is a
    //  FatalIOError
    granularCore::mixtureRheology mixtureRheology() const;
};

} // End namespace Foam

#endif
