/*---------------------------------------------------------------------------*\
  rockIceFoam: granularSegregation

Description
    The one dictionary reader of granularCore::segregationClosure, used by
    the sizeDensity segregation model (sizeDensityCoeffs of
    constant/granularProperties) and by the segregatingColumn utility
    (sizeDensityCoeffs, then its closure { } overrides):

        CS, CD, A, kappa, kappaRho, frictionFactor    coefficients
        mobility        shearRate | fluctuation        (then beta)
        densityFriction none | contactRatio            (then nRho)

    Each entry is optional (default: the value of the closure passed in).
    A bad value gives a FatalIOError naming the key and the dictionary's
    file; an entry that is neither a closure key nor one of the caller's
    own keys gives a FatalIOError naming the nearest valid key.

SourceFiles
    segregationClosureDict.C

\*---------------------------------------------------------------------------*/

#ifndef segregationClosureDict_H
#define segregationClosureDict_H

#include "segregationVelocity.H"
#include "dictionary.H"
#include "wordList.H"

namespace Foam
{

//- The closure's keys
const wordList& segregationClosureKeys();

//- Closure from dict over the values of c; otherKeys: the caller's own
//  entries allowed in dict besides the closure keys
granularCore::segregationClosure readSegregationClosure
(
    const dictionary& dict,
    const granularCore::segregationClosure& c = {},
    const wordList& otherKeys = wordList()
);

//- Check that every entry of dict is one of keys; FatalIOError naming the
//  unknown entry, the nearest key (edit distance) and the file otherwise
void checkSegregationKeys(const dictionary& dict, const wordList& keys);

//- One-line summary of the closure ("CS 0.26, CD 0.081, ...")
std::string segregationClosureSummary(const granularCore::segregationClosure& c);

} // End namespace Foam

#endif
