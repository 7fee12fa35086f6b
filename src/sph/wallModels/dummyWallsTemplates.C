/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dummyWalls.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Kernel>
void Foam::slurry::dummyWalls::extrapolate
(
    const Kernel& K,
    const verletList& list,
    const minimumImage& separation,
    const fluidSample& fluid,
    const vec3& g,
    const taitEquation& eos
)
{
    const std::size_t nFA = fluid.nFluidAll;
    const std::size_t nW = x0_.size();   // (the dummies; images after)
    const vec3* x = fluid.x;
    const vec3* v = fluid.v;
    const scalar* rhoF = fluid.rho;
    const scalar* PA = fluid.p;
    const double rc2 = K.support()*K.support();

    #pragma omp parallel for schedule(static) if(nW >= neighbourThreshold)
    for (std::size_t w = 0; w < nW; ++w)
    {
        const std::size_t i = nFA + w;
        double sumW = 0, sumP = 0;
        vec3 sumV = vec3::Zero();
        vec3 sumRhoR = vec3::Zero();
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const std::size_t b = list[k];
            if (b >= nFA)
            {
                continue;
            }
            const vec3 d = separation(x[i], x[b]);
            const double r2 = d.squaredNorm();
            if (r2 >= rc2)
            {
                continue;
            }
            const double W = K.W(std::sqrt(r2));
            sumW += W;
            sumP += PA[b]*W;
            sumV += v[b]*W;
            sumRhoR += rhoF[b]*W*d;
        }
        if (sumW > 0)
        {
            p_[w] = (sumP + (g - a_[w]).dot(sumRhoR))/sumW;
            vGhost_[w] = 2*v_[w] - sumV/sumW;
        }
        else
        {
            p_[w] = eos.pBackground;
            vGhost_[w] = v_[w];
        }
        rho_[w] = eos.density(p_[w]);
    }
}


// ************************************************************************* //
