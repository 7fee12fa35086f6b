/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleField

Description
    One named per-particle array of a particleSet: a contiguous std::vector
    of double (scalars), vec3 (vectors, 3 contiguous doubles each) or
    std::int64_t (integers such as ids and types).

    The common base particleFieldBase gives the operations that the set
    applies to every field alike (resize, permute, copy) and the raw view
    that the writers use (type, number of components, data pointer), so
    sorting, VTK output and checkpoints need no per-field code.

    Flags say whether a field is written to VTK (output) and whether it is
    part of the checkpoint (restart).  A field without the restart flag is
    scratch: recomputed every step (neighbour counts, forces).

    This header is free of OpenFOAM: hot loops take raw pointers from it.

SourceFiles
    particleField.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleField_H
#define slurry_particleField_H

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace Foam
{
namespace slurry
{

//- Three-component vector used in all particle loops
using vec3 = Eigen::Vector3d;

static_assert
(
    sizeof(vec3) == 3*sizeof(double),
    "vec3 must be three contiguous doubles"
);

//- Loops over fewer particles than this run on one thread: below it the
//  cost of waking the OpenMP team exceeds the work (and on a loaded
//  machine spinning threads slow everything down)
constexpr std::size_t parallelThreshold = 4096;

//- The same for loops whose work per particle is a sum over its
//  neighbours (the SPH, DEM and coupling sweeps and list builds): tens to
//  hundreds of pair terms per particle pay for the team from a few
//  hundred particles (a sector3D slurry of 1 459 particles, 165 steps:
//  1.72 times faster on two threads than on one, side by side; with
//  every loop at 4096 it ran on one thread either way)
constexpr std::size_t neighbourThreshold = 512;

//- Kind of storage of a field
enum class fieldKind { real, integer };

//- Field flags: written to VTK, saved in checkpoints
enum fieldFlag : unsigned
{
    noFlags = 0u,
    output  = 1u,
    restart = 2u,
    outputAndRestart = 3u
};

//- Storage traits: kind and number of components of a value type
template<class T> struct fieldTraits;

template<> struct fieldTraits<double>
{
    static constexpr fieldKind kind = fieldKind::real;
    static constexpr int nComponents = 1;
    static const char* typeName() { return "scalar"; }
};

template<> struct fieldTraits<vec3>
{
    static constexpr fieldKind kind = fieldKind::real;
    static constexpr int nComponents = 3;
    static const char* typeName() { return "vector"; }
};

template<> struct fieldTraits<std::int64_t>
{
    static constexpr fieldKind kind = fieldKind::integer;
    static constexpr int nComponents = 1;
    static const char* typeName() { return "integer"; }
};


/*---------------------------------------------------------------------------*\
                      Class particleFieldBase Declaration
\*---------------------------------------------------------------------------*/

class particleFieldBase
{
    // Private data

        std::string name_;
        unsigned flags_;


public:

    // Constructors

        particleFieldBase(const std::string& name, unsigned flags)
        :
            name_(name),
            flags_(flags)
        {}

        virtual ~particleFieldBase() = default;

        //- Deep copy
        virtual std::unique_ptr<particleFieldBase> clone() const = 0;


    // Access

        const std::string& name() const { return name_; }
        unsigned flags() const { return flags_; }
        bool isOutput() const { return flags_ & output; }
        bool isRestart() const { return flags_ & restart; }
        void setFlags(unsigned flags) { flags_ = flags; }

        virtual fieldKind kind() const = 0;
        virtual int nComponents() const = 0;
        virtual const char* typeName() const = 0;
        virtual std::size_t size() const = 0;

        //- Raw view: size()*nComponents() doubles or size() int64 values
        virtual const void* data() const = 0;
        virtual void* data() = 0;


    // Edit

        virtual void resize(std::size_t n) = 0;

        //- Reorder so that new[i] = old[order[i]]; order.size() may be
        //  smaller than size() (particles dropped)
        virtual void permute(const std::vector<std::size_t>& order) = 0;

        //- Copy the values of another field of the same type and size
        virtual void assign(const particleFieldBase& other) = 0;
};


/*---------------------------------------------------------------------------*\
                        Class particleField Declaration
\*---------------------------------------------------------------------------*/

template<class T>
class particleField
:
    public particleFieldBase
{
    // Private data

        std::vector<T> values_;
        T initial_;


public:

    using value_type = T;

    particleField
    (
        const std::string& name,
        std::size_t n,
        unsigned flags,
        const T& initial
    )
    :
        particleFieldBase(name, flags),
        values_(n, initial),
        initial_(initial)
    {}

    std::unique_ptr<particleFieldBase> clone() const override
    {
        return std::make_unique<particleField<T>>(*this);
    }


    // Access

        fieldKind kind() const override { return fieldTraits<T>::kind; }
        int nComponents() const override
        {
            return fieldTraits<T>::nComponents;
        }
        const char* typeName() const override
        {
            return fieldTraits<T>::typeName();
        }
        std::size_t size() const override { return values_.size(); }
        const void* data() const override { return values_.data(); }
        void* data() override { return values_.data(); }

        T* begin() { return values_.data(); }
        const T* begin() const { return values_.data(); }
        T& operator[](std::size_t i) { return values_[i]; }
        const T& operator[](std::size_t i) const { return values_[i]; }
        std::vector<T>& values() { return values_; }
        const std::vector<T>& values() const { return values_; }

        //- Value given to new particles
        const T& initial() const { return initial_; }


    // Edit

        void resize(std::size_t n) override { values_.resize(n, initial_); }

        void permute(const std::vector<std::size_t>& order) override
        {
            std::vector<T> sorted(order.size());
            for (std::size_t i = 0; i < order.size(); ++i)
            {
                sorted[i] = values_[order[i]];
            }
            values_.swap(sorted);
        }

        void assign(const particleFieldBase& other) override
        {
            values_ = static_cast<const particleField<T>&>(other).values_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
