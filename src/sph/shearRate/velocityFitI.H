/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::slurry::velocityFit::monomials(const vec3& s)
{
    int k = 0;
    for (int i = 0; i < dim_; ++i)
    {
        q_[k++] = s[i];
    }
    for (int i = 0; i < dim_; ++i)
    {
        for (int j = i; j < dim_; ++j)
        {
            q_[k++] = s[i]*s[j];
        }
    }
    if (order_ == 3)
    {
        for (int i = 0; i < dim_; ++i)
        {
            for (int j = i; j < dim_; ++j)
            {
                for (int l = j; l < dim_; ++l)
                {
                    q_[k++] = s[i]*s[j]*s[l];
                }
            }
        }
    }
}


inline void Foam::slurry::velocityFit::monomialDerivatives
(
    const vec3& s,
    Eigen::Matrix<double, maxMonomials, 3>& dq
) const
{
    dq.setZero();
    int k = 0;
    for (int i = 0; i < dim_; ++i)
    {
        dq(k++, i) = 1;
    }
    for (int i = 0; i < dim_; ++i)
    {
        for (int j = i; j < dim_; ++j)
        {
            dq(k, i) += s[j];
            dq(k, j) += s[i];
            ++k;
        }
    }
    if (order_ == 3)
    {
        for (int i = 0; i < dim_; ++i)
        {
            for (int j = i; j < dim_; ++j)
            {
                for (int l = j; l < dim_; ++l)
                {
                    dq(k, i) += s[j]*s[l];
                    dq(k, j) += s[i]*s[l];
                    dq(k, l) += s[i]*s[j];
                    ++k;
                }
            }
        }
    }
}


template<int N>
inline bool Foam::slurry::velocityFit::solve
(
    const double invH,
    Eigen::Matrix3d& G,
    coefficients& X
) const
{
    const Eigen::Matrix<double, N, N> AN = A_.template topLeftCorner<N, N>();
    const Eigen::LLT<Eigen::Matrix<double, N, N>, Eigen::Lower> llt(AN);
    if (llt.info() != Eigen::Success || !(llt.rcond() > 1e-10))
    {
        return false;
    }
    const Eigen::Matrix<double, N, 3> XN =
        llt.solve(B_.template topRows<N>());
    X.setZero();
    X.template topRows<N>() = XN;
    G.setZero();
    for (int j = 0; j < dim_; ++j)
    {
        for (int i = 0; i < 3; ++i)
        {
            G(i, j) = XN(j, i)*invH;      // dv_i/dx_j
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::slurry::velocityFit::velocityFit(const int dim, const int order)
:
    dim_(dim),
    order_(order),
    nq_(order > 0 ? nMonomials(dim, order) : 0),
    nWallsSeen_(0)
{
    if (order > 0)
    {
        A_.setZero();
        B_.setZero();
        q_.setZero();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::slurry::velocityFit::add
(
    const vec3& s,
    const vec3& dv,
    const double wt
)
{
    monomials(s);
    A_.topLeftCorner(nq_, nq_).template selfadjointView<Eigen::Lower>()
        .rankUpdate(q_.head(nq_), wt);
    B_.topRows(nq_).noalias() += wt*q_.head(nq_)*dv.transpose();
}


inline void Foam::slurry::velocityFit::addWallPoint
(
    const int wi,
    const double wt,
    const vec3& s
)
{
    int j = 0;
    while (j < nWallsSeen_ && wallSeen_[j] != wi)
    {
        ++j;
    }
    if (j == nWallsSeen_ && j < maxWallsSeen)
    {
        wallSeen_[j] = wi;
        wallWeight_[j] = 0;
        wallPoint_[j] = vec3::Zero();
        ++nWallsSeen_;
    }
    if (j < nWallsSeen_)
    {
        wallWeight_[j] += wt;
        wallPoint_[j] += wt*s;
    }
}


inline bool Foam::slurry::velocityFit::gradient
(
    const double invH,
    Eigen::Matrix3d& G,
    coefficients& X
) const
{
    return
        nq_ == 5 ? solve<5>(invH, G, X)
      : nq_ == 9 ? solve<9>(invH, G, X)
      : solve<19>(invH, G, X);
}


inline void Foam::slurry::velocityFit::wallShearRates
(
    const double invH,
    const coefficients& X,
    double* rate,
    const std::size_t stride
) const
{
    Eigen::Matrix<double, maxMonomials, 3> dq;
    for (int j = 0; j < nWallsSeen_; ++j)
    {
        monomialDerivatives(wallPoint_[j]/(2*wallWeight_[j]), dq);
        // Gw(i, l) = dv_i/dx_l = sum_k X(k, i) dq(k, l)/h
        const Eigen::Matrix3d Gw = invH*X.transpose()*dq;
        const Eigen::Matrix3d Dw = 0.5*(Gw + Gw.transpose());
        rate[wallSeen_[j]*stride] = std::sqrt(2*Dw.cwiseProduct(Dw).sum());
    }
}


// ************************************************************************* //
