#include "columnInput.H"
#include "localMuI.H"
#include "nonLocalFluidity.H"
#include "inputError.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "vector.H"
#include "error.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<granularCore::columnSettings::meshGrading>
Foam::columnInput::meshNames
({
    { granularCore::columnSettings::meshGrading::uniform, "uniform" },
    { granularCore::columnSettings::meshGrading::surface, "surfaceGraded" },
});

const Foam::Enum<granularCore::columnSettings::pressureModel>
Foam::columnInput::pressureNames
({
    { granularCore::columnSettings::pressureModel::lithostatic, "lithostatic" },
    { granularCore::columnSettings::pressureModel::localDensity, "localDensity" },
});

const Foam::Enum<granularCore::mixtureRheology::weighting>
Foam::columnInput::weightNames
({
    { granularCore::mixtureRheology::weighting::contactProbability, "contactProbability" },
    { granularCore::mixtureRheology::weighting::concentration, "concentration" },
});


// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Table 'z C_i' (whitespace or comma separated, '#' comments)
granularCore::concentrationProfile readTable
(
    const fileName& file,
    const dictionary& dict,
    double H,
    bool normalised
)
{
    std::ifstream is(file);
    if (!is)
    {
        FatalIOErrorInFunction(dict)
            << "Cannot open the concentration table " << file
            << " (entry file in " << dict.name() << ")" << nl
            << exit(FatalIOError);
    }
    std::vector<double> z, C;
    std::string line;
    int lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ls(line);
        std::string a, b, extra;
        if (!(ls >> a))
        {
            continue;   // blank or comment
        }
        double zv = 0, cv = 0;
        std::size_t pa = 0, pb = 0;
        bool ok = bool(ls >> b) && !(ls >> extra);
        try
        {
            ok = ok && ((zv = std::stod(a, &pa)), pa == a.size());
            ok = ok && ((cv = std::stod(b, &pb)), pb == b.size());
        }
        catch (const std::exception&)
        {
            ok = false;
        }
        if (!ok || !std::isfinite(zv) || !std::isfinite(cv))
        {
            FatalErrorInFunction
                << "Malformed concentration table " << file << " line "
                << lineNo << ": expected two finite numbers 'z C_i', got '"
                << line.c_str() << "'" << nl
                << exit(FatalError);
        }
        z.push_back(normalised ? zv*H : zv);
        C.push_back(cv);
    }
    granularCore::concentrationProfile profile = checkedInput(dict, [&]
    {
        return granularCore::concentrationProfile::table(z, C, file);
    });
    // The table must span the column: a table sampled at slab or cell
    // centres starts and ends within one row spacing of 0 and H; a larger
    // gap would be filled with an end value no one gave
    const std::size_t n = z.size();
    if (n >= 2)
    {
        const double tol = 1e-9*H;
        const bool gapLow = z[0] > (z[1] - z[0]) + tol;
        const bool gapHigh = H - z[n-1] > (z[n-1] - z[n-2]) + tol;
        if (gapLow || gapHigh)
        {
            FatalIOErrorInFunction(dict)
                << "The concentration table " << file << " covers z = ["
                << z[0] << ", " << z[n-1] << "] m of the column [0, " << H
                << "] m: its first and last rows must lie within one row "
                << "spacing of 0 and of H (entry file in " << dict.name()
                << (normalised ? "; normalised z/H" : "") << ")" << nl
                << exit(FatalIOError);
        }
    }
    return profile;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::columnInput::readDictionary(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << nl
            << exit(FatalError);
    }
    return dictionary(is);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::columnInput::columnInput
(
    const fileName& caseDir,
    const fileName& columnFile
)
:
    caseDir_(caseDir),
    propsFile_(caseDir/"constant"/"granularProperties"),
    columnFile_(columnFile),
    propsDict_(readDictionary(propsFile_)),
    columnDict_(readDictionary(columnFile_)),
    props_(propsDict_)
{}


Foam::columnInput::columnInput(const argList& args, const word& dictName)
:
    columnInput
    (
        args.rootPath()/args.caseName(),
        args.found("dict")
      ? fileName(args["dict"])
      : fileName(args.rootPath()/args.caseName()/"system"/dictName)
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::columnInput::lambda() const
{
    // The rheology's own coefficients, read as the OpenFOAM model reads them
    if (props_.rheology() == granularRheologyModels::nonLocalFluidity::typeName)
    {
        return granularRheologyModels::nonLocalFluidity::readCoeffs
        (
            props_.coeffsDict(props_.rheology())
        ).lambda;
    }
    else if (props_.rheology() == granularRheologyModels::localMuI::typeName)
    {
        return 0;
    }
    else
    {
        FatalIOErrorInFunction(props_.dict())
            << "Unknown granular rheology " << props_.rheology()
            << " (entry rheology of " << props_.dict().name() << ")" << nl
            << "    valid for the column: "
            << granularRheologyModels::localMuI::typeName << ' '
            << granularRheologyModels::nonLocalFluidity::typeName << nl
            << exit(FatalIOError);
    }
    return 0;
}


granularCore::columnSettings Foam::columnInput::settings
(
    label nCellsDefault,
    label nCellsMax,
    bool slopeFromGravity
) const
{
    granularCore::columnSettings s;
    const dictionary& dict = columnDict_;

    // Slope and gravity: theta from the column dictionary, else (when
    // allowed) from the direction of constant/g (z is the layer normal)
    double g = 9.81;
    vector gVec(Zero);
    const fileName gFile(caseDir_/"constant"/"g");
    const bool haveG = slopeFromGravity && isFile(gFile);
    if (haveG)
    {
        gVec = readDictionary(gFile).get<vector>("value");
        g = mag(gVec);
    }
    if (!slopeFromGravity || dict.found("theta"))
    {
        s.theta = dict.getCheck<scalar>("theta", scalarMinMax(0, 90))*M_PI/180;
    }
    else if (haveG && g > 0)
    {
        s.theta = std::acos(-gVec.z()/g);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Keyword theta is undefined in " << dict.name()
            << " and there is no " << gFile << " to take it from" << nl
            << exit(FatalIOError);
    }
    s.g = dict.getCheckOrDefault<scalar>("g", g, scalarMinMax::ge(VSMALL));

    s.H = dict.getCheck<scalar>("H", scalarMinMax::ge(VSMALL));
    s.phi = props_.phi();
    s.lambda = lambda();
    s.nCells = dict.getCheckOrDefault<label>
    (
        "nCells", nCellsDefault, labelMinMax(2, nCellsMax)
    );
    s.grading = meshNames.getOrDefault("mesh", dict, s.grading);
    s.pressure = pressureNames.getOrDefault("pressure", dict, s.pressure);

    // Base condition of the NGF fluidity (inclinedColumn.H): the 1D
    // counterpart of the base patch of rockIceFoam's 0/G (zero: fixedValue
    // 0, the paper's; zeroGradient; local: G = G_loc at the wall)
    if (dict.found("baseFluidity"))
    {
        const word name = dict.get<word>("baseFluidity");
        try
        {
            s.base = granularCore::baseFluidityFromName(name);
        }
        catch (const granularCore::inputError&)
        {
            FatalIOErrorInFunction(dict)
                << "baseFluidity " << name << " in " << dict.name()
                << " is not a base condition of the fluidity;"
                << " valid: zero, local, zeroGradient" << nl
                << exit(FatalIOError);
        }
    }
    return s;
}


granularCore::concentrationProfile Foam::columnInput::profile
(
    const dictionary& dict,
    double H
) const
{
    const word type = dict.get<word>("type");
    const auto fraction = scalarMinMax(0, 1);

    if (type == "uniform")
    {
        return granularCore::concentrationProfile::uniform
        (
            dict.getCheck<scalar>("value", fraction)
        );
    }
    if (type == "step")
    {
        return granularCore::concentrationProfile::step
        (
            dict.getCheck<scalar>("zStep", scalarMinMax(0, H)),
            dict.getCheck<scalar>("below", fraction),
            dict.getCheck<scalar>("above", fraction)
        );
    }
    if (type == "table")
    {
        fileName file = dict.get<fileName>("file");
        file.expand();
        if (!file.isAbsolute())
        {
            file = caseDir_/file;
        }
        return readTable
        (
            file, dict, H, dict.getOrDefault<bool>("normalised", false)
        );
    }

    FatalIOErrorInFunction(dict)
        << "Unknown concentration type " << type << " in " << dict.name()
        << nl << "    valid: uniform, step, table" << nl
        << exit(FatalIOError);
    return granularCore::concentrationProfile::uniform(0);
}


granularCore::concentrationProfile Foam::columnInput::concentration
(
    double H
) const
{
    if (!props_.isMixture())
    {
        // One species: C_i is 0 (rock) or 1 (ice); no entry needed
        return granularCore::concentrationProfile::uniform
        (
            props_.oneSpeciesConcentration()
        );
    }
    return profile(columnDict_.subDict("concentration"), H);
}


granularCore::mixtureRheology Foam::columnInput::mixtureRheology() const
{
    granularCore::mixtureRheology mixture(props_.mixtureRheology());
    const word key("mixtureWeights");
    if (!columnDict_.found(key))
    {
        return mixture;
    }

    // Deprecated: the weights were a column-dictionary setting of
    // ngfColumn; they are granularProperties' mixture now
    const granularCore::mixtureRheology::weighting w =
        weightNames.get(key, columnDict_);
    const bool cw =
        props_.mixture()
     == granularProperties::mixtureType::concentrationWeighted;
    if (cw && w != granularCore::mixtureRheology::weighting::concentration)
    {
        FatalIOErrorInFunction(columnDict_)
            << "Entry " << key << ' ' << weightNames[w] << " in "
            << columnFile_ << " contradicts mixture concentrationWeighted in "
            << propsFile_ << nl
            << "    (mixtureWeights is deprecated: remove it)" << nl
            << exit(FatalIOError);
    }
    WarningInFunction
        << "Deprecated entry " << key << ' ' << weightNames[w] << " in "
        << columnFile_ << nl
        << "    select the mixture law in " << propsFile_ << ": mixture "
        << (
               w == granularCore::mixtureRheology::weighting::concentration
             ? "concentrationWeighted" : "contactProbability"
           )
        << ';' << nl
        << "    (mixtureWeights will be removed in the next release)" << endl;
    mixture.setWeights(w);
    return mixture;
}


// ************************************************************************* //
