/*---------------------------------------------------------------------------*\
Class
    dem::VelocityVerlet

Description
    Velocity-Verlet (kick-drift-kick) integration of translation and
    rotation, split into the halves before and after the force evaluation:
        beforeForces: v += dt/2 F/m, omega += dt/2 T/I, x += dt v,
                      theta += dt omega
        kick (after): v += dt/2 F/m, omega += dt/2 T/I, per particle
    Second order and symplectic for conservative forces.  Fixed particles
    (1/m = 0) do not move.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/Types.hpp"
#include "neighbour/Domain.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace dem
{

struct VelocityVerlet
{
    //- Returns the largest drift velocity |v| (for the neighbour-list
    //  displacement bound); max is exact, so thread-count independent.
    //  With a periodic domain given, positions are wrapped in the same pass.
    static double beforeForces
    (
        ParticleSet& p, double dt, const Domain* periodic = nullptr
    )
    {
        const int n = static_cast<int>(p.size());
        const double h = 0.5*dt;
        // raw pointers: no reloads of the vectors' data through p
        Vec2* const x = p.x.data();
        Vec2* const v = p.v.data();
        double* const th = p.theta.data();
        double* const w = p.omega.data();
        const Vec2* const f = p.f.data();
        const double* const tq = p.torque.data();
        const double* const im = p.invMass.data();
        const double* const ii = p.invInertia.data();
        const std::uint8_t* const fx = p.fixed.data();
        const bool perX = periodic && periodic->periodicX;
        const bool perY = periodic && periodic->periodicY;
        const double xlo = periodic ? periodic->lo.x() : 0.0;
        const double xhi = periodic ? periodic->hi.x() : 0.0;
        const double ylo = periodic ? periodic->lo.y() : 0.0;
        const double yhi = periodic ? periodic->hi.y() : 0.0;
        auto body = [=](int i, double& m2)
        {
            const double vx = v[i].x() + h*im[i]*f[i].x();
            const double vy = v[i].y() + h*im[i]*f[i].y();
            const double wi = w[i] + h*ii[i]*tq[i];
            v[i] = Vec2(vx, vy);
            w[i] = wi;
            if (!fx[i])
            {
                double xx = x[i].x() + dt*vx;
                double yy = x[i].y() + dt*vy;
                if (perX) xx = Domain::wrapInto(xx, xlo, xhi);
                if (perY) yy = Domain::wrapInto(yy, ylo, yhi);
                x[i] = Vec2(xx, yy);
                th[i] += dt*wi;
                m2 = std::max(m2, vx*vx + vy*vy);
            }
        };
#ifdef _OPENMP
        if (n > ompMinItems)
        {
            double vmax2 = 0.0;
            #pragma omp parallel for schedule(static) reduction(max: vmax2)
            for (int i = 0; i < n; ++i)
            {
                body(i, vmax2);
            }
            return std::sqrt(vmax2);
        }
#endif
        double vmax2 = 0.0;
        for (int i = 0; i < n; ++i)
        {
            body(i, vmax2);
        }
        return std::sqrt(vmax2);
    }

    //- The half kick of particle i with h = dt/2 (the half after the
    //  forces; Simulation::step fuses it into the force loop)
    static void kick(ParticleSet& p, double h, int i)
    {
        const double im = p.invMass[i];
        Vec2& v = p.v[i];
        v = Vec2(v.x() + h*im*p.f[i].x(), v.y() + h*im*p.f[i].y());
        p.omega[i] += h*p.invInertia[i]*p.torque[i];
    }
};

} // namespace dem
