/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleSet.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::slurry::particleFieldBase*
Foam::slurry::particleSet::lookup(const std::string& name) const
{
    for (const auto& f : fields_)
    {
        if (f->name() == name)
        {
            return f.get();
        }
    }
    return nullptr;
}


void Foam::slurry::particleSet::wrongType
(
    const std::string& name,
    const char* wanted
) const
{
    throw std::out_of_range
    (
        "field '" + name + "' of particle set '" + name_ + "' is a "
      + lookup(name)->typeName() + " field, not a " + wanted + " field"
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleSet::particleSet(const std::string& name, std::size_t n)
:
    name_(name),
    size_(n)
{
    add(fields::position, outputAndRestart, vec3::Zero());
    add(fields::velocity, outputAndRestart, vec3::Zero());
    add(fields::id, outputAndRestart, std::int64_t(-1));
}


Foam::slurry::particleSet::particleSet(const particleSet& other)
:
    name_(other.name_),
    size_(other.size_)
{
    fields_.reserve(other.fields_.size());
    for (const auto& f : other.fields_)
    {
        fields_.push_back(f->clone());
    }
}


Foam::slurry::particleSet&
Foam::slurry::particleSet::operator=(const particleSet& other)
{
    if (this == &other)
    {
        return *this;
    }

    bool sameLayout = (fields_.size() == other.fields_.size());
    for (std::size_t i = 0; sameLayout && i < fields_.size(); ++i)
    {
        sameLayout =
            fields_[i]->name() == other.fields_[i]->name()
         && fields_[i]->kind() == other.fields_[i]->kind()
         && fields_[i]->nComponents() == other.fields_[i]->nComponents();
    }

    name_ = other.name_;
    size_ = other.size_;
    if (sameLayout)
    {
        for (std::size_t i = 0; i < fields_.size(); ++i)
        {
            fields_[i]->assign(*other.fields_[i]);
            fields_[i]->setFlags(other.fields_[i]->flags());
        }
    }
    else
    {
        fields_.clear();
        for (const auto& f : other.fields_)
        {
            fields_.push_back(f->clone());
        }
    }
    return *this;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<std::string> Foam::slurry::particleSet::fieldNames() const
{
    std::vector<std::string> names;
    names.reserve(fields_.size());
    for (const auto& f : fields_)
    {
        names.push_back(f->name());
    }
    return names;
}


Foam::slurry::particleFieldBase& Foam::slurry::particleSet::add
(
    const std::string& name,
    fieldKind kind,
    int nComponents,
    unsigned flags
)
{
    if (kind == fieldKind::integer && nComponents == 1)
    {
        return add<std::int64_t>(name, flags, 0);
    }
    if (kind == fieldKind::real && nComponents == 1)
    {
        return add<double>(name, flags, 0.0);
    }
    if (kind == fieldKind::real && nComponents == 3)
    {
        return add<vec3>(name, flags, vec3::Zero());
    }
    throw std::invalid_argument
    (
        "field '" + name + "': unsupported layout with "
      + std::to_string(nComponents) + " components"
    );
}


void Foam::slurry::particleSet::remove(const std::string& name)
{
    if
    (
        name == fields::position.name
     || name == fields::velocity.name
     || name == fields::id.name
    )
    {
        throw std::invalid_argument
        (
            "cannot remove the standard field '" + name + "'"
        );
    }
    for (auto it = fields_.begin(); it != fields_.end(); ++it)
    {
        if ((*it)->name() == name)
        {
            fields_.erase(it);
            return;
        }
    }
}


void Foam::slurry::particleSet::resize(std::size_t n)
{
    for (auto& f : fields_)
    {
        f->resize(n);
    }
    size_ = n;
}


void Foam::slurry::particleSet::permute(const std::vector<std::size_t>& order)
{
    for (std::size_t k : order)
    {
        if (k >= size_)
        {
            throw std::out_of_range
            (
                "permutation of particle set '" + name_
              + "' refers to particle " + std::to_string(k)
              + " of " + std::to_string(size_)
            );
        }
    }
    for (auto& f : fields_)
    {
        f->permute(order);
    }
    size_ = order.size();
}


// ************************************************************************* //
