/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Rotational periodicity of the DEM model: particles wrapped into the
    sector through a seam, their vectors and contact histories turned
    with them.

    Rotational periodicity (the domain's rotationalPeriodicity in
    sphDemProperties, a sector of S about an axis standing for the whole):
    the particles live in the sector; one that drifts through a seam comes
    back through the other, turned by a sector angle, with its velocity,
    angular velocity and contact histories (pair and wall) turned with it,
    and the lists are built again.  The pair search and sweep see the
    images of the particles near the seams (sectorImages: positions,
    velocities and angular velocities turned); a pair of a particle and
    an image gives the particle its force and the image's source the
    reaction turned back.  Contacts across a seam are kept by (id, id,
    turn), so their histories survive the rebuilds as any other.  The
    forces are always stored per pair and gathered (the one-thread
    scatter would not turn the reactions): runs stay independent of the
    thread count and restarts bit-identical.  The walls must map onto
    themselves under the turn (cylinders about the axis, planes normal
    to it); loadOnWall gives the whole wall's load (the components along
    the axis times S), the wall loads written are the sector's.
    Coupled, the fluid forces held over the solver step turn with a
    wrapped particle, and its mean fluid force of the step goes back to
    the coupling in the frame of the step's start.

\*---------------------------------------------------------------------------*/

#include "dem.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::wrapIntoSector()
{
    const std::size_t n = set_.size();
    vec3* x = set_.position();
    const std::vector<vec3*> fields = turningFields();
    for (std::size_t i = 0; i < n; ++i)
    {
        const int k = sector_->wrap(x[i]);
        if (k != 0)
        {
            turnParticle(i, k, fields);
        }
    }
}


std::vector<Foam::slurry::vec3*>
Foam::slurry::particleModels::dem::turningFields()
{
    std::vector<vec3*> fields
    {
        set_.velocity(), set_.get<vec3>("angularVelocity").begin()
    };

    // The coupling's vectors, held over the solver step
    for
    (
        const char* f
      : {"fluidForce", "fluidVelocity", "dragForce", "fluidForceLast"}
    )
    {
        if (set_.found(f))
        {
            fields.push_back(set_.get<vec3>(f).begin());
        }
    }
    if (startVelocity_.size() == set_.size() && !startVelocity_.empty())
    {
        fields.push_back(startVelocity_.data());
    }
    return fields;
}


void Foam::slurry::particleModels::dem::turnParticle
(
    const std::size_t i,
    const int k,
    const std::vector<vec3*>& fields
)
{
    const Eigen::Matrix3d& T = images_->turn(k);
    for (vec3* f : fields)
    {
        f[i] = T*f[i];
    }
    if (i < stepTurn_.size())
    {
        stepTurn_[i] = granular::canonicalTurn
        (
            stepTurn_[i] + k, int(sector_->sectors())
        );
    }
}


void Foam::slurry::particleModels::dem::turnHistories()
{
    const std::size_t n = set_.size();
    pairs_.turnHistories
    (
        set_.id(), n, wrapped_.data(), int(sector_->sectors()),
        images_->turns()
    );
    if (wallContacts_.indexed())
    {
        for (std::size_t p = 0; p < n; ++p)
        {
            if (wrapped_[p] != 0)
            {
                wallContacts_.turn(p, images_->turn(wrapped_[p]));
            }
        }
    }
}


void Foam::slurry::particleModels::dem::turnDragToStepStart()
{
    if (!coupled())
    {
        return;
    }
    vec3* J = set_.get(fields::dragForce).begin();
    for (std::size_t i = 0; i < stepTurn_.size(); ++i)
    {
        if (stepTurn_[i] != 0)
        {
            J[i] = images_->turn(-stepTurn_[i])*J[i];
        }
    }
}


// ************************************************************************* //
