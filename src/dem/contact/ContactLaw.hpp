/*---------------------------------------------------------------------------*\
Class
    dem::ContactLaw

Description
    Parameters of one contact law (one per material pair), kept apart from
    the force evaluation, which is the pure function dem::contactForce().

    Models (keyword = ContactModel name):

    linearSpringDashpot
        F_n = k_n delta + c_n d(delta)/dt,  c_n = 2 zeta sqrt(m* k_n),
        zeta = -ln e / sqrt(pi^2 + ln^2 e)
        so the normal restitution equals e for any pair mass m* (the dashpot
        is set per contact from its effective mass, as in LIGGGHTS' hooke).
        Collision time t_c = pi sqrt(m* / k_n) / sqrt(1 - zeta^2).
        Tangential: F_t = -k_t xi - c_t v_t, |F_t| <= mu F_n, k_t = ratio k_n,
        c_t = 2 zeta sqrt(m* k_t).  Default ratio 1/3, the disk value: while
        a contact sticks, its tangential spring drives translation and
        rotation of both bodies, xi'' = -k_t xi (1/m1 + 1/m2 + r1^2/I1
        + r2^2/I2) = -3 k_t xi / m* for solid disks (I = m r^2/2), against
        delta'' = -k_n delta / m* normally, so k_t = k_n/3 gives equal normal
        and tangential periods (and no tangential oscillation faster than
        the normal one to limit the time step).  2/7 is the same argument
        for spheres (I = 2 m r^2/5; e.g. Schaefer, Dippel & Wolf 1996).

    hertzMindlin  (2D: elastic line contact of parallel cylinders)
        A disk of depth h is a cylinder of length h; two disks (or a disk
        and a flat wall) touch along a line, so the 2D counterpart of Hertz
        is the plane-strain line contact (Johnson 1985, ch. 4, contact of
        cylinders, pp. 99-104; write-ups of it differ only in the log
        constant, see below).
        With P = F_n/h the load per unit depth [N/m], E* the effective
        modulus (1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2) and R* the effective
        radius, the contact half-width is a = sqrt(4 P R* / (pi E*)) and the
        approach of the two centres is, per body, P (1-nu^2)/(pi E)
        (2 ln(4 R_i/a) - 1); with equal compliance weights (like materials)
        the overlap is
            delta = (P/(pi E*)) (ln(4 R_1/a) + ln(4 R_2/a) - 1)
                  = (P/(pi E*)) (ln(4 pi E* L / P) - 1),
        L = R_1 + R_2 for two disks, L = r for a disk on a flat wall (the
        wall itself taken as rigid in the log term; its modulus still
        enters E*).  In the dimensionless variables p = P/(pi E* L),
        s = delta/L this is s = p (ln(4/p) - 1): nearly linear, the
        stiffness dP/d delta = pi E* / (ln(4/p) - 2) rising slowly (log)
        with the load (local exponent d ln P/d ln delta = 1.12 - 1.25 for
        p = 1e-4 - 1e-2).  There is no closed inverse;
        lineContact::atOverlap() solves it by Newton's method to round-off.  Everything is per unit
        depth and multiplied by h: F_n = h P, so forces and masses are both
        proportional to h and the dynamics does not depend on h (tested).
        (Sources differ in the constant inside the log, 4 R_i/a or
        8 R_i/a, with the datum of the approach; with 4 the stiffness is
        18 % higher at delta/L = 1e-3.  The constant-stiffness shortcut
        F_n/h = (pi/4) E* delta (e.g. Popov 2010, sec. 5.3) drops the log
        and is 2.1x stiffer at delta/L = 1e-3, where
        dP/d delta = 0.37 E*.)  Valid for
        s < s(0.4) = 0.52; beyond, the law is continued linearly with the
        stiffness at that point (never reached in practice).
        Tangential: the line contact has no finite tangential compliance
        either (log again), so Mindlin's (1949) ratio of tangential to
        normal stiffness is kept: k_t = (4 G* / E*) k_n(delta),
        1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2, i.e.
        k_t/k_n = 2(1-nu)/(2-nu) (0.82 at nu = 0.3) for like materials
        (Mindlin 1949; Johnson 1985, ch. 7).
        Damping: the linear law's dashpot, c = 2 zeta sqrt(m* k_eff) with
        zeta from e as above, on k_eff = sqrt(k_tan k_sec), the geometric
        mean of the tangent stiffness k_n(delta) and the secant stiffness
        F_el/delta (both h pi E* times dimensionless factors), tangentially
        on (4 G* / E*) k_eff.  For the linear law k_eff = k_n (exact e); for
        a power law F ~ delta^n it is n^(1/2) of the secant value, which for
        Hertz (n = 3/2) gives 0.904 of the tangent-stiffness dashpot, within
        1 % of the sqrt(5/6) = 0.913 that makes Tsuji et al.'s (1992)
        Hertz dashpot (the one of LIGGGHTS) reproduce e.  For the line
        contact this reproduces e for e = 0.3 - 0.9 over a decade of impact
        speed (tests/dem/TestHertz.cpp; a dashpot on the tangent stiffness
        alone damps too much).
        Collision time: the elastic contact duration
            t_c = 2 int_0^delta_max d delta / sqrt(v^2 - 2 U(delta)/m_h*),
        m_h* = m* / h, U(delta) = pi E* L^2 u(p), u = p^2 (ln(4/p)/2 - 3/4)
        the energy per unit depth, evaluated by quadrature.  The time-step
        check (Simulation) uses this normal duration; with friction the
        sticking tangential oscillation of disks is faster by
        sqrt(3 k_t/k_n) = 1.57 at nu = 0.3 (see the linear law), so use
        dt <= t_c/30 for frictional hertzMindlin contacts.

    Rolling resistance (optional, rollingFriction mu_r > 0): elastic-plastic
    spring model of Ai et al. (2011, "type C" without dashpot):
        M_r = -k_r theta_r, |M_r| <= mu_r R* F_n, k_r = 2.25 k_n mu_r^2 R*^2
    (k_n = the normal contact stiffness dF_n/d delta).

Reference
    \verbatim
    Cundall P.A., Strack O.D.L. (1979) Geotechnique 29, 47-65.
    Johnson K.L. (1985) Contact Mechanics, Cambridge University Press.
    Mindlin R.D. (1949) J. Appl. Mech. 16, 259-268.
    Popov V.L. (2010) Contact Mechanics and Friction, Springer.
    Schaefer J., Dippel S., Wolf D.E. (1996) J. Phys. I France 6, 5-20.
    Tsuji Y., Tanaka T., Ishida T. (1992) Powder Technol. 71, 239-250.
    Ai J., Chen J.-F., Rotter J.M., Ooi J.Y. (2011) Powder Technol. 206,
    269-282.
    \endverbatim

SourceFiles
    ContactLaw.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace dem
{

enum class ContactModel
{
    linearSpringDashpot,
    hertzMindlin
};

//- "linearSpringDashpot" / "hertzMindlin"
std::string modelName(ContactModel m);
//- Inverse of modelName; InputError lists the valid names
ContactModel modelFromName(const std::string& name);


struct ContactLaw
{
    ContactModel model = ContactModel::linearSpringDashpot;

    //- linear: normal stiffness k_n [N/m] (of the disk of its depth)
    double kn = 0.0;
    //- linear: tangential stiffness k_t [N/m]
    double kt = 0.0;
    //- hertzMindlin: effective Young's modulus E* [Pa]
    double effYoung = 0.0;
    //- hertzMindlin: effective shear modulus G* [Pa]
    double effShear = 0.0;
    //- normal coefficient of restitution, in (0, 1]
    double restitution = 1.0;
    //- Coulomb sliding friction coefficient (0: no tangential force)
    double friction = 0.0;
    //- rolling friction coefficient mu_r (0: off)
    double rollingFriction = 0.0;
    //- tangential dashpot on/off
    bool tangentialDamping = true;
    //- clip attractive normal forces (F_n >= 0). Off by default: with it on
    //  the measured restitution exceeds e (the dashpot cannot pull at the
    //  end of the contact), as in LIGGGHTS' limitForce.
    bool noAttraction = false;
    //- cached damping ratio zeta (filled by MaterialTable::set; < 0: not
    //  cached, computed on the fly)
    double zetaCache = -1.0;
    //- cached sqrt(kn), sqrt(kt) of the linear law (filled with zetaCache)
    double sqrtKnCache = -1.0;
    double sqrtKtCache = -1.0;

    //- Linear law from stiffness and restitution (kt = ktOverKn kn)
    static ContactLaw linearFromStiffness
    (
        double kn, double e, double mu = 0.0, double ktOverKn = 1.0/3.0
    );
    //- Linear law from collision time and restitution for a reference
    //  effective mass m* (k_n = m* (pi^2 + ln^2 e)/t_c^2)
    static ContactLaw linearFromCollisionTime
    (
        double tc, double e, double meff, double mu = 0.0,
        double ktOverKn = 1.0/3.0
    );
    //- Hertz-Mindlin from Young's modulus and Poisson ratio of two
    //  materials: 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2,
    //  1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2
    static ContactLaw hertzMindlinFromMaterials
    (
        double E1, double nu1, double E2, double nu2, double e,
        double mu = 0.0
    );

    //- Throws InputError on out-of-range parameters (names the parameter)
    void validate() const;

    //- Damping ratio zeta (linear) from the restitution
    double dampingRatio() const;
    //- beta = ln e / sqrt(ln^2 e + pi^2) = -zeta (LIGGGHTS' name; kept
    //  for callers, the kernels use dampingRatio())
    double hertzBeta() const;

    //- Collision time [s] for effective mass m*, effective radius R*,
    //  disk depth h and (Hertz only) impact speed v and contact length L
    //  (r_1 + r_2 for two disks, r for a disk on a wall; <= 0: 4 R*, the
    //  value for two equal disks).  Hertz: elastic duration (quadrature).
    double collisionTime
    (
        double meff, double reff, double depth, double impactSpeed,
        double contactLength = -1.0
    ) const;

    //- One-line description of the values used
    std::string describe() const;
};


//- Contact history of one pair (state carried from step to step)
struct ContactHistory
{
    //- tangential spring elongation xi [m] along t = perp(n)
    double tangential = 0.0;
    //- rolling spring angle theta_r [rad]
    double rolling = 0.0;
};


//- Kinematics of one contact, gathered by the loops
struct ContactInput
{
    //- overlap delta > 0 [m]
    double overlap;
    //- overlap rate d(delta)/dt (> 0 approaching) [m/s]
    double normalVelocity;
    //- tangential slip velocity of the first body relative to the second
    //  along t = perp(n) at the contact point [m/s]
    double tangentialVelocity;
    //- relative angular velocity omega_i - omega_j (rolling) [rad/s]
    double relativeOmega;
    //- effective mass m* [kg]
    double meff;
    //- effective radius R* [m]
    double reff;
    //- disk depth h [m]
    double depth;
    //- time step [s] (history increment)
    double dt;
    //- sqrt(m*) if precomputed by the caller (< 0: computed here)
    double sqrtMeff = -1.0;
    //- hertzMindlin: length L of the line-contact law [m]: r_i + r_j for
    //  two disks, r for a disk on a wall (<= 0: 4 R*, exact for two equal
    //  disks)
    double contactLength = -1.0;
};


//- Force of one pair, acting on the first body
struct ContactOutput
{
    //- normal force magnitude along -n (repulsive > 0) [N]
    double normal;
    //- tangential force along t = perp(n) [N]
    double tangential;
    //- rolling resistance torque on the first body [N m]
    double rollingTorque;
    //- elastic energy stored in the contact [J]
    double elasticEnergy;
};


//- Contact laws selectable per material pair (symmetric table)
class MaterialTable
{
public:
    //- Set the law between materials a and b (and b and a)
    void set(int a, int b, const ContactLaw& law);
    //- Set the law of material a with itself
    void set(int a, const ContactLaw& law) { set(a, a, law); }
    //- Law index between materials a and b; InputError if undefined
    int index(int a, int b) const;
    const ContactLaw& law(int idx) const { return laws_[idx]; }
    const ContactLaw& law(int a, int b) const { return laws_[index(a, b)]; }
    bool has(int a, int b) const;
    int nMaterials() const { return n_; }
    const std::vector<ContactLaw>& laws() const { return laws_; }

private:
    int n_ = 0;
    std::vector<ContactLaw> laws_;
    std::vector<int> table_;   // n_*n_, -1 = undefined
};


// * * * * * * * * * * * * * 2D line contact  * * * * * * * * * * * * * * //

//- The dimensionless elastic line contact of the hertzMindlin law (see
//  above): s = delta/L, p = P/(pi E* L), s(p) = p (ln(4/p) - 1).
namespace lineContact
{

//- Load beyond which the law is continued linearly (s'(p) > 0 needs
//  p < 4/e^2 = 0.54)
constexpr double pCap = 0.4;

//- Overlap s(p) = p (ln(4/p) - 1)
inline double overlap(double p)
{
    return p > 0.0 ? p*(std::log(4.0/p) - 1.0) : 0.0;
}

//- Compliance ds/dp = ln(4/p) - 2
inline double compliance(double p)
{
    return std::log(4.0/p) - 2.0;
}

//- Stored energy u(p) = int p ds = p^2 (ln(4/p)/2 - 3/4)
//  (the energy per unit depth is pi E* L^2 u)
inline double energy(double p)
{
    return p > 0.0 ? p*p*(0.5*std::log(4.0/p) - 0.75) : 0.0;
}

struct State
{
    //- load p
    double p;
    //- stiffness dp/ds
    double stiffness;
    //- energy u
    double u;
};

//- Load, stiffness and energy at overlap s: Newton's method on
//  f(p) = s(p) - s, concave and increasing, started above the root at
//  p0 = s/(ln(4/s) - 1) >= p; after the first step the iterates rise
//  monotonically to the root (round-off in 4-6 steps).
inline State atOverlap(double s)
{
    if (!(s > 0.0))
    {
        return {0.0, 0.0, 0.0};
    }
    const double sCap = overlap(pCap);
    if (s >= sCap)
    {
        const double k = 1.0/compliance(pCap);
        const double ds = s - sCap;
        return {pCap + k*ds, k, energy(pCap) + pCap*ds + 0.5*k*ds*ds};
    }
    double p = s/(std::log(4.0/s) - 1.0);
    for (int it = 0; it < 60; ++it)
    {
        const double lg = std::log(4.0/p);
        const double step = (p*(lg - 1.0) - s)/(lg - 2.0);
        const double next = std::max(p - step, 0.5*p);
        const bool done = std::abs(next - p) <= 1e-15*p;
        p = next;
        if (done) break;
    }
    return {p, 1.0/compliance(p), energy(p)};
}

} // namespace lineContact


// * * * * * * * * * * * * * * * Force kernel  * * * * * * * * * * * * * * //

//- Normal force, energy and stiffnesses of the hertzMindlin line contact
//  (out of line: keeps the linear kernel small enough to inline)
struct LineContactForce
{
    double normal;
    double elasticEnergy;
    double kNormal;
    double kTan;
    double cTan;
};
LineContactForce lineContactForce
(
    const ContactLaw& law, const ContactInput& in, double zeta
);


//- The force law of one pair: a pure function of the contact kinematics
//  and the history (updated in place).  Inline: called once per contact.

inline ContactOutput contactForce
(
    const ContactLaw& law,
    const ContactInput& in,
    ContactHistory& h
)
{
    ContactOutput out{0.0, 0.0, 0.0, 0.0};
    const double delta = in.overlap;

    double kNormal;     // dF_n/d delta (for rolling stiffness)
    double kTan;        // tangential stiffness
    double cTan;        // tangential damping coefficient
    const double zeta =
        law.zetaCache >= 0.0 ? law.zetaCache : law.dampingRatio();
    if (law.model == ContactModel::linearSpringDashpot)
    {
        const double sm = in.sqrtMeff >= 0.0 ? in.sqrtMeff : std::sqrt(in.meff);
        const double sKn =
            law.sqrtKnCache >= 0.0 ? law.sqrtKnCache : std::sqrt(law.kn);
        const double sKt =
            law.sqrtKtCache >= 0.0 ? law.sqrtKtCache : std::sqrt(law.kt);
        const double cn = 2.0*zeta*sKn*sm;
        out.normal = law.kn*delta + cn*in.normalVelocity;
        out.elasticEnergy = 0.5*law.kn*delta*delta;
        kNormal = law.kn;
        kTan = law.kt;
        cTan = law.tangentialDamping ? 2.0*zeta*sKt*sm : 0.0;
    }
    else
    {
        const LineContactForce lc = lineContactForce(law, in, zeta);
        out.normal = lc.normal;
        out.elasticEnergy = lc.elasticEnergy;
        kNormal = lc.kNormal;
        kTan = lc.kTan;
        cTan = lc.cTan;
    }
    if (law.noAttraction && out.normal < 0.0)
    {
        out.normal = 0.0;
    }
    const double fnPos = std::max(out.normal, 0.0);

    if (law.friction > 0.0 && kTan > 0.0)
    {
        h.tangential += in.tangentialVelocity*in.dt;
        double ft = -kTan*h.tangential - cTan*in.tangentialVelocity;
        const double fmax = law.friction*fnPos;
        if (std::abs(ft) > fmax)
        {
            // Coulomb sliding: cap the force, reset the spring to match it
            ft = std::copysign(fmax, ft);
            h.tangential = -(ft + cTan*in.tangentialVelocity)/kTan;
        }
        out.tangential = ft;
        out.elasticEnergy += 0.5*kTan*h.tangential*h.tangential;
    }

    if (law.rollingFriction > 0.0)
    {
        const double kr =
            2.25*kNormal*law.rollingFriction*law.rollingFriction
           *in.reff*in.reff;
        h.rolling += in.relativeOmega*in.dt;
        double m = -kr*h.rolling;
        const double mmax = law.rollingFriction*in.reff*fnPos;
        if (std::abs(m) > mmax)
        {
            m = std::copysign(mmax, m);
            h.rolling = -m/kr;
        }
        out.rollingTorque = m;
        out.elasticEnergy += 0.5*kr*h.rolling*h.rolling;
    }
    return out;
}


//- Constants of a linear law without rolling resistance or clipping, the
//  common case, for the specialised kernel contactForceLinear()
struct LinearCoeffs
{
    double kn;
    double kt;
    //- 2 zeta sqrt(k_n), 2 zeta sqrt(k_t) (0 without tangential damping)
    double cn;
    double ct;
    double mu;
};

//- True if contactForceLinear() applies to the law
inline bool isPlainLinear(const ContactLaw& law)
{
    return law.model == ContactModel::linearSpringDashpot
        && law.rollingFriction == 0.0 && !law.noAttraction;
}

inline LinearCoeffs linearCoeffs(const ContactLaw& law)
{
    const double zeta = law.dampingRatio();
    return
    {
        law.kn, law.kt, 2.0*zeta*std::sqrt(law.kn),
        law.tangentialDamping ? 2.0*zeta*std::sqrt(law.kt) : 0.0,
        law.kt > 0.0 ? law.friction : 0.0
    };
}

//- contactForce() of a plain linear law (isPlainLinear) with the branches
//  on the law's options taken once per loop instead of once per pair: the
//  same operations in the same order, so bitwise the same result
//  (tests/dem/TestContactLaws.cpp).  in.sqrtMeff must be set.
inline ContactOutput contactForceLinear
(
    const LinearCoeffs& c,
    const ContactInput& in,
    ContactHistory& h
)
{
    ContactOutput out;
    const double delta = in.overlap;
    const double sm = in.sqrtMeff;
    out.normal = c.kn*delta + c.cn*sm*in.normalVelocity;
    out.elasticEnergy = 0.5*c.kn*delta*delta;
    out.tangential = 0.0;
    out.rollingTorque = 0.0;
    if (c.mu > 0.0)
    {
        const double cTan = c.ct*sm;
        h.tangential += in.tangentialVelocity*in.dt;
        double ft = -c.kt*h.tangential - cTan*in.tangentialVelocity;
        const double fmax = c.mu*std::max(out.normal, 0.0);
        if (std::abs(ft) > fmax)
        {
            ft = std::copysign(fmax, ft);
            h.tangential = -(ft + cTan*in.tangentialVelocity)/c.kt;
        }
        out.tangential = ft;
        out.elasticEnergy += 0.5*c.kt*h.tangential*h.tangential;
    }
    return out;
}


} // namespace dem
