/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lubricationSystem.H"

#include <Eigen/Cholesky>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::slurry::granular::lubVec;
using Foam::slurry::granular::lubricationCoefficients;

inline lubVec at(const double* U, const std::size_t k)
{
    return lubVec(U[k], U[k + 1], U[k + 2]);
}

inline void addAt(double* y, const std::size_t k, const lubVec& f)
{
    y[k] += f[0];
    y[k + 1] += f[1];
    y[k + 2] += f[2];
}

//- K u = X n n.u + Y (u - n n.u)
inline lubVec resist(const lubricationCoefficients& c, const lubVec& n, const lubVec& u)
{
    const double un = n.dot(u);
    return c.squeeze*un*n + c.shear*(u - un*n);
}

//- The diagonal of K(n) = X n n + Y (I - n n), and of a^2 Y (I - n n)
inline void addDiagonal
(
    const lubricationCoefficients& c,
    const lubVec& n,
    const double a,
    const double s,
    double* dv,
    double* dw
)
{
    for (int k = 0; k < 3; ++k)
    {
        const double nk2 = n[k]*n[k];
        dv[k] += s*(c.squeeze*nk2 + c.shear*(1 - nk2));
        dw[k] += s*a*a*c.shear*(1 - nk2);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::lubricationSystem::lubricationSystem()
:
    n_(0),
    dt_(0),
    mass_(nullptr),
    inertia_(nullptr),
    pairs_(nullptr),
    walls_(nullptr),
    turns_(nullptr)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::slurry::granular::lubVec
Foam::slurry::granular::lubricationSystem::pairVelocity
(
    const lubricationPair& p,
    const double* U
) const
{
    const lubVec vi = at(U, 6*p.i);
    const lubVec wi = at(U, 6*p.i + 3);
    lubVec vj = at(U, 6*p.j);
    lubVec wj = at(U, 6*p.j + 3);
    if (p.turn >= 0)
    {
        const lubMat& Q = (*turns_)[p.turn];
        vj = Q*vj;
        wj = Q*wj;
    }
    return vi - vj + p.n.cross(p.ai*wi + p.aj*wj);
}


Foam::slurry::granular::lubVec
Foam::slurry::granular::lubricationSystem::wallVelocity
(
    const lubricationWallLink& l,
    const double* U
) const
{
    return at(U, 6*l.i) + l.a*l.n.cross(at(U, 6*l.i + 3));
}


void Foam::slurry::granular::lubricationSystem::addResistance
(
    const double* x,
    const double s,
    double* y
) const
{
    // (one thread, in link order: the sums are the same on any machine)
    for (const lubricationPair& p : *pairs_)
    {
        const lubVec g = s*resist(p.c, p.n, pairVelocity(p, x));
        const lubVec ng = p.n.cross(g);
        addAt(y, 6*p.i, g);
        addAt(y, 6*p.i + 3, -p.ai*ng);
        if (p.turn >= 0)
        {
            const lubMat& Q = (*turns_)[p.turn];
            addAt(y, 6*p.j, -(Q.transpose()*g));
            addAt(y, 6*p.j + 3, -p.aj*(Q.transpose()*ng));
        }
        else
        {
            addAt(y, 6*p.j, -g);
            addAt(y, 6*p.j + 3, -p.aj*ng);
        }
    }
    for (const lubricationWallLink& l : *walls_)
    {
        const lubVec g = s*resist(l.c, l.n, wallVelocity(l, x));
        addAt(y, 6*l.i, g);
        addAt(y, 6*l.i + 3, -l.a*l.n.cross(g));
    }
}


void Foam::slurry::granular::lubricationSystem::factorBlocks()
{
    typedef Eigen::Matrix<double, 6, 6> block;
    std::vector<block>& A = block_;
    A.assign(n_, block::Zero());
    for (std::size_t i = 0; i < n_; ++i)
    {
        A[i].topLeftCorner<3, 3>().diagonal().setConstant(mass_[i]);
        A[i].bottomRightCorner<3, 3>().diagonal().setConstant(inertia_[i]);
    }

    // A sphere's block of B^T K B, summed over its films: B_s = [V, l [n x] W]
    // (V = W = I for i; V = -Q, W = Q for a j seen through the turn Q),
    // K(n) = X n n + Y (I - n n)
    const auto add = [&]
    (
        const std::size_t i,
        const lubricationCoefficients& c,
        const lubVec& n,
        const double l,
        const lubMat& V,
        const lubMat& W
    )
    {
        const lubMat K =
            c.squeeze*n*n.transpose()
          + c.shear*(lubMat::Identity() - n*n.transpose());
        lubMat N;
        N <<     0, -n[2],  n[1],
              n[2],     0, -n[0],
             -n[1],  n[0],     0;
        Eigen::Matrix<double, 3, 6> B;
        B.leftCols<3>() = V;
        B.rightCols<3>() = l*N*W;
        A[i] += dt_*B.transpose()*K*B;
    };
    const lubMat I = lubMat::Identity();
    for (const lubricationPair& p : *pairs_)
    {
        const lubMat Q = p.turn >= 0 ? (*turns_)[p.turn] : I;
        add(p.i, p.c, p.n, p.ai, I, I);
        add(p.j, p.c, p.n, p.aj, -Q, Q);
    }
    for (const lubricationWallLink& l : *walls_)
    {
        add(l.i, l.c, l.n, l.a, I, I);
    }

    blockFactor_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        blockFactor_[i].compute(A[i]);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::granular::lubricationSystem::precondition
(
    const double* r,
    double* z
) const
{
    typedef Eigen::Matrix<double, 6, 1> vec6;
    for (std::size_t i = 0; i < n_; ++i)
    {
        Eigen::Map<vec6>(z + 6*i) =
            blockFactor_[i].solve(Eigen::Map<const vec6>(r + 6*i));
    }
}


void Foam::slurry::granular::lubricationSystem::apply
(
    const double* x,
    double* y
) const
{
    for (std::size_t i = 0; i < n_; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            y[6*i + k] = mass_[i]*x[6*i + k];
            y[6*i + 3 + k] = inertia_[i]*x[6*i + 3 + k];
        }
    }
    addResistance(x, dt_, y);
}


void Foam::slurry::granular::lubricationSystem::diagonal(double* d) const
{
    for (std::size_t i = 0; i < n_; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            d[6*i + k] = mass_[i];
            d[6*i + 3 + k] = inertia_[i];
        }
    }
    for (const lubricationPair& p : *pairs_)
    {
        addDiagonal(p.c, p.n, p.ai, dt_, d + 6*p.i, d + 6*p.i + 3);
        const lubVec nj =
            p.turn >= 0 ? lubVec((*turns_)[p.turn].transpose()*p.n) : p.n;
        addDiagonal(p.c, nj, p.aj, dt_, d + 6*p.j, d + 6*p.j + 3);
    }
    for (const lubricationWallLink& l : *walls_)
    {
        addDiagonal(l.c, l.n, l.a, dt_, d + 6*l.i, d + 6*l.i + 3);
    }
}


Foam::slurry::granular::lubricationSystem::result
Foam::slurry::granular::lubricationSystem::solve
(
    const std::size_t n,
    const double dt,
    const double* mass,
    const double* inverseInertia,
    const std::vector<lubricationPair>& pairs,
    const std::vector<lubricationWallLink>& walls,
    const std::vector<lubMat>& turns,
    const conjugateGradientSolver& solver,
    lubVec* v,
    lubVec* w
)
{
    result r;
    r.pairs = pairs.size();
    r.wallLinks = walls.size();
    if (pairs.empty() && walls.empty())
    {
        r.solve.converged = true;
        return r;
    }

    // The system of the spheres with a film only (the others' rows are
    // their masses alone, their right-hand side zero): local indices
    localOf_.resize(n, -1);
    global_.clear();
    const auto local = [&](const std::uint32_t i)
    {
        if (localOf_[i] < 0)
        {
            localOf_[i] = std::int32_t(global_.size());
            global_.push_back(i);
        }
        return std::uint32_t(localOf_[i]);
    };
    localPairs_.assign(pairs.begin(), pairs.end());
    for (lubricationPair& p : localPairs_)
    {
        p.i = local(p.i);
        p.j = local(p.j);
    }
    localWalls_.assign(walls.begin(), walls.end());
    for (lubricationWallLink& l : localWalls_)
    {
        l.i = local(l.i);
    }
    const std::size_t m = global_.size();
    localMass_.resize(m);
    localInertia_.resize(m);
    for (std::size_t k = 0; k < m; ++k)
    {
        localMass_[k] = mass[global_[k]];
        localInertia_[k] = 1/inverseInertia[global_[k]];
    }
    n_ = m;
    dt_ = dt;
    mass_ = localMass_.data();
    inertia_ = localInertia_.data();
    pairs_ = &localPairs_;
    walls_ = &localWalls_;
    turns_ = &turns;

    // The right-hand side -dt B^T C (B U* - u_w)
    std::vector<double> U(6*m), b(6*m, 0.0), dU(6*m, 0.0);
    for (std::size_t k = 0; k < m; ++k)
    {
        for (int c = 0; c < 3; ++c)
        {
            U[6*k + c] = v[global_[k]][c];
            U[6*k + 3 + c] = w[global_[k]][c];
        }
    }
    addResistance(U.data(), -dt, b.data());
    for (const lubricationWallLink& l : localWalls_)
    {
        const lubVec g = dt*resist(l.c, l.n, l.uWall);
        addAt(b.data(), 6*l.i, g);
        addAt(b.data(), 6*l.i + 3, -l.a*l.n.cross(g));
    }

    factorBlocks();
    r.solve = solver.solve(*this, b.data(), dU.data());

    for (std::size_t k = 0; k < m; ++k)
    {
        const std::uint32_t i = global_[k];
        const lubVec dv = at(dU.data(), 6*k);
        const double vi = v[i].norm();
        if (vi > 0)
        {
            r.largestChange = std::max(r.largestChange, dv.norm()/vi);
        }
        v[i] += dv;
        w[i] += at(dU.data(), 6*k + 3);
        localOf_[i] = -1;
    }
    return r;
}


Foam::slurry::granular::lubVec
Foam::slurry::granular::lubricationSystem::wallForce
(
    const lubricationWallLink& l,
    const lubVec* v,
    const lubVec* w
) const
{
    const lubVec u = v[l.i] + l.a*l.n.cross(w[l.i]) - l.uWall;
    return resist(l.c, l.n, u);
}


// ************************************************************************* //
