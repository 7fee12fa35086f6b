/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular::lanes

Description
    Packs of doubles in one SIMD register, for the batched contact kernel
    (contactKernelBatch.H): d2 (SSE2, in every x86-64) and, where the
    build targets AVX, d4.  Both give the same operations (arithmetic,
    square root, comparisons giving lane masks, selection) and every one
    is the IEEE operation lane by lane, so a lane's result does not
    depend on the pack's width or on the other lanes.  widest is the
    widest pack of the build.

    The 3-vector pack vec<D> (x, y, z components in lanes) and its
    algebra are written once for any pack.

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_simdLanes_H
#define slurry_granular_simdLanes_H

#include <immintrin.h>

namespace Foam
{
namespace slurry
{
namespace granular
{
namespace lanes
{

//- Two doubles in an SSE2 register
struct d2
{
    static constexpr int size = 2;
    __m128d v;

    d2() = default;
    explicit d2(const __m128d x) : v(x) {}
    static d2 all(const double a) { return d2(_mm_set1_pd(a)); }
    static d2 load(const double* p) { return d2(_mm_loadu_pd(p)); }
    void store(double* p) const { _mm_storeu_pd(p, v); }

    friend d2 operator+(d2 a, d2 b) { return d2(_mm_add_pd(a.v, b.v)); }
    friend d2 operator-(d2 a, d2 b) { return d2(_mm_sub_pd(a.v, b.v)); }
    friend d2 operator*(d2 a, d2 b) { return d2(_mm_mul_pd(a.v, b.v)); }
    friend d2 operator/(d2 a, d2 b) { return d2(_mm_div_pd(a.v, b.v)); }
    friend d2 operator-(d2 a) { return d2(_mm_xor_pd(a.v, _mm_set1_pd(-0.0))); }
    friend d2 sqrt(d2 a) { return d2(_mm_sqrt_pd(a.v)); }
    friend d2 abs(d2 a) { return d2(_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)); }

    //- Lane masks (all bits set where true)
    friend d2 gt(d2 a, d2 b) { return d2(_mm_cmpgt_pd(a.v, b.v)); }
    friend d2 lt(d2 a, d2 b) { return d2(_mm_cmplt_pd(a.v, b.v)); }
    friend d2 le(d2 a, d2 b) { return d2(_mm_cmple_pd(a.v, b.v)); }
    friend d2 ne(d2 a, d2 b) { return d2(_mm_cmpneq_pd(a.v, b.v)); }
    friend d2 operator|(d2 a, d2 b) { return d2(_mm_or_pd(a.v, b.v)); }

    //- Whether a mask is set in some lane, in every lane
    friend bool any(d2 m) { return _mm_movemask_pd(m.v) != 0; }
    friend bool all(d2 m) { return _mm_movemask_pd(m.v) == 3; }

    //- m ? a : b, lane by lane
    friend d2 select(d2 m, d2 a, d2 b)
    {
        return d2(_mm_or_pd(_mm_and_pd(m.v, a.v), _mm_andnot_pd(m.v, b.v)));
    }
};


#ifdef __AVX__

//- Four doubles in an AVX register
struct d4
{
    static constexpr int size = 4;
    __m256d v;

    d4() = default;
    explicit d4(const __m256d x) : v(x) {}
    static d4 all(const double a) { return d4(_mm256_set1_pd(a)); }
    static d4 load(const double* p) { return d4(_mm256_loadu_pd(p)); }
    void store(double* p) const { _mm256_storeu_pd(p, v); }

    friend d4 operator+(d4 a, d4 b) { return d4(_mm256_add_pd(a.v, b.v)); }
    friend d4 operator-(d4 a, d4 b) { return d4(_mm256_sub_pd(a.v, b.v)); }
    friend d4 operator*(d4 a, d4 b) { return d4(_mm256_mul_pd(a.v, b.v)); }
    friend d4 operator/(d4 a, d4 b) { return d4(_mm256_div_pd(a.v, b.v)); }
    friend d4 operator-(d4 a)
    {
        return d4(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)));
    }
    friend d4 sqrt(d4 a) { return d4(_mm256_sqrt_pd(a.v)); }
    friend d4 abs(d4 a)
    {
        return d4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v));
    }

    //- Lane masks, the predicates of SSE2's comparisons
    friend d4 gt(d4 a, d4 b) { return d4(_mm256_cmp_pd(a.v, b.v, _CMP_GT_OS)); }
    friend d4 lt(d4 a, d4 b) { return d4(_mm256_cmp_pd(a.v, b.v, _CMP_LT_OS)); }
    friend d4 le(d4 a, d4 b) { return d4(_mm256_cmp_pd(a.v, b.v, _CMP_LE_OS)); }
    friend d4 ne(d4 a, d4 b) { return d4(_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)); }
    friend d4 operator|(d4 a, d4 b) { return d4(_mm256_or_pd(a.v, b.v)); }

    friend bool any(d4 m) { return _mm256_movemask_pd(m.v) != 0; }
    friend bool all(d4 m) { return _mm256_movemask_pd(m.v) == 15; }

    friend d4 select(d4 m, d4 a, d4 b)
    {
        return d4(_mm256_blendv_pd(b.v, a.v, m.v));
    }
};

typedef d4 widest;

#else

typedef d2 widest;

#endif


//- D::size 3-vectors, component-wise in lanes
template<class D>
struct vec
{
    D x, y, z;
};

template<class D>
inline vec<D> operator+(const vec<D>& a, const vec<D>& b)
{
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}

template<class D>
inline vec<D> operator-(const vec<D>& a, const vec<D>& b)
{
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}

template<class D>
inline vec<D> operator-(const vec<D>& a)
{
    return {-a.x, -a.y, -a.z};
}

template<class D>
inline vec<D> operator*(const D s, const vec<D>& a)
{
    return {s*a.x, s*a.y, s*a.z};
}

template<class D>
inline vec<D> operator*(const vec<D>& a, const D s)
{
    return {a.x*s, a.y*s, a.z*s};
}

template<class D>
inline D dot(const vec<D>& a, const vec<D>& b)
{
    return a.x*b.x + a.y*b.y + a.z*b.z;
}

template<class D>
inline D norm2(const vec<D>& a)
{
    return a.x*a.x + a.y*a.y + a.z*a.z;
}

template<class D>
inline vec<D> cross(const vec<D>& a, const vec<D>& b)
{
    return {a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x};
}

template<class D>
inline vec<D> select(const D m, const vec<D>& a, const vec<D>& b)
{
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}


//- The pack of get(l) over the lanes l
template<class D, class Get>
inline D gather(const Get& get)
{
    double a[D::size];
    for (int l = 0; l < D::size; ++l)
    {
        a[l] = get(l);
    }
    return D::load(a);
}

//- The vector pack of the 3-vectors *get(l) (any type with operator[])
template<class D, class Get>
inline vec<D> gather3(const Get& get)
{
    double a[3][D::size];
    for (int l = 0; l < D::size; ++l)
    {
        const auto& p = *get(l);
        a[0][l] = p[0];
        a[1][l] = p[1];
        a[2][l] = p[2];
    }
    return {D::load(a[0]), D::load(a[1]), D::load(a[2])};
}

//- Lane l of the vector pack into *put(l), for every lane
template<class D, class Put>
inline void scatter3(const vec<D>& v, const Put& put)
{
    double a[3][D::size];
    v.x.store(a[0]);
    v.y.store(a[1]);
    v.z.store(a[2]);
    for (int l = 0; l < D::size; ++l)
    {
        auto& p = *put(l);
        p[0] = a[0][l];
        p[1] = a[1][l];
        p[2] = a[2][l];
    }
}

} // End namespace lanes
} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
