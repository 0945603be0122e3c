/*---------------------------------------------------------------------------*\
    KernelAccess.hpp -- where the populations of the hot loop's nodes live
    (streaming/FluidKernel.hpp): the three memory patterns (Access), the
    per-row pointers (RowArgs) and the loads and stores of one node, with
    AVX-512 also of one masked vector of nodes.
\*---------------------------------------------------------------------------*/
#pragma once

#include "lattice/D2Q9.hpp"

#include <cstddef>
#include <utility>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace lbm
{
namespace kernel
{

template<int I>
struct Dir
{
    static constexpr double cx = D2Q9::dir[I].cx;
    static constexpr double cy = D2Q9::dir[I].cy;
    static constexpr double w = D2Q9::dir[I].w;
    static constexpr int opp = D2Q9::dir[I].opp;
    static constexpr int ix = D2Q9::dir[I].cx;
    static constexpr int iy = D2Q9::dir[I].cy;
};

//- Memory pattern of a sweep (see the header)
enum class Access { pull, aaNonlocal, aaLocal };

//- Pointers of one row sweep, at the run's first node k = 0: per-row
//  pointers, so that a run's loop sets up nine (AA) or eighteen (pull)
//  bases and no offsets (a row has many short runs)
struct RowArgs
{
    //- pull: ld_i[k] = f*_i of the source node of k (s_i[n - off_i])
    const double* ld[9];
    //- pull: d_i at node k;  aaNonlocal: the slot s_i[n - off_i] of link i
    //  of node k, read and written;  aaLocal: slot (i, k), read as f_-i
    double* st[9];
    double* rho;
    double* ux;
    double* uy;
};

//- RowArgs from node n on, with the source offsets off_i of the nodes
//  (every source in the lattice, so every pointer is inside its plane)
template<Access A>
inline RowArgs rowArgs
(
    double* const (&src)[9], double* const (&dst)[9], std::size_t n,
    const std::ptrdiff_t (&off)[9], double* rho, double* ux, double* uy
)
{
    RowArgs a;
    for (int i = 0; i < 9; ++i)
    {
        const std::ptrdiff_t source = static_cast<std::ptrdiff_t>(n) - off[i];
        a.ld[i] = src[i] + source;
        a.st[i] = A == Access::pull ? dst[i] + n
                : A == Access::aaNonlocal ? src[i] + source
                : src[i] + n;
    }
    a.rho = rho + n;
    a.ux = ux + n;
    a.uy = uy + n;
    return a;
}

using Seq = std::make_index_sequence<9>;

template<Access A, std::size_t... I>
[[gnu::always_inline]] inline void load
(
    const RowArgs& a, std::size_t k, double (&f)[9], std::index_sequence<I...>
)
{
    if constexpr (A == Access::aaLocal)
    {
        ((f[I] = a.st[Dir<I>::opp][k]), ...);
    }
    else if constexpr (A == Access::aaNonlocal)
    {
        ((f[I] = a.st[I][k]), ...);
    }
    else
    {
        ((f[I] = a.ld[I][k]), ...);
    }
}

template<Access A, std::size_t... I>
[[gnu::always_inline]] inline void store
(
    const RowArgs& a, std::size_t k, const double (&out)[9],
    std::index_sequence<I...>
)
{
    if constexpr (A == Access::aaNonlocal)
    {
        ((a.st[I][k] = out[Dir<I>::opp]), ...);
    }
    else
    {
        ((a.st[I][k] = out[I]), ...);
    }
}

template<bool StoreMacro>
[[gnu::always_inline]] inline void storeMacro
(
    const RowArgs& a, std::size_t n, double rho, double ux, double uy
)
{
    if constexpr (StoreMacro)
    {
        a.rho[n] = rho;
        a.ux[n] = ux;
        a.uy[n] = uy;
    }
}

#if defined(__AVX512F__)
// Runs are short in a packing: the compiler's own vectorisation would end
// each run in a costly scalar remainder.  With AVX-512 the remainder
// (< 8 nodes) is one masked vector (masked loads do not touch the lanes
// beyond the run, masked stores leave them alone), with the same
// expressions as the full vectors.  Those stay in the compiler's own loop,
// which beats a whole-run masked loop (broadcasts and spills): hence both.
#define LBM_KERNEL_MASKED_VECTORS 1

using Vec = double __attribute__((vector_size(64)));

inline __mmask8 laneMask(std::size_t left)
{
    return left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1u);
}

template<Access A, std::size_t... I>
[[gnu::always_inline]] inline void loadV
(
    const RowArgs& a, std::size_t k, __mmask8 m, Vec (&f)[9],
    std::index_sequence<I...>
)
{
    // Lanes beyond the run read as 0.1: finite, so no NaN arithmetic
    const __m512d fill = _mm512_set1_pd(0.1);
    if constexpr (A == Access::aaLocal)
    {
        ((f[I] = Vec(_mm512_mask_loadu_pd(fill, m, a.st[Dir<I>::opp] + k))),
         ...);
    }
    else if constexpr (A == Access::aaNonlocal)
    {
        ((f[I] = Vec(_mm512_mask_loadu_pd(fill, m, a.st[I] + k))), ...);
    }
    else
    {
        ((f[I] = Vec(_mm512_mask_loadu_pd(fill, m, a.ld[I] + k))), ...);
    }
}

template<Access A, std::size_t... I>
[[gnu::always_inline]] inline void storeV
(
    const RowArgs& a, std::size_t k, __mmask8 m, const Vec (&out)[9],
    std::index_sequence<I...>
)
{
    if constexpr (A == Access::aaNonlocal)
    {
        (_mm512_mask_storeu_pd(a.st[I] + k, m, __m512d(out[Dir<I>::opp])),
         ...);
    }
    else
    {
        (_mm512_mask_storeu_pd(a.st[I] + k, m, __m512d(out[I])), ...);
    }
}

template<bool StoreMacro>
[[gnu::always_inline]] inline void storeMacroV
(
    const RowArgs& a, std::size_t n, __mmask8 m, Vec rho, Vec ux, Vec uy
)
{
    if constexpr (StoreMacro)
    {
        _mm512_mask_storeu_pd(a.rho + n, m, __m512d(rho));
        _mm512_mask_storeu_pd(a.ux + n, m, __m512d(ux));
        _mm512_mask_storeu_pd(a.uy + n, m, __m512d(uy));
    }
}
#endif

} // namespace kernel
} // namespace lbm
