/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleSet

Description
    A named set of particles (the SPH liquid, the DEM solids) stored as a
    registry of named structure-of-arrays fields.

    Every set carries the fields
        position  vec3      [m]
        velocity  vec3      [m/s]
        id        int64     unique, kept through sorting and restarts
    and models add what they need with one line, e.g.
    \verbatim
        particleField<double>& rho = set.add<double>("density", outputAndRestart, 1000);
    \endverbatim
    Sorting (permute), resizing, the VTK writer and the HDF5 checkpoint
    iterate the registry, so a new field needs no other code.

    Adding a field that exists with the same type returns it (models may
    share fields); adding it with another type is an error.

    Free of OpenFOAM: errors are std::invalid_argument / std::out_of_range,
    turned into OpenFOAM fatal errors by the callers at the edges.

SourceFiles
    particleSet.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleSet_H
#define slurry_particleSet_H

#include "particleField.H"
#include "particleFields.H"

#include <stdexcept>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class particleSet Declaration
\*---------------------------------------------------------------------------*/

class particleSet
{
    // Private data

        std::string name_;
        std::size_t size_;
        std::vector<std::unique_ptr<particleFieldBase>> fields_;


    // Private member functions

        particleFieldBase* lookup(const std::string& name) const;

        [[noreturn]] void wrongType
        (
            const std::string& name,
            const char* wanted
        ) const;


public:

    // Constructors

        //- Construct with the standard fields and n particles
        explicit particleSet(const std::string& name, std::size_t n = 0);

        //- Deep copy (used for the last-good-state backup)
        particleSet(const particleSet& other);

        //- Copy values from a set with the same fields (no reallocation
        //  when the sizes agree)
        particleSet& operator=(const particleSet& other);


    // Access

        const std::string& name() const { return name_; }
        std::size_t size() const { return size_; }

        bool found(const std::string& name) const
        {
            return lookup(name) != nullptr;
        }

        //- All fields, in registration order
        const std::vector<std::unique_ptr<particleFieldBase>>& fields() const
        {
            return fields_;
        }

        //- Field by name; throws std::out_of_range if absent or of
        //  another type
        template<class T>
        particleField<T>& get(const std::string& name);

        template<class T>
        const particleField<T>& get(const std::string& name) const;

        //- Field by its key (particleFields.H)
        template<class T>
        particleField<T>& get(const fieldKey<T>& key)
        {
            return get<T>(key.name);
        }

        template<class T>
        const particleField<T>& get(const fieldKey<T>& key) const
        {
            return get<T>(key.name);
        }

        template<class T>
        bool found(const fieldKey<T>& key) const
        {
            return found(key.name);
        }

        //- Shortcuts for the standard fields
        vec3* position() { return get(fields::position).begin(); }
        vec3* velocity() { return get(fields::velocity).begin(); }
        std::int64_t* id() { return get(fields::id).begin(); }
        const vec3* position() const
        {
            return get(fields::position).begin();
        }
        const vec3* velocity() const
        {
            return get(fields::velocity).begin();
        }
        const std::int64_t* id() const
        {
            return get(fields::id).begin();
        }

        //- Names of all fields
        std::vector<std::string> fieldNames() const;


    // Edit

        //- Register a field (or return the existing one of that type)
        template<class T>
        particleField<T>& add
        (
            const std::string& name,
            unsigned flags = outputAndRestart,
            const T& initial = T()
        );

        //- Register the field of a key (or return the existing one)
        template<class T>
        particleField<T>& add
        (
            const fieldKey<T>& key,
            unsigned flags = outputAndRestart,
            const typename fieldKey<T>::valueType& initial = T()
        )
        {
            return add<T>(key.name, flags, initial);
        }

        //- Register a field of a kind and component count known only at
        //  run time (reading checkpoints); returns the field
        particleFieldBase& add
        (
            const std::string& name,
            fieldKind kind,
            int nComponents,
            unsigned flags
        );

        //- Remove a field (not the standard ones)
        void remove(const std::string& name);

        //- Change the number of particles; new ones get each field's
        //  initial value
        void resize(std::size_t n);

        //- Reorder (and possibly shrink): new[i] = old[order[i]]
        void permute(const std::vector<std::size_t>& order);
};


// * * * * * * * * * * * * * * * Template definitions  * * * * * * * * * * * //

template<class T>
particleField<T>& particleSet::get(const std::string& name)
{
    particleFieldBase* f = lookup(name);
    if (!f)
    {
        throw std::out_of_range
        (
            "particle set '" + name_ + "' has no field '" + name + "'"
        );
    }
    auto* typed = dynamic_cast<particleField<T>*>(f);
    if (!typed)
    {
        wrongType(name, fieldTraits<T>::typeName());
    }
    return *typed;
}


template<class T>
const particleField<T>& particleSet::get(const std::string& name) const
{
    return const_cast<particleSet&>(*this).get<T>(name);
}


template<class T>
particleField<T>& particleSet::add
(
    const std::string& name,
    unsigned flags,
    const T& initial
)
{
    if (particleFieldBase* f = lookup(name))
    {
        auto* typed = dynamic_cast<particleField<T>*>(f);
        if (!typed)
        {
            wrongType(name, fieldTraits<T>::typeName());
        }
        typed->setFlags(typed->flags() | flags);
        return *typed;
    }
    fields_.push_back
    (
        std::make_unique<particleField<T>>(name, size_, flags, initial)
    );
    return static_cast<particleField<T>&>(*fields_.back());
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
