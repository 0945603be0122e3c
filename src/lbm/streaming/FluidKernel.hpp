/*---------------------------------------------------------------------------*\
    FluidKernel.hpp -- the vectorisable stream-collide kernels of the hot
    loop: runs of pure-fluid interior nodes of one row, and packets of
    nodes each covered by at most one disk (IMB; B = 0 on fluid lanes).

    Same physics as Bgk::relax / Trt::relax with wColl = 1 and F = g
    (checked against them by the fused == split test), but written as
    straight-line code over compile-time directions (a fold over
    std::index_sequence) so that the compiler keeps the nine populations in
    registers and vectorises across x: about three times faster than the
    generic per-node path, which still handles boundary and shared nodes.

    The arithmetic of a node (collide*) is separate from where its
    populations live (Access), so the three memory patterns run the same
    floating-point operations and give the same results:
      pull        two lattices: f_i = s_i[n - off_i], d_i[n] = f*_i;
      aaNonlocal  in place (AA pattern, from the natural layout where slot
                  (i, n) holds f*_i(n)): f_i = s_i[n - off_i], and f*_-i
                  goes back into that same slot, i.e. already streamed to
                  its destination n + c_-i but stored under the opposite
                  direction (the swapped layout);
      aaLocal     in place, from the swapped layout: f_i = s_-i[n],
                  f*_i -> s_i[n] (back to the natural layout).
    In both AA steps a node reads and writes the same nine slots and no
    other node touches them, so the sweep is in place with any order and
    any number of threads.  off_i = c_ix + nx c_iy (all sources inside the
    lattice: interior rows of a periodic-y lattice are handled by the
    caller through per-row offsets, folded into the row's pointers by
    rowArgs).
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

//- c x for a lattice component c in {-1, 0, 1} known at compile time.  A
//  zero term is -0.0, which the compiler drops from sums exactly (x + -0.0
//  == x for every x), whereas 0.0 * x must be computed (IEEE: x may be
//  inf or NaN): this removes a third of the moment and c.u arithmetic
template<int C, class T>
[[gnu::always_inline]] inline T cmul(T x)
{
    if constexpr (C == 0) { return -T{}; }
    else if constexpr (C == 1) { return x; }
    else { return -x; }
}

//- c_i . (x, y)
template<int I, class T>
[[gnu::always_inline]] inline T cdot(T x, T y)
{
    return cmul<Dir<I>::ix>(x) + cmul<Dir<I>::iy>(y);
}

//- One direction of each opposite pair (i, -i): the pair-wise updates
//  below share the even and odd parts of i and -i
using Pairs = std::index_sequence<1, 2, 5, 6>;

//- Memory pattern of a sweep (see the header)
enum class Access { pull, aaNonlocal, aaLocal };

//- Pointers of one row sweep, at the run's first node k = 0: per-row
//  pointers, so that a run's loop sets up nine (AA) or eighteen (pull)
//  bases and no offsets (the set-up was ~150 instructions a run, with
//  ~15 runs a row)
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

//- Rest population from mass conservation: the nine rounded updates
//  otherwise lose ~1e-16 of mass per node and step with a consistent
//  sign, a drift visible after 1e5 steps (TestPoiseuille)
template<class T>
[[gnu::always_inline]] inline void closeMass(T rho, T (&out)[9])
{
    out[0] = rho - (out[1] + out[2] + out[3] + out[4] + out[5] + out[6]
        + out[7] + out[8]);
}

//- Density, momentum and half-force velocity u = (j + g/2)/rho of a node,
//  shared by the BGK, TRT and solid (IMB) updates
template<bool Force, class T, class G, std::size_t... I>
[[gnu::always_inline]] inline void nodeMoments
(
    const T (&f)[9], T& rho, T& jx, T& jy, T& ux, T& uy, G gx, G gy,
    std::index_sequence<I...>
)
{
    rho = (f[I] + ...);
    jx = (cmul<Dir<I>::ix>(f[I]) + ...);
    jy = (cmul<Dir<I>::iy>(f[I]) + ...);
    // One division: a vector divide costs as much as the rest of a node
    const T rhoInv = 1.0 / rho;
    ux = Force ? (jx + 0.5 * gx) * rhoInv : jx * rhoInv;
    uy = Force ? (jy + 0.5 * gy) * rhoInv : jy * rhoInv;
}


//- BGK node with Guo forcing F = g.  T is double, or a SIMD vector of
//  nodes (GCC vector extension, see the AVX-512 runs below): the same
//  expressions either way
//  Force false: g = 0, the Guo terms are left out at compile time (the
//  seed's pressure-driven cases)
template<bool Force, class T, std::size_t... I>
[[gnu::always_inline]] inline void bgkCollide
(
    const T (&f)[9], T (&out)[9], T& rho, T& ux, T& uy, double om, double gx,
    double gy, std::index_sequence<I...>
)
{
    T jx, jy;
    nodeMoments<Force>(f, rho, jx, jy, ux, uy, gx, gy, std::index_sequence<I...>{});
    const T uu = 1.5 * (ux * ux + uy * uy);
    const double sF = 1.0 - 0.5 * om;
    (
        (out[I] = f[I]
          - om * (f[I] - Dir<I>::w * rho
                * (1.0 + 3.0 * cdot<I>(ux, uy)
                 + 4.5 * cdot<I>(ux, uy)
                       * cdot<I>(ux, uy) - uu))),
        ...
    );
    if constexpr (Force)
    {
        const T uF = 3.0 * (ux * gx + uy * gy);
        (
            (out[I] += sF * Dir<I>::w
                * (3.0 * cdot<I>(gx, gy) - uF
                 + 9.0 * cdot<I>(ux, uy) * cdot<I>(gx, gy))),
            ...
        );
    }
    closeMass(rho, out);
}

//- Guo's forcing terms of the pair (i, -i) added to its even and odd
//  updates E, O (S+ = w (9 cu cF - 3 uF), S- = w 3 cF), then the pair's
//  post-collision populations f*_+-i = f_+-i + E +- O; shared by the TRT
//  and the solid (IMB) pair updates
template<bool Force, int I, class T, class G, class R>
[[gnu::always_inline]] inline void finishPair
(
    const T (&f)[9], T (&out)[9], T cu, T uF, R sP, R sM, G gx, G gy, T E,
    T O
)
{
    constexpr int o = Dir<I>::opp;
    if constexpr (Force)
    {
        const G cg = cdot<I>(gx, gy);
        E += sP * (Dir<I>::w * (9.0 * cu * cg - uF));
        O += sM * (Dir<I>::w * 3.0 * cg);
    }
    out[I] = f[I] + E + O;
    out[o] = f[o] + E - O;
}

//- TRT update of the pair (i, -i):
//    f*_+-i = f_+-i + E +- O,
//    E = -oP (f+ - feq+) + sP S+,  O = -oM (f- - feq-) + sM S-,
//  with the even/odd parts feq+ = w rho (1 + 4.5 cu^2 - 1.5 uu), feq- =
//  w rho 3 cu and Guo's S+ = w (9 cu cF - 3 uF), S- = w 3 cF (finishPair)
template<bool Force, int I, class T, class G, class R>
[[gnu::always_inline]] inline void trtPair
(
    const T (&f)[9], T (&out)[9], T rho, T ux, T uy, T uu, T uF, R oP, R oM,
    R sP, R sM, G gx, G gy
)
{
    constexpr int o = Dir<I>::opp;
    const T cu = cdot<I>(ux, uy);
    const T wr = Dir<I>::w * rho;
    const T E =
        -(oP * (0.5 * (f[I] + f[o]) - wr * (1.0 + 4.5 * cu * cu - uu)));
    const T O = -(oM * (0.5 * (f[I] - f[o]) - wr * 3.0 * cu));
    finishPair<Force, I>(f, out, cu, uF, sP, sM, gx, gy, E, O);
}

template<bool Force, class T, class G, class R, std::size_t... I>
[[gnu::always_inline]] inline void trtPairs
(
    const T (&f)[9], T (&out)[9], T rho, T ux, T uy, T uu, T uF, R oP, R oM,
    R sP, R sM, G gx, G gy, std::index_sequence<I...>
)
{
    (trtPair<Force, I>(f, out, rho, ux, uy, uu, uF, oP, oM, sP, sM, gx, gy),
     ...);
}

//- TRT node with Guo forcing F = g split into even and odd parts
template<bool Force, class T, std::size_t... I>
[[gnu::always_inline]] inline void trtCollide
(
    const T (&f)[9], T (&out)[9], T& rho, T& ux, T& uy, double oP, double oM,
    double gx, double gy, std::index_sequence<I...>
)
{
    T jx, jy;
    nodeMoments<Force>(f, rho, jx, jy, ux, uy, gx, gy, std::index_sequence<I...>{});
    const T uu = 1.5 * (ux * ux + uy * uy);
    const T uF = Force ? 3.0 * (ux * gx + uy * gy) : uu;  // unused if !Force
    const double sP = 1.0 - 0.5 * oP;
    const double sM = 1.0 - 0.5 * oM;
    trtPairs<Force>(f, out, rho, ux, uy, uu, uF, oP, oM, sP, sM, gx, gy,
                    Pairs{});
    closeMass(rho, out);
}

#if defined(__AVX512F__)
// Runs are short in a packing (about 17 cells across a disk, 25 between
// two): the compiler's own vectorisation ends each run in a scalar
// remainder, which took about 40 % of the time of the solid runs
// (perf).  With AVX-512 the remainder (< 8 nodes) is one masked vector
// (masked loads do not touch the lanes beyond the run, masked stores
// leave them alone), with the same expressions as above.  Written as a
// whole-run masked loop the code was 25 % slower than the compiler's own
// loop for the full vectors (broadcasts and spills), hence both.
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

//- Sweep nodes [n0, n1) of a row of fluid nodes (indices here and below
//  count from the RowArgs' first node); collide(f, out, rho, ux, uy) is a
//  generic lambda, called with double and with Vec
template<Access A, bool StoreMacro, class Collide>
[[gnu::always_inline]]
inline void fluidRun(const RowArgs& a, std::size_t n0, std::size_t n1,
                     const Collide& collide)
{
    // Local copy: the compiler cannot otherwise prove that the stores do
    // not modify the pointer table, and does not vectorise
    const RowArgs la = a;
    // Whole vectors by the compiler's own loop; the remainder (< 8
    // nodes) as one masked vector
    std::size_t nEnd = n1;
#ifdef LBM_KERNEL_MASKED_VECTORS
    nEnd = n0 + (n1 - n0) / 8 * 8;
#endif
    #pragma omp simd
    for (std::size_t n = n0; n < nEnd; ++n)
    {
        double f[9], out[9], rho, ux, uy;
        load<A>(la, n, f, Seq{});
        collide(f, out, rho, ux, uy);
        store<A>(la, n, out, Seq{});
        storeMacro<StoreMacro>(la, n, rho, ux, uy);
    }
#ifdef LBM_KERNEL_MASKED_VECTORS
    if (nEnd < n1)
    {
        const std::size_t n = nEnd;
        const __mmask8 m = laneMask(n1 - n);
        Vec f[9], out[9], rho, ux, uy;
        loadV<A>(la, n, m, f, Seq{});
        collide(f, out, rho, ux, uy);
        storeV<A>(la, n, m, out, Seq{});
        storeMacroV<StoreMacro>(la, n, m, rho, ux, uy);
    }
#endif
}

//- Sweep nodes [n0, n1) of a row with BGK
template<Access A, bool StoreMacro, bool Force>
[[gnu::always_inline]]
inline void bgkRun(const RowArgs& a, std::size_t n0, std::size_t n1,
                   double om, double gx, double gy)
{
    fluidRun<A, StoreMacro>
    (
        a, n0, n1,
        [=](const auto& f, auto& out, auto& rho, auto& ux, auto& uy)
            [[gnu::always_inline]]
        {
            bgkCollide<Force>(f, out, rho, ux, uy, om, gx, gy, Seq{});
        }
    );
}

//- Sweep nodes [n0, n1) of a row with TRT
template<Access A, bool StoreMacro, bool Force>
[[gnu::always_inline]]
inline void trtRun(const RowArgs& a, std::size_t n0, std::size_t n1,
                   double oP, double oM, double gx, double gy)
{
    fluidRun<A, StoreMacro>
    (
        a, n0, n1,
        [=](const auto& f, auto& out, auto& rho, auto& ux, auto& uy)
            [[gnu::always_inline]]
        {
            trtCollide<Force>(f, out, rho, ux, uy, oP, oM, gx, gy, Seq{});
        }
    );
}

//- Per-lane data of a packet: a run of cells of one row, each covered by
//  at most one disk (B = 0 on its fluid lanes)
struct SolidArgs
{
    //- Weight B of Eq. 15 of each lane
    const double* B;
    //- Solid velocity at each lane (v + omega x r); read only when moving
    const double* usx;
    const double* usy;
    //- Force on the disk from each lane (written)
    double* fx;
    double* fy;
};

//- TRT and solid update of the pair (i, -i) of a node of weight B, Eq. 14
//  and 16 in even/odd parts:
//    f*_+-i = f_+-i + E +- O,
//    E = -a (f+ - feq+(u)) + B (feq+(U_s) - feq+(u)),
//    O = -b (f- - feq-(u)) + q,  q = B (feq-(U_s) + feq-(u) - 2 f-),
//  a, b = (1 - B) x the TRT rates; q is the odd part of B Omega^S_i, so the
//  force on the disk is -2 sum over pairs of c_i q (Eq. 17).  With B = 0
//  this is trtPair.  Moving false: U_s = 0, feq+(U_s) = w rho, feq- = 0
template<bool Force, bool Moving, int I, class T>
[[gnu::always_inline]] inline void solidPair
(
    const T (&f)[9], T (&out)[9], T rho, T ux, T uy, T uu, T vx, T vy, T vv,
    T uF, T a, T b, T sP, T sM, T gx, T gy, T B, T& qx, T& qy
)
{
    constexpr int o = Dir<I>::opp;
    const T cu = cdot<I>(ux, uy);
    const T wr = Dir<I>::w * rho;
    const T fm = 0.5 * (f[I] - f[o]);
    const T eqP = wr * (1.0 + 4.5 * cu * cu - uu);
    const T nM = fm - wr * 3.0 * cu;
    T sEqP = wr;
    T q = -(nM + fm);
    if constexpr (Moving)
    {
        const T cv = cdot<I>(vx, vy);
        sEqP = wr * (1.0 + 4.5 * cv * cv - vv);
        q += wr * 3.0 * cv;
    }
    q = B * q;
    T E = B * (sEqP - eqP) - a * (0.5 * (f[I] + f[o]) - eqP);
    T O = q - b * nM;
    finishPair<Force, I>(f, out, cu, uF, sP, sM, gx, gy, E, O);
    qx += cmul<Dir<I>::ix>(q);
    qy += cmul<Dir<I>::iy>(q);
}

template<bool Force, bool Moving, class T, std::size_t... I>
[[gnu::always_inline]] inline void solidPairs
(
    const T (&f)[9], T (&out)[9], T rho, T ux, T uy, T uu, T vx, T vy, T vv,
    T uF, T a, T b, T sP, T sM, T gx, T gy, T B, T& qx, T& qy,
    std::index_sequence<I...>
)
{
    (solidPair<Force, Moving, I>(f, out, rho, ux, uy, uu, vx, vy, vv, uF, a,
                                 b, sP, sM, gx, gy, B, qx, qy), ...);
}

//- Node of weight B covered by at most one disk, Eq. 14 and 16 (same
//  physics as collideNode in Simulation.cpp, which handles cells shared by
//  several disks):
//    F = wF g (wF = 1 - B, or 1 with the force on the mixture),
//    u = (j + F/2)/rho,
//    f*_i = f_i + (1 - B) Omega_i^TRT(rho, u) + F_i^Guo(F, u)
//           + B (f_-i - f_i + feq_i(rho, U_s) - feq_-i(rho, u)),
//  TRT rates scaled by 1 - B and Guo prefactors following them; BGK is
//  oP = oM.  Force on the disk: -B sum_i Omega^S_i c_i (Eq. 17).
template<bool Force, bool ForceOnSolid, bool Moving, class T,
         std::size_t... I>
[[gnu::always_inline]] inline void solidCollide
(
    const T (&f)[9], T (&out)[9], T& rho, T& ux, T& uy, T& fxDisk,
    T& fyDisk, T B, T vx, T vy, double oP0, double oM0, double gx0,
    double gy0, std::index_sequence<I...>
)
{
    // wF = 1 (mixture) or 1 - B; T{} + x broadcasts a scalar
    const T wF = ForceOnSolid ? T{} + 1.0 : 1.0 - B;
    const T gx = wF * gx0;
    const T gy = wF * gy0;
    const T a = (1.0 - B) * oP0;
    const T b = (1.0 - B) * oM0;
    T jx, jy;
    nodeMoments<Force>(f, rho, jx, jy, ux, uy, gx, gy, std::index_sequence<I...>{});
    const T uu = 1.5 * (ux * ux + uy * uy);
    // Unused unless Force / Moving: dropped by the compiler
    const T uF = 3.0 * (ux * gx + uy * gy);
    const T sP = 1.0 - 0.5 * a;
    const T sM = 1.0 - 0.5 * b;
    const T vv = 1.5 * (vx * vx + vy * vy);
    T qx = -T{};
    T qy = -T{};
    solidPairs<Force, Moving>(f, out, rho, ux, uy, uu, vx, vy, vv, uF, a, b,
                              sP, sM, gx, gy, B, qx, qy, Pairs{});
    closeMass(rho, out);
    fxDisk = -2.0 * qx;
    fyDisk = -2.0 * qy;
}

//- Sweep the packet [n0, n1) of a row; k = n - n0 indexes its lane data
template<Access A, bool StoreMacro, bool Force, bool ForceOnSolid,
         bool Moving>
[[gnu::always_inline]]
inline void solidRun(const RowArgs& a, const SolidArgs& sa, std::size_t n0,
                     std::size_t n1, double oP, double oM, double gx,
                     double gy)
{
    const RowArgs la = a;
    const SolidArgs lsa = sa;
    // Whole vectors by the compiler's own loop; the remainder (< 8
    // nodes, only where a packet meets a shared cell or the row's end) as
    // one masked vector
    std::size_t nEnd = n1;
#ifdef LBM_KERNEL_MASKED_VECTORS
    nEnd = n0 + (n1 - n0) / 8 * 8;
#endif
    #pragma omp simd
    for (std::size_t n = n0; n < nEnd; ++n)
    {
        const std::size_t k = n - n0;
        double f[9], out[9], rho, ux, uy;
        load<A>(la, n, f, Seq{});
        solidCollide<Force, ForceOnSolid, Moving>
        (
            f, out, rho, ux, uy, lsa.fx[k], lsa.fy[k], lsa.B[k],
            Moving ? lsa.usx[k] : 0.0, Moving ? lsa.usy[k] : 0.0, oP, oM, gx,
            gy, Seq{}
        );
        store<A>(la, n, out, Seq{});
        storeMacro<StoreMacro>(la, n, rho, ux, uy);
    }
#ifdef LBM_KERNEL_MASKED_VECTORS
    if (nEnd < n1)
    {
        const std::size_t n = nEnd;
        const std::size_t k = n - n0;
        const __mmask8 m = laneMask(n1 - n);
        Vec f[9], out[9], rho, ux, uy, fx, fy;
        const Vec zero = Vec{} + 0.0;
        loadV<A>(la, n, m, f, Seq{});
        solidCollide<Force, ForceOnSolid, Moving>
        (
            f, out, rho, ux, uy, fx, fy,
            Vec(_mm512_maskz_loadu_pd(m, lsa.B + k)),
            Moving ? Vec(_mm512_maskz_loadu_pd(m, lsa.usx + k)) : zero,
            Moving ? Vec(_mm512_maskz_loadu_pd(m, lsa.usy + k)) : zero,
            oP, oM, gx, gy, Seq{}
        );
        storeV<A>(la, n, m, out, Seq{});
        _mm512_mask_storeu_pd(lsa.fx + k, m, __m512d(fx));
        _mm512_mask_storeu_pd(lsa.fy + k, m, __m512d(fy));
        storeMacroV<StoreMacro>(la, n, m, rho, ux, uy);
    }
#endif
}

} // namespace kernel
} // namespace lbm
