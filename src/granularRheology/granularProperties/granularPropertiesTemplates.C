#include "inputError.H"
#include "error.H"

template<class Function>
auto Foam::checkedInput(const dictionary& dict, Function&& f) -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const granularCore::inputError& e)
    {
        FatalIOErrorIn("Foam::granularProperties", dictionaryOfKey(dict, e.key()))
            << "Invalid entry " << e.key().c_str() << " in "
            << dict.name() << nl << "    " << e.what() << nl
            << exit(FatalIOError);
    }
    // Not reached: FatalIOError exits
    return f();
}
