/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the SPH kernels (sphKernels.H), each kernel in
  2D and 3D: normalisation by quadrature, F = W'/r against a finite
  difference of W, compact support 2h, and the zeroth and first moments on
  a regular lattice with h = 1.3 dx (the default of the tutorials)
\*---------------------------------------------------------------------------*/

#include "sphTestTools.H"

#include <algorithm>

using namespace sphTest;

namespace
{

//- Integral of W over the plane (2D) or space (3D): composite Simpson in r
//  on [0, h] and [h, 2h] (the cubic spline changes piece at q = 1)
template<class Kernel>
double integral(const Kernel& K, const int dim)
{
    const double surface = (dim == 2) ? 2*kernels::pi : 4*kernels::pi;
    const int n = 2000;                         // even
    double sum = 0;
    for (int piece = 0; piece < 2; ++piece)
    {
        const double a = piece*K.h;
        const double dr = K.h/n;
        double s = 0;
        for (int i = 0; i <= n; ++i)
        {
            const double r = a + i*dr;
            const double f = K.W(r)*std::pow(r, dim - 1);
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            s += w*f;
        }
        sum += s*dr/3;
    }
    return surface*sum;
}


template<class Case>
void checkNormalisation(const std::string& name)
{
    using Kernel = typename Case::type;
    for (const double h : {1.3e-4, 0.7, 2.0})
    {
        const Kernel K(h);
        const double I = integral(K, Case::dim);
        EXPECT_NEAR(I, 1, 1e-6) << name << ", h = " << h;
        if (h == 0.7)
        {
            report(name + " |int W dV - 1|", std::abs(I - 1));
        }
    }
}


template<class Case>
void checkDerivative(const std::string& name)
{
    using Kernel = typename Case::type;
    const double h = 1.3e-4;
    const Kernel K(h);
    const double e = 1e-6*h;

    // Scale of W': its largest magnitude on the sample points
    double scale = 0;
    std::vector<double> rs;
    for (int i = 1; i < 400; ++i)
    {
        rs.push_back(i*0.005*h);                // q = 0.005 .. 1.995
    }
    for (const double r : rs)
    {
        scale = std::max(scale, std::abs(K.F(r)*r));
    }
    ASSERT_GT(scale, 0) << name;

    double worst = 0;
    for (const double r : rs)
    {
        const double dWdr = (K.W(r + e) - K.W(r - e))/(2*e);
        const double err = std::abs(K.F(r)*r - dWdr)/scale;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-6)
            << name << ": F(r) r = " << K.F(r)*r << " but dW/dr = " << dWdr
            << " at q = " << r/h;
        // A smoothing kernel decreases monotonically inside its support
        EXPECT_GT(K.W(r), 0) << name << " at q = " << r/h;
        EXPECT_LT(K.F(r), 0) << name << " at q = " << r/h;
    }
    report(name + " max |F r - dW/dr|/max|W'|", worst);

    // r -> 0: F tends to W''(0) (W'(0) = 0), finite; W''(0) from
    // 2 (W(d) - W(0))/d^2, Richardson-extrapolated (W has odd powers of r)
    auto second = [&K](const double d)
    {
        return 2*(K.W(d) - K.W(0))/(d*d);
    };
    const double d = 1e-3*h;
    const double W2 = 2*second(d/2) - second(d);
    EXPECT_NEAR(K.F(1e-9*h), W2, 1e-5*std::abs(W2)) << name;
    EXPECT_NEAR(K.F(0), W2, 1e-5*std::abs(W2)) << name;
    EXPECT_TRUE(std::isfinite(K.F(0))) << name;
}


template<class Case>
void checkSupport(const std::string& name)
{
    using Kernel = typename Case::type;
    const double h = 1.3e-4;
    const Kernel K(h);
    EXPECT_DOUBLE_EQ(K.support(), 2*h) << name;
    EXPECT_EQ(K.W(2*h), 0) << name;
    EXPECT_EQ(K.F(2*h), 0) << name;
    EXPECT_EQ(K.W(2.5*h), 0) << name;
    EXPECT_EQ(K.F(2.5*h), 0) << name;
    EXPECT_EQ(K.W(1e3*h), 0) << name;
    // ... and W, W' reach zero continuously
    const double rIn = 2*h*(1 - 1e-6);
    EXPECT_LT(K.W(rIn)/K.W(0), 1e-15) << name;
    EXPECT_LT(std::abs(K.F(rIn)*rIn)/(K.W(0)/h), 1e-10) << name;
    EXPECT_GT(K.W(rIn), 0) << name;
}


//- Sum_b V W_ab (self included) and Sum_b V (x_b - x_a) (x) grad_a W_ab at
//  a lattice point of an infinite lattice of spacing dx, h = 1.3 dx
template<class Case>
void checkLatticeMoments(const std::string& name)
{
    using Kernel = typename Case::type;
    const int dim = Case::dim;
    const double dx = 1e-4;
    const double hByDx = 1.3;
    const Kernel K(hByDx*dx);
    const double V = std::pow(dx, dim);
    const std::vector<vec3> x = lattice(dim, dx, 4);   // 4 dx > 2h

    double m0 = 0;
    mat3 m1 = mat3::Zero();
    for (const vec3& xb : x)                           // x_a = 0
    {
        const double r = xb.norm();
        m0 += V*K.W(r);
        const vec3 gradW = K.F(r)*(-xb);               // F (x_a - x_b)
        m1 += V*xb*gradW.transpose();
    }
    mat3 I = mat3::Identity();
    if (dim == 2)
    {
        I(2, 2) = 0;
    }
    const double e0 = std::abs(m0 - 1);
    const double e1 = (m1 - I).cwiseAbs().maxCoeff();
    report(name + " |sum V W - 1|", e0);
    report(name + " max|sum V (x_b - x_a) grad W - I|", e1);

    // Measured (h = 1.3 dx): zeroth moment 5e-5 (cubicSpline 2D) to
    // 1.05e-2 (wendlandC2 2D), first moment 6.5e-3 (cubicSpline 3D) to
    // 2.6e-2 (wendlandC2 2D).  A wrong normalisation or F is off by O(1).
    EXPECT_LT(e0, 0.015) << name << ": zeroth moment " << m0;
    EXPECT_LT(e1, 0.03) << name << ": first moment\n" << m1;
    // Isotropy of the lattice: no off-diagonal part, equal diagonal
    EXPECT_NEAR(m1(0, 1), 0, 1e-12) << name;
    EXPECT_NEAR(m1(0, 2), 0, 1e-12) << name;
    EXPECT_NEAR(m1(1, 2), 0, 1e-12) << name;
    EXPECT_NEAR(m1(0, 0), m1(1, 1), 1e-12) << name;
}

} // End anonymous namespace


#define SPH_KERNEL_TESTS(Kernel, Dim)                                          \
    TEST(sphKernels, normalisation_##Kernel##_##Dim##D)                        \
    {                                                                          \
        checkNormalisation<kernelCase<kernels::Kernel, Dim>>                   \
            (#Kernel " " #Dim "D");                                            \
    }                                                                          \
    TEST(sphKernels, derivative_##Kernel##_##Dim##D)                           \
    {                                                                          \
        checkDerivative<kernelCase<kernels::Kernel, Dim>>                      \
            (#Kernel " " #Dim "D");                                            \
    }                                                                          \
    TEST(sphKernels, support_##Kernel##_##Dim##D)                              \
    {                                                                          \
        checkSupport<kernelCase<kernels::Kernel, Dim>>(#Kernel " " #Dim "D");  \
    }                                                                          \
    TEST(sphKernels, latticeMoments_##Kernel##_##Dim##D)                       \
    {                                                                          \
        checkLatticeMoments<kernelCase<kernels::Kernel, Dim>>                  \
            (#Kernel " " #Dim "D");                                            \
    }

SPH_KERNEL_TESTS(wendlandC2, 2)
SPH_KERNEL_TESTS(wendlandC2, 3)
SPH_KERNEL_TESTS(wendlandC4, 2)
SPH_KERNEL_TESTS(wendlandC4, 3)
SPH_KERNEL_TESTS(cubicSpline, 2)
SPH_KERNEL_TESTS(cubicSpline, 3)


TEST(sphKernels, namesInTheOrderOfKernelType)
{
    const std::vector<std::string>& n = kernels::names();
    ASSERT_EQ(n.size(), 3u);
    EXPECT_EQ(n[int(kernels::kernelType::wendlandC2)], "wendlandC2");
    EXPECT_EQ(n[int(kernels::kernelType::wendlandC4)], "wendlandC4");
    EXPECT_EQ(n[int(kernels::kernelType::cubicSpline)], "cubicSpline");
}


// ************************************************************************* //
