/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline int Foam::slurry::cylinderWall::sphereContacts
(
    const vec3& x0,
    const scalar R,
    surfaceContact* c
) const
{
    if (!closed_)
    {
        return sideContact(x0, R, c[0]) ? 1 : 0;
    }
    const vec3 d = x0 - centre_;
    const double a = d.dot(axis_);
    const vec3 rv = d - a*axis_;
    const double r = rv.norm();
    const vec3 u = r > 0 ? vec3(rv/r) : vec3(vec3::Zero());
    if (fluidInside_)
    {
        return insideContacts(x0, R, a, r, u, c);
    }
    return outsideContact(x0, R, a, r, u, c[0]) ? 1 : 0;
}


inline bool Foam::slurry::cylinderWall::sideContact
(
    const vec3& x0,
    const scalar R,
    surfaceContact& c
) const
{
    const vec3 d = x0 - centre_;
    const vec3 rv = d - d.dot(axis_)*axis_;
    const double r = rv.norm();
    const double dist = fluidInside_ ? radius_ - r : r - radius_;
    if (!(dist < R) || !(r > 0))
    {
        return false;
    }
    const vec3 u = rv/r;
    c.feature = 0;
    c.distance = dist;
    c.normal = fluidInside_ ? vec3(-u) : u;
    c.point = x0 - dist*c.normal;
    return true;
}


inline int Foam::slurry::cylinderWall::insideContacts
(
    const vec3& x0,
    const scalar R,
    const scalar a,
    const scalar r,
    const vec3& u,
    surfaceContact* c
) const
{
    int n = 0;
    if (r > 0 && radius_ - r < R && a > a0_ && a < a1_)
    {
        c[n].feature = 0;
        c[n].distance = radius_ - r;
        c[n].normal = -u;
        c[n].point = x0 + c[n].distance*u;
        ++n;
    }
    if (a - a0_ < R && r < radius_)
    {
        c[n].feature = 1;
        c[n].distance = a - a0_;
        c[n].normal = axis_;
        c[n].point = x0 - c[n].distance*axis_;
        ++n;
    }
    if (a1_ - a < R && r < radius_)
    {
        c[n].feature = 2;
        c[n].distance = a1_ - a;
        c[n].normal = -axis_;
        c[n].point = x0 + c[n].distance*axis_;
        ++n;
    }
    return n;
}


inline bool Foam::slurry::cylinderWall::outsideContact
(
    const vec3& x0,
    const scalar R,
    const scalar a,
    const scalar r,
    const vec3& u,
    surfaceContact& m
) const
{
    // The nearest point of the solid's surface
    const double da = std::max(a0_ - a, a - a1_);
    const double dr = r - radius_;
    if (da <= 0)
    {
        // Beside it (or in it: the nearer of side and faces)
        if (dr >= da || !(r > 0))
        {
            m.feature = 0;
            m.distance = dr;
            m.normal = u;
        }
        else
        {
            const bool low = (a - a0_ < a1_ - a);
            m.feature = low ? 1 : 2;
            m.distance = da;
            m.normal = low ? vec3(-axis_) : axis_;
        }
    }
    else if (dr <= 0)
    {
        // Over an end face
        const bool low = (a < a0_);
        m.feature = low ? 1 : 2;
        m.distance = da;
        m.normal = low ? vec3(-axis_) : axis_;
    }
    else
    {
        // Off a rim edge
        const bool low = (a < a0_);
        const vec3 e = centre_ + (low ? a0_ : a1_)*axis_ + radius_*u;
        const vec3 t = x0 - e;
        m.feature = low ? 3 : 4;
        m.distance = t.norm();
        m.normal = t/m.distance;
    }
    if (!(m.distance < R))
    {
        return false;
    }
    m.point = x0 - m.distance*m.normal;
    return true;
}


// ************************************************************************* //
