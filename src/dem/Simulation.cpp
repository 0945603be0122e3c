#include "Simulation.hpp"

#include "core/Parallel.hpp"
#include "integrator/VelocityVerlet.hpp"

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


void Simulation::forces(bool kick)
{
    if (forceHook) forceHook(*this);

    ParticleSet& p = particles;
    if (nlist_.constantsVersion() != p.version)
    {
        nlist_.updatePairConstants(p);
    }
    auto& pairs = nlist_.pairs();
    const int np = static_cast<int>(pairs.size());
    pairResult_.resize(np);
    pairEnergy_.resize(np);
    const double depth = p.depth;
    const double h = dt;

    // raw pointers: the loop body then needs no reloads through this
    PairEntry* const pe = pairs.data();
    const Vec2* const px = p.x.data();
    const Vec2* const pv = p.v.data();
    const double* const pw = p.omega.data();
    const double* const pr = p.radius.data();
    const int* const pmat = p.material.data();
    PairResult* const res = pairResult_.data();
    double* const outE = pairEnergy_.data();
    const int* const lawOf = lawTable_.data();
    const ContactLaw* const laws = materials.laws().data();
    const int nMat = nMat_;
    const bool oneLaw = materials.laws().size() == 1;
    const bool perX = domain.periodicX;
    const bool perY = domain.periodicY;
    const double Lx = domain.length().x();
    const double Ly = domain.length().y();

    // the common case (one plain linear law) gets its own instantiation of
    // the loops, without the per-pair branches on the law's options
    const bool plainLinear = oneLaw && isPlainLinear(laws[0]);
    const LinearCoeffs lin =
        plainLinear ? linearCoeffs(laws[0]) : LinearCoeffs{};
    // One pair: geometry, kernel; returns false if not in contact
    auto pairKernel =
        [=](auto plain, int q, Vec2& F, double& Ti, double& Tj) -> bool
    {
        PairEntry& e = pe[q];
        const int i = e.i;
        const int j = e.j;
        // scalar components (no Eigen temporaries: avoids store-forwarding
        // stalls on the 16-byte reload)
        double dx = px[j].x() - px[i].x();
        double dy = px[j].y() - px[i].y();
        if (perX) dx = Domain::wrapComponent(dx, Lx);
        if (perY) dy = Domain::wrapComponent(dy, Ly);
        const double dist2 = dx*dx + dy*dy;
        const double rsum = pr[i] + pr[j];
        if (dist2 >= rsum*rsum || dist2 == 0.0)
        {
            e.history = ContactHistory{};
            outE[q] = 0.0;
            return false;
        }
        const double dist = std::sqrt(dist2);
        const double invDist = 1.0/dist;
        const double nx = dx*invDist, ny = dy*invDist;   // n, t = perp(n)
        const double delta = rsum - dist;
        const double li = pr[i] - 0.5*delta;
        const double lj = pr[j] - 0.5*delta;
        const double wl = pw[i]*li + pw[j]*lj;
        const double vx = pv[i].x() - pv[j].x() - wl*ny;
        const double vy = pv[i].y() - pv[j].y() + wl*nx;
        const ContactInput in
        {
            delta,
            vx*nx + vy*ny,
            -vx*ny + vy*nx,
            pw[i] - pw[j],
            e.meff,
            e.reff,
            depth,
            h,
            e.sqrtMeff,
            rsum
        };
        ContactOutput out;
        if constexpr (decltype(plain)::value)
        {
            out = contactForceLinear(lin, in, e.history);
        }
        else
        {
            const ContactLaw& law =
                oneLaw ? laws[0] : laws[lawOf[pmat[i]*nMat + pmat[j]]];
            out = contactForce(law, in, e.history);
        }
        F = Vec2(-out.normal*nx - out.tangential*ny,
                 -out.normal*ny + out.tangential*nx);
        Ti = li*out.tangential + out.rollingTorque;
        Tj = lj*out.tangential - out.rollingTorque;
        outE[q] = out.elasticEnergy;
        return true;
    };

    const int n = static_cast<int>(p.size());
    const int nw = static_cast<int>(walls.size());
    const double damp = viscousDamping;
    const Vec2 g = gravity;

    // Walls, background damping: the last contributions, in fixed order
    const Wall* const wl = walls.data();
    ContactHistory* const wHist = wallHistory_.data();
    Vec2* const wForce = wallForce_.data();
    double* const wEnergy = wallEnergy_.data();
    double* const wOverlap = wallOverlap_.data();
    const double* const pm = p.mass.data();
    const double* const pinert = p.inertia.data();
    const int nMatW = nMat_;
    auto finishParticle = [=](int k, Vec2& F, double& T)
    {
        for (int w = 0; w < nw; ++w)
        {
            const std::size_t s = static_cast<std::size_t>(k)*nw + w;
            const Wall& wall = wl[w];
            Vec2 nrm;
            const double dist = wall.distance(px[k], nrm);
            const double delta = pr[k] - dist;
            if (delta <= 0.0)
            {
                // the overlap is > 0 exactly while the record is in use
                if (wOverlap[s] != 0.0)
                {
                    wHist[s] = ContactHistory{};
                    wForce[s].setZero();
                    wEnergy[s] = 0.0;
                    wOverlap[s] = 0.0;
                }
                continue;
            }
            const Vec2 t = perp(nrm);
            const double l = pr[k] - delta;
            const Vec2 vrel = pv[k] + pw[k]*l*t - wall.velocity;
            const ContactInput in
            {
                delta,
                vrel.dot(nrm),
                vrel.dot(t),
                pw[k],
                pm[k],
                pr[k],
                depth,
                h,
                -1.0,
                pr[k]      // line contact of a disk on a flat
            };
            const ContactLaw& law =
                laws[lawOf[pmat[k]*nMatW + wall.material]];
            const ContactOutput out = contactForce(law, in, wHist[s]);
            const Vec2 Fw = -out.normal*nrm + out.tangential*t;
            F += Fw;
            T += l*out.tangential + out.rollingTorque;
            wForce[s] = -Fw;
            wEnergy[s] = out.elasticEnergy;
            wOverlap[s] = delta/pr[k];
        }
        if (damp > 0.0)
        {
            F -= damp*pm[k]*pv[k];
            T -= damp*pinert[k]*pw[k];
        }
    };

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

    Vec2* const f = p.f.data();
    double* const tq = p.torque.data();
    const Vec2* const pfe = p.fExt.data();
    const double* const pte = p.torqueExt.data();

    auto blockTask = [&](auto plain, int b)
    {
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
            if (pairKernel(plain, q, F, Ti, Tj))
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
    };
    auto crossingScatter = [&]
    {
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
    };

    // The three phases, written once.  Their worksharing directives are
    // orphaned: inside the parallel region below they share the work; with
    // one block (or without OpenMP) they run on the calling thread alone,
    // in the same order, without the team start-up a parallel region costs
    // even with a false if-clause (microseconds, see core/Parallel.hpp)
    auto phases = [&]
    {
#ifdef _OPENMP
        #pragma omp for schedule(static)
#endif
        for (int b = 0; b < nb; ++b)
        {
            if (plainLinear) blockTask(std::true_type{}, b);
            else blockTask(std::false_type{}, b);
        }
#ifdef _OPENMP
        #pragma omp single
#endif
        crossingScatter();
#ifdef _OPENMP
        #pragma omp for schedule(static)
#endif
        for (int k = 0; k < n; ++k)
        {
            finishParticle(k, f[k], tq[k]);
            if (kick) VelocityVerlet::kick(p, 0.5*h, k);
        }
    };
#ifdef _OPENMP
    if (nb > 1)
    {
        #pragma omp parallel
        phases();
        return;
    }
#endif
    phases();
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
