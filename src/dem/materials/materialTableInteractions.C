/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The list 'interactions' of materialTable: the default and the
    material pairs' own interaction properties, read and checked, and the
    table of every pair filled from them.

\*---------------------------------------------------------------------------*/

#include "materialTable.H"
#include "duplicateEntries.H"
#include "error.H"
#include "ITstream.H"
#include "token.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

bool isPunct(const Foam::token& t, const Foam::token::punctuationToken p)
{
    return t.isPunctuation() && t.pToken() == p;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::ITstream& Foam::slurry::granular::materialTable::interactionsStream
(
    const dictionary& dict
) const
{
    const entry* ePtr = dict.findEntry("interactions", keyType::LITERAL);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'interactions' in dictionary " << dict.name()
            << nl << exit(FatalIOError);
    }
    if (ePtr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interactions' in dictionary " << dict.name()
            << " must be a list, e.g." << nl
            << "    interactions" << nl
            << "    (" << nl
            << "        default        { restitution 0.3; friction 0.5; }"
            << nl
            << "        (quartz steel) { restitution 0.3; friction 0.3; }"
            << nl << "    );" << nl << exit(FatalIOError);
    }

    return ePtr->stream();
}


void Foam::slurry::granular::materialTable::readPairKey
(
    ITstream& is,
    const token& key,
    const char* where,
    label& ia,
    label& ib,
    std::string& pairName
) const
{
    ia = -1;
    ib = -1;
    if (key.isWord() && key.wordToken() == "default")
    {
        pairName = "default";
    }
    else if (isPunct(key, token::BEGIN_LIST))
    {
        token ta(is), tb(is), tc(is);
        if (!ta.isWord() || !tb.isWord() || !isPunct(tc, token::END_LIST))
        {
            FatalIOErrorInFunction(is)
                << "Expected '(materialA materialB)' in " << where
                << nl << exit(FatalIOError);
        }
        const word& a = ta.wordToken();
        const word& b = tb.wordToken();
        pairName = pairText(a, b);
        ia = findMaterial(a);
        ib = findMaterial(b);
        for (const word& m : {a, b})
        {
            if (findMaterial(m) < 0)
            {
                FatalIOErrorInFunction(is)
                    << "Unknown material '" << m << "' in the pair "
                    << pairName.c_str() << " of " << where << nl
                    << "Valid materials are: " << flatOutput(names_)
                    << nl << exit(FatalIOError);
            }
        }
    }
    else
    {
        FatalIOErrorInFunction(is)
            << "Expected 'default' or '(materialA materialB)' in "
            << where << ", found " << key.info() << nl
            << exit(FatalIOError);
    }
}


void Foam::slurry::granular::materialTable::storeInteraction
(
    ITstream& is,
    const char* where,
    const label ia,
    const label ib,
    const std::string& pairName,
    const pairCoeffs& c,
    givenInteractions& g
) const
{
    const label n = names_.size();
    if (ia < 0)
    {
        if (g.haveDefault)
        {
            FatalIOErrorInFunction(is)
                << "The default interaction is given twice in "
                << where << nl << exit(FatalIOError);
        }
        g.haveDefault = true;
        g.deflt = c;
    }
    else
    {
        if (g.given[ia*n + ib])
        {
            FatalIOErrorInFunction(is)
                << "The interaction of " << pairName.c_str() << " in "
                << where << " is given twice (also as "
                << g.givenAs[ia*n + ib].c_str() << ")" << nl
                << exit(FatalIOError);
        }
        for (const label k : {ia*n + ib, ib*n + ia})
        {
            g.own[k] = c;
            g.given[k] = 1;
            g.givenAs[k] = pairName;
        }
    }
}


void Foam::slurry::granular::materialTable::fillPairs
(
    const dictionary& dict,
    const char* where,
    const givenInteractions& g
)
{
    const label n = names_.size();
    // Fill the table
    pairs_.assign(n*n, pairCoeffs());
    defined_.assign(n*n, 0);

    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            const label k = i*n + j;
            pairCoeffs c;
            if (g.given[k])
            {
                c = g.own[k];
                defined_[k] = 1;
            }
            else if (g.haveDefault)
            {
                c = g.deflt;
                defined_[k] = 1;
            }
            else if (hasDensity(i) || hasDensity(j))
            {
                FatalIOErrorInFunction(dict)
                    << "No interaction for the material pair "
                    << pairText(names_[i], names_[j]).c_str() << " in "
                    << where << " and no default" << nl
                    << "Add an entry "
                    << pairText(names_[i], names_[j]).c_str()
                    << " { ... } or default { ... } to the list" << nl
                    << exit(FatalIOError);
            }

            const materialProperties& a = materials_[i];
            const materialProperties& b = materials_[j];
            c.Ystar = effectiveYoungsModulus
            (
                a.youngsModulus, a.poissonsRatio,
                b.youngsModulus, b.poissonsRatio
            );
            c.Gstar = effectiveShearModulus
            (
                a.youngsModulus, a.poissonsRatio,
                b.youngsModulus, b.poissonsRatio
            );
            pairs_[k] = c;
        }
    }
}


void Foam::slurry::granular::materialTable::readInteractions
(
    const dictionary& dict
)
{
    const label n = names_.size();

    ITstream& is = interactionsStream(dict);
    const std::string whereText =
        "the list 'interactions' in dictionary " + dict.name();
    const char* where = whereText.c_str();

    token t(is);
    if (!isPunct(t, token::BEGIN_LIST))
    {
        FatalIOErrorInFunction(is)
            << "Expected '(' to start " << where
            << ", found " << t.info() << nl << exit(FatalIOError);
    }

    givenInteractions g;
    g.own.resize(n*n);
    g.given.assign(n*n, 0);
    g.givenAs.resize(n*n);

    while (true)
    {
        token key(is);
        if (isPunct(key, token::END_LIST))
        {
            break;
        }
        if (!key.good() || is.eof())
        {
            FatalIOErrorInFunction(is)
                << "Unexpected end of " << where
                << " (missing ')'?)" << nl << exit(FatalIOError);
        }

        label ia = -1, ib = -1;
        std::string pairName;
        readPairKey(is, key, where, ia, ib, pairName);

        token open(is);
        if (!isPunct(open, token::BEGIN_BLOCK))
        {
            FatalIOErrorInFunction(is)
                << "Expected '{' after " << pairName.c_str() << " in "
                << where << ", found " << open.info() << nl
                << exit(FatalIOError);
        }
        is.putBack(open);

        // Scoped name for messages (a fileName keeps the parentheses)
        const fileName scope
        (
            ia < 0
          ? string("interactions.default")
          : string("interactions.(" + names_[ia] + "," + names_[ib] + ")")
        );
        // (a keyword given twice in the pair's dictionary is an error)
        const dictionary d = [&]
        {
            input::strictInputMode strict;
            return dictionary(scope, dict, is);
        }();
        const pairCoeffs c = readInteraction(d);

        storeInteraction(is, where, ia, ib, pairName, c, g);
    }

    fillPairs(dict, where, g);
}


// ************************************************************************* //
