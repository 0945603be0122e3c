#include "Simulation.hpp"

#include "contact/PairContact.hpp"
#include "core/Parallel.hpp"
#include "integrator/VelocityVerlet.hpp"
#include "walls/WallContact.hpp"

#include <algorithm>
#include <iostream>
#include <limits>
#include <sstream>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dem
{

// * * * * * * * * * * * * * * * * Setup * * * * * * * * * * * * * * * * * //

void Simulation::setup()
{
    domain.validate();
    if (!(dt > 0.0) || !std::isfinite(dt))
    {
        throw InputError("timeStep must be > 0");
    }
    if (!(viscousDamping >= 0.0))
    {
        throw InputError("viscousDamping must be >= 0");
    }
    const std::size_t n = particles.size();
    buildLawTable();

    if (skin <= 0.0)
    {
        double rmin = std::numeric_limits<double>::infinity();
        for (double r : particles.radius) rmin = std::min(rmin, r);
        skin = n ? 0.2*rmin : 0.0;
    }
    nlist_.setSkin(skin);
    checkTimeStep();

    wallHistory_.assign(n*walls.size(), ContactHistory{});
    wallForce_.assign(n*walls.size(), Vec2::Zero());
    wallEnergy_.assign(n*walls.size(), 0.0);
    wallOverlap_.assign(n*walls.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) domain.wrap(particles.x[i]);
    nlist_.clear();
    nlist_.build(particles, domain);
    dispBound_ = 0.0;
    versionAtBuild_ = particles.version;
    nSetup_ = n;
    ready_ = true;
    computeForces();
}


void Simulation::buildLawTable()
{
    // law table for the materials in use
    int maxMat = 0;
    for (int m : particles.material) maxMat = std::max(maxMat, m);
    for (const Wall& w : walls) maxMat = std::max(maxMat, w.material);
    nMat_ = maxMat + 1;
    lawTable_.assign(nMat_*nMat_, -1);
    std::vector<char> used(nMat_, 0);
    for (int m : particles.material) used[m] = 1;
    for (int a = 0; a < nMat_; ++a)
    {
        for (int b = 0; b < nMat_; ++b)
        {
            if (materials.has(a, b))
            {
                lawTable_[a*nMat_ + b] = materials.index(a, b);
            }
        }
    }
    for (int a = 0; a < nMat_; ++a)
    {
        if (!used[a]) continue;
        for (int b = 0; b < nMat_; ++b)
        {
            if (used[b] && lawTable_[a*nMat_ + b] < 0)
            {
                materials.index(a, b);   // throws with the pair named
            }
        }
        for (const Wall& w : walls)
        {
            if (lawTable_[a*nMat_ + w.material] < 0)
            {
                materials.index(a, w.material);
            }
        }
    }
}


double Simulation::minCollisionTime() const
{
    const ParticleSet& p = particles;
    double tc = std::numeric_limits<double>::infinity();
    for (int a = 0; a < nMat_; ++a)
    {
        // lightest and smallest particle of material a
        double ma = std::numeric_limits<double>::infinity();
        double ra = ma;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.material[i] == a)
            {
                ma = std::min(ma, p.mass[i]);
                ra = std::min(ra, p.radius[i]);
            }
        }
        if (!std::isfinite(ma)) continue;
        for (int b = 0; b < nMat_; ++b)
        {
            const int idx = lawTable_[a*nMat_ + b];
            if (idx < 0) continue;
            const ContactLaw& law = materials.law(idx);
            // against a wall: m* = m_a, R* = r_a
            tc = std::min
            (
                tc, law.collisionTime(ma, ra, p.depth, impactSpeed, ra)
            );
            double mb = std::numeric_limits<double>::infinity();
            double rb = mb;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                if (p.material[i] == b)
                {
                    mb = std::min(mb, p.mass[i]);
                    rb = std::min(rb, p.radius[i]);
                }
            }
            if (std::isfinite(mb))
            {
                tc = std::min
                (
                    tc,
                    law.collisionTime
                    (
                        ma*mb/(ma + mb), ra*rb/(ra + rb), p.depth,
                        impactSpeed, ra + rb
                    )
                );
            }
        }
    }
    return tc;
}


void Simulation::checkTimeStep()
{
    const double tc = minCollisionTime();
    if (!std::isfinite(tc)) return;
    const double ratio = dt/tc;
    std::ostringstream os;
    os << "time step " << dt << " s is " << ratio
       << " of the smallest collision time t_c = " << tc << " s";
    if (ratio > timeStepPolicy.refuseFraction*(1.0 + 1e-9))
    {
        os << " (limit " << timeStepPolicy.refuseFraction
           << "): refused; use dt <= " << timeStepPolicy.warnFraction*tc;
        throw InputError(os.str());
    }
    if (ratio > timeStepPolicy.warnFraction*(1.0 + 1e-9))
    {
        os << " (safe: <= " << timeStepPolicy.warnFraction
           << "); contacts are poorly resolved";
        if (warn) warn(os.str());
        else std::cerr << "dem warning: " << os.str() << '\n';
    }
}


// * * * * * * * * * * * * * * * * Forces  * * * * * * * * * * * * * * * * //

void Simulation::computeForces()
{
    forces(false);
}


namespace
{

//- Background viscous damping of one particle: F -= c m v, T -= c I omega
inline void backgroundDamping
(
    double c, double m, double inertia, const Vec2& v, double omega,
    Vec2& F, double& T
)
{
    F -= c*m*v;
    T -= c*inertia*omega;
}

} // namespace


void Simulation::forces(bool kick)
{
    if (forceHook) forceHook(*this);
    if (nlist_.constantsVersion() != particles.version)
    {
        nlist_.updatePairConstants(particles);
    }
    const int np = static_cast<int>(nlist_.pairs().size());
    pairResult_.resize(np);
    pairEnergy_.resize(np);
    const PairContact pairs
    (
        nlist_, particles, domain, materials, lawTable_.data(), nMat_, dt,
        pairEnergy_.data()
    );
    const WallContact wallContacts
    (
        walls, wallHistory_, wallForce_, wallEnergy_, wallOverlap_,
        particles, materials, lawTable_.data(), nMat_, dt
    );
    const int nb = splitForceBlocks(np);
#ifdef _OPENMP
    if (nb > 1)
    {
        #pragma omp parallel
        forcePhases(pairs, wallContacts, nb, kick);
        return;
    }
#endif
    forcePhases(pairs, wallContacts, nb, kick);
}


int Simulation::splitForceBlocks(int np)
{
    // Blocks: the particles are split into nb contiguous index ranges,
    // nb fixed by the system size (never by the thread count).  Pairs are
    // sorted by i, so block b owns the contiguous pair range with i in it.
    // A pair whose j is in the same block is scattered at once by the
    // block's thread (it alone writes that block's particles); the few
    // pairs reaching into a later block keep their result and are
    // scattered afterwards, in block and pair order, by one thread.  Every
    // particle thus sums the same terms in the same order for any number
    // of threads: bitwise identical results (tests/dem/TestParallel.cpp).
    // With particles numbered by position (lattices, sorted packings) few
    // pairs cross blocks; in random order most do and their scatter is
    // serial (the kernels stay parallel).
    const int n = static_cast<int>(particles.size());
    const PairEntry* const pe = nlist_.pairs().data();
    const int nb = np > ompMinItems ? forceBlocks : 1;
    blockStart_.resize(nb + 1);
    pairStart_.resize(nb + 1);
    for (int b = 0; b < nb; ++b)
    {
        blockStart_[b] = static_cast<int>(static_cast<long long>(b)*n/nb);
        pairStart_[b] = static_cast<int>
        (
            std::lower_bound
            (
                pe, pe + np, blockStart_[b],
                [](const PairEntry& e, int k) { return e.i < k; }
            ) - pe
        );
    }
    blockStart_[nb] = n;
    pairStart_[nb] = np;
    if (static_cast<int>(crossing_.size()) < nb) crossing_.resize(nb);
    return nb;
}


template<class Plain>
void Simulation::pairBlock(const PairContact& pairs, Plain plain, int b)
{
    ParticleSet& p = particles;
    const PairEntry* const pe = pairs.pe;
    PairResult* const res = pairResult_.data();
    Vec2* const f = p.f.data();
    double* const tq = p.torque.data();
    const double* const pm = p.mass.data();
    const Vec2* const pfe = p.fExt.data();
    const double* const pte = p.torqueExt.data();
    const Vec2 g = gravity;

    // the block's particles start from gravity and the external load
    const int k1 = blockStart_[b + 1];
    for (int k = blockStart_[b]; k < k1; ++k)
    {
        f[k] = pm[k]*g + pfe[k];
        tq[k] = pte[k];
    }
    std::vector<int>& cross = crossing_[b].pairs;
    cross.clear();
    const int q1 = pairStart_[b + 1];
    for (int q = pairStart_[b]; q < q1; ++q)
    {
        Vec2 F;
        double Ti, Tj;
        if (pairs(plain, q, F, Ti, Tj))
        {
            const int i = pe[q].i, j = pe[q].j;
            if (j < k1)
            {
                res[q].F = F;
                f[i] += F;
                f[j] -= F;
                tq[i] += Ti;
                tq[j] += Tj;
            }
            else
            {
                res[q] = PairResult{F, Ti, Tj};
                cross.push_back(q);
            }
        }
        else
        {
            res[q].F.setZero();
        }
    }
}


void Simulation::scatterCrossingPairs(int nb)
{
    const PairEntry* const pe = nlist_.pairs().data();
    const PairResult* const res = pairResult_.data();
    Vec2* const f = particles.f.data();
    double* const tq = particles.torque.data();
    for (int b = 0; b < nb; ++b)
    {
        for (const int q : crossing_[b].pairs)
        {
            const int i = pe[q].i, j = pe[q].j;
            f[i] += res[q].F;
            f[j] -= res[q].F;
            tq[i] += res[q].Ti;
            tq[j] += res[q].Tj;
        }
    }
}


void Simulation::forcePhases
(
    const PairContact& pairs, const WallContact& wallContacts, int nb,
    bool kick
)
{
    // The three phases: pair blocks, crossing pairs, then per particle the
    // walls, damping and (kick) the second half kick.  Their worksharing
    // directives are orphaned: inside the parallel region of forces() they
    // share the work; with one block (or without OpenMP) they run on the
    // calling thread alone, in the same order, without the team start-up
    // a parallel region costs even with a false if-clause
    // (core/Parallel.hpp)
    ParticleSet& p = particles;
    const int n = static_cast<int>(p.size());
    const bool plainLinear = pairs.plainLinear;
    const double damp = viscousDamping;
    const double h = dt;
    Vec2* const f = p.f.data();
    double* const tq = p.torque.data();
    const double* const pm = p.mass.data();
    const double* const pinert = p.inertia.data();
    const Vec2* const pv = p.v.data();
    const double* const pw = p.omega.data();
#ifdef _OPENMP
    #pragma omp for schedule(static)
#endif
    for (int b = 0; b < nb; ++b)
    {
        if (plainLinear) pairBlock(pairs, std::true_type{}, b);
        else pairBlock(pairs, std::false_type{}, b);
    }
#ifdef _OPENMP
    #pragma omp single
#endif
    scatterCrossingPairs(nb);
#ifdef _OPENMP
    #pragma omp for schedule(static)
#endif
    for (int k = 0; k < n; ++k)
    {
        wallContacts(k, f[k], tq[k]);
        if (damp > 0.0)
        {
            backgroundDamping
            (
                damp, pm[k], pinert[k], pv[k], pw[k], f[k], tq[k]
            );
        }
        if (kick) VelocityVerlet::kick(p, 0.5*h, k);
    }
}


// * * * * * * * * * * * * * * * * Time loop * * * * * * * * * * * * * * * //

void Simulation::step()
{
    if (!ready_ || nSetup_ != particles.size()) setup();
    const bool periodic = domain.periodicX || domain.periodicY;
    const double vmax = VelocityVerlet::beforeForces
    (
        particles, dt, periodic ? &domain : nullptr
    );
    for (Wall& w : walls) w.move(dt);
    // cheap conservative bound on the largest displacement since the last
    // build; the exact per-particle check runs only when the bound (or a
    // radius change) says a rebuild may be due
    dispBound_ += vmax*dt;
    if
    (
        2.0*dispBound_ >= nlist_.skin()
     || particles.version != versionAtBuild_
    )
    {
        if (nlist_.needsRebuild(particles, domain))
        {
            nlist_.build(particles, domain);
            dispBound_ = 0.0;
            versionAtBuild_ = particles.version;
        }
        else if (particles.version == versionAtBuild_)
        {
            // bound too pessimistic: restart it from the exact value
            dispBound_ = nlist_.maxDisplacement(particles, domain);
        }
    }
    // forces, then the second half kick of each particle in the same loop
    // (VelocityVerlet::kick, fused: one pass and one barrier less)
    forces(true);
    time_ += dt;
    ++steps_;
}


int Simulation::advance(double interval)
{
    if (!(interval > 0.0)) return 0;
    if (!ready_ || nSetup_ != particles.size()) setup();
    const int nSub = std::max(1, static_cast<int>(std::ceil(interval/dt - 1e-9)));
    const double dtSave = dt;
    dt = interval/nSub;
    for (int s = 0; s < nSub; ++s) step();
    dt = dtSave;
    return nSub;
}


// * * * * * * * * * * * * * * * * Diagnostics * * * * * * * * * * * * * * //

double Simulation::elasticEnergy() const
{
    double e = 0.0;
    for (double x : pairEnergy_) e += x;
    for (double x : wallEnergy_) e += x;
    return e;
}


double Simulation::gravitationalEnergy() const
{
    double e = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.fixed[i])
        {
            e -= particles.mass[i]*gravity.dot(particles.x[i]);
        }
    }
    return e;
}


Vec2 Simulation::sumContactForces() const
{
    // scattered to the particles in pair order (i gets +F, j gets -F),
    // then summed over the particles
    const auto& pairs = nlist_.pairs();
    std::vector<Vec2> F(particles.size(), Vec2::Zero());
    for (std::size_t q = 0; q < pairResult_.size(); ++q)
    {
        F[pairs[q].i] += pairResult_[q].F;
        F[pairs[q].j] -= pairResult_[q].F;
    }
    Vec2 s = Vec2::Zero();
    for (const Vec2& Fk : F) s += Fk;
    return s;
}


double Simulation::sumAbsContactForces() const
{
    double s = 0.0;
    for (const PairResult& r : pairResult_) s += r.F.norm();
    return s;
}


Vec2 Simulation::wallForce(std::size_t w) const
{
    Vec2 s = Vec2::Zero();
    const std::size_t nw = walls.size();
    for (std::size_t k = 0; k < particles.size(); ++k)
    {
        s += wallForce_[k*nw + w];
    }
    return s;
}


int Simulation::contactCount() const
{
    int c = 0;
    for (const PairResult& r : pairResult_)
    {
        c += r.F.squaredNorm() > 0.0 ? 1 : 0;
    }
    return c;
}


double Simulation::maxRelativeOverlap() const
{
    double m = 0.0;
    const ParticleSet& p = particles;
    for (const PairEntry& e : nlist_.pairs())
    {
        const Vec2 d = domain.minimumImage(p.x[e.j] - p.x[e.i]);
        const double delta = p.radius[e.i] + p.radius[e.j] - d.norm();
        m = std::max(m, delta/std::min(p.radius[e.i], p.radius[e.j]));
    }
    for (double x : wallOverlap_) m = std::max(m, x);
    return m;
}

} // namespace dem
