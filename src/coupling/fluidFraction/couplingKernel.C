/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "couplingKernel.H"
#include "inputChecks.H"
#include "error.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::wordList kernelNames()
{
    Foam::wordList names;
    for (const std::string& n : Foam::slurry::kernels::names())
    {
        names.append(Foam::word(n));
    }
    return names;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::couplingKernel::couplingKernel
(
    const dictionary& dict,
    const int dimension,
    const double dRef
)
:
    kernel_(kernels::kernelType::wendlandC2),
    dimension_(dimension),
    h_(0),
    epsMin_(defaultEpsMin),
    kernelDefault_(true),
    epsMinDefault_(true)
{
    input::checkEntries(dict, {"kernel", "h", "hByD", "epsMin"});

    const wordList names(kernelNames());
    if (dict.found("kernel", keyType::LITERAL))
    {
        const word k = input::readChoice(dict, "kernel", names);
        kernel_ = kernels::kernelType(names.find(k));
        kernelDefault_ = false;
    }

    const bool hasH = dict.found("h", keyType::LITERAL);
    const bool hasHByD = dict.found("hByD", keyType::LITERAL);
    if (hasH == hasHByD)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs exactly one of 'h'"
            << " (coupling smoothing length [m]) and 'hByD' (h over the"
            << " reference DEM diameter [-])" << nl << exit(FatalIOError);
    }
    if (hasH)
    {
        h_ = input::readPositive(dict, "h", "coupling smoothing length [m]");
    }
    else
    {
        const double hByD = input::readPositive
        (
            dict, "hByD", "coupling smoothing length over diameter [-]"
        );
        if (!(dRef > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'hByD' in dictionary " << dict.name()
                << ": no reference DEM diameter (" << dRef << ") to scale"
                << " it by; give 'h' [m] instead" << nl << exit(FatalIOError);
        }
        h_ = hByD*dRef;
    }

    if (dict.found("epsMin", keyType::LITERAL))
    {
        epsMin_ = input::readInRange
        (
            dict, "epsMin", 0, 1, "lower bound of the fluid fraction [-]"
        );
        epsMinDefault_ = false;
        if (!(epsMin_ > 0 && epsMin_ < 1))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'epsMin' in dictionary " << dict.name() << " is "
                << epsMin_ << ": the lower bound of the fluid fraction must"
                << " be in (0, 1)" << nl << exit(FatalIOError);
        }
    }

    if (dimension_ != 2 && dimension_ != 3)
    {
        FatalIOErrorInFunction(dict)
            << "couplingKernel for dictionary " << dict.name()
            << ": dimension " << dimension_ << " must be 2 or 3" << nl
            << exit(FatalIOError);
    }
}


Foam::slurry::couplingKernel::couplingKernel
(
    const kernels::kernelType kernel,
    const int dimension,
    const double h,
    const double epsMin
)
:
    kernel_(kernel),
    dimension_(dimension),
    h_(h),
    epsMin_(epsMin),
    kernelDefault_(false),
    epsMinDefault_(false)
{
    check();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::couplingKernel::check() const
{
    if (dimension_ != 2 && dimension_ != 3)
    {
        FatalErrorInFunction
            << "couplingKernel: dimension " << dimension_
            << " must be 2 or 3" << nl << exit(FatalError);
    }
    if (!(h_ > 0) || !std::isfinite(h_))
    {
        FatalErrorInFunction
            << "couplingKernel: the coupling smoothing length h = " << h_
            << " must be > 0 [m]" << nl << exit(FatalError);
    }
    if (!(epsMin_ > 0 && epsMin_ < 1))
    {
        FatalErrorInFunction
            << "couplingKernel: the lower bound of the fluid fraction"
            << " epsMin = " << epsMin_ << " must be in (0, 1)" << nl
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::slurry::couplingKernel::kernelName() const
{
    return word(kernels::names()[int(kernel_)]);
}


void Foam::slurry::couplingKernel::writeInfo(Ostream& os) const
{
    os  << "    fluidFraction   kernel " << kernelName()
        << (kernelDefault_ ? " (default)" : "") << ", " << dimension_ << "D"
        << ", h " << h_ << " [m] (support " << support() << " [m])"
        << ", epsMin " << epsMin_ << (epsMinDefault_ ? " (default)" : "")
        << nl;
}


// ************************************************************************* //
