/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "fvc.H"
#include "interpolation.H"
#include "emptyPolyPatch.H"
#include "wallPolyPatch.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OSspecific.H"

#include "csvReader.hpp"
#include "core/Parallel.hpp"
#include "packing/Packing.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<cfdDem::Formulation> Foam::demCoupling::formulationNames
({
    { cfdDem::Formulation::modelA, "modelA" },
    { cfdDem::Formulation::modelB, "modelB" },
});


namespace
{

Foam::word checkedScheme
(
    const Foam::dictionary& dict,
    const Foam::word& key
)
{
    using namespace Foam;
    const word name(dict.getOrDefault<word>(key, "cell"));
    // Same table for scalar and vector interpolation
    if (!interpolation<scalar>::dictionaryConstructorTablePtr_->found(name))
    {
        FatalIOErrorInLookup
        (
            dict,
            "interpolation (entry " + key + ")",
            name,
            *interpolation<scalar>::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return name;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::readParticles(const dictionary& pDict)
{
    const Time& runTime = mesh_.time();
    const fileName caseDir = runTime.rootPath()/runTime.globalCaseName();
    const scalar rhoS = pDict.get<scalar>("density");
    if (!(rhoS > 0))
    {
        FatalIOErrorInFunction(pDict)
            << "entry density " << rhoS << " must be > 0" << exit(FatalIOError);
    }

    // A restart (start time after 0) reads the particles written at the
    // start time (positions and velocities; contact history starts afresh)
    fileName file = caseDir/runTime.timeName()/"particles.csv";
    const bool restart = runTime.value() > 0 && isFile(file);
    if (restart)
    {
        Info<< "Restart: particles from " << file << endl;
    }

    if (!restart && pDict.found("generator"))
    {
        const dictionary& gDict = pDict.subDict("generator");
        dem::PackingRequest req;
        const word method(gDict.getOrDefault<word>("method", "compaction"));
        if (method == "compaction")
        {
            req.method = dem::PackingRequest::Method::compaction;
        }
        else if (method == "deposition")
        {
            req.method = dem::PackingRequest::Method::deposition;
        }
        else
        {
            FatalIOErrorInFunction(gDict)
                << "entry method: unknown packing method " << method
                << "; valid: (compaction deposition)" << exit(FatalIOError);
        }
        req.box = sim_.domain;
        req.count = gDict.getOrDefault<label>("count", 0);
        req.diameter = gDict.getOrDefault<scalar>("diameter", 0);
        req.diameterSpread = gDict.getOrDefault<scalar>("diameterSpread", 0);
        req.targetPorosity = gDict.getOrDefault<scalar>("porosity", -1);
        req.hydroFactor = dFactor_;
        req.seed = gDict.getOrDefault<label>("seed", 1);
        dem::Packing pk;
        try
        {
            pk = dem::makePacking(req);
        }
        catch (const std::exception& e)
        {
            FatalIOErrorInFunction(gDict)
                << "particle generator: " << e.what() << exit(FatalIOError);
        }
        for (std::size_t i = 0; i < pk.x.size(); ++i)
        {
            sim_.particles.add(pk.x[i], pk.d[i], rhoS);
        }
        Info<< "Generated " << pk.x.size() << " particles (" << method
            << ", porosity " << pk.hydroPorosity << ")" << endl;
        return;
    }

    if (!restart)
    {
        file = pDict.get<fileName>("file");
        file.expand();
        if (!file.isAbsolute())
        {
            file = caseDir/"constant"/file;
        }
    }
    std::ifstream is(file);
    if (!is)
    {
        FatalIOErrorInFunction(pDict)
            << "entry file: cannot read particle file " << file
            << exit(FatalIOError);
    }
    std::stringstream ss;
    ss << is.rdbuf();
    try
    {
        const io::CsvTable t = io::parseCsv(ss.str());
        const auto cx = t.column("x");
        const auto cy = t.column("y");
        const auto cd = t.column("d");
        if (!cx || !cy || !cd)
        {
            FatalIOErrorInFunction(pDict)
                << "entry file: " << file << " needs the columns x, y, d"
                << " (optional vx, vy, omega)" << exit(FatalIOError);
        }
        const auto cvx = t.column("vx");
        const auto cvy = t.column("vy");
        const auto com = t.column("omega");
        for (std::size_t k = 0; k < t.rows.size(); ++k)
        {
            const dem::Vec2 x(cellNumber(t, k, *cx), cellNumber(t, k, *cy));
            const double d = cellNumber(t, k, *cd);
            dem::Vec2 v(0, 0);
            if (cvx) v.x() = cellNumber(t, k, *cvx);
            if (cvy) v.y() = cellNumber(t, k, *cvy);
            const double om = com ? cellNumber(t, k, *com) : 0.0;
            if (!(d > 0))
            {
                throw io::CsvError
                (
                    t.rowLines[k], "d must be > 0, got " + std::to_string(d)
                );
            }
            sim_.particles.add(x, d, rhoS, 0, v, om);
        }
    }
    catch (const io::CsvError& e)
    {
        FatalIOErrorInFunction(pDict)
            << "entry file: " << file << ": line " << label(e.line()) << ": "
            << e.what() << exit(FatalIOError);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(pDict)
            << "entry file: " << file << ": " << e.what()
            << exit(FatalIOError);
    }
    Info<< "Read " << sim_.particles.size() << " particles from " << file
        << endl;
}


void Foam::demCoupling::setupDEM
(
    const dictionary& demDict,
    const dictionary& pDict
)
{
    sim_.particles.depth = mesh2D_.depth();
    sim_.domain.lo = dem::Vec2(mesh2D_.lo().x, mesh2D_.lo().y);
    sim_.domain.hi = dem::Vec2(mesh2D_.hi().x, mesh2D_.hi().y);
    sim_.domain.periodicX = mesh2D_.periodic(0);
    sim_.domain.periodicY = mesh2D_.periodic(1);
    for (const mesh2D::segment& s : mesh2D_.walls())
    {
        sim_.walls.push_back
        (
            dem::Wall::segment(dem::Vec2(s.a.x, s.a.y), dem::Vec2(s.b.x, s.b.y))
        );
    }
    sim_.gravity = dem::Vec2(g_.x(), g_.y());
    sim_.warn = [](const std::string& msg)
    {
        WarningInFunction << "DEM: " << msg.c_str() << endl;
    };

    readParticles(pDict);
    if (sim_.particles.size() == 0)
    {
        FatalIOErrorInFunction(pDict)
            << "no particles" << exit(FatalIOError);
    }

    allFixed_ = pDict.getOrDefault<bool>("fixed", false);
    if (allFixed_)
    {
        for (std::size_t i = 0; i < sim_.particles.size(); ++i)
        {
            sim_.particles.setFixed(i, true);
        }
    }

    // Contact law (one material)
    const dictionary& cDict = demDict.subDict("contact");
    const word model(cDict.get<word>("model"));
    const scalar e = cDict.get<scalar>("restitution");
    const scalar mu = cDict.getOrDefault<scalar>("friction", 0);
    dem::ContactLaw law;
    try
    {
        if (model == "linearSpringDashpot")
        {
            if (cDict.found("stiffness"))
            {
                law = dem::ContactLaw::linearFromStiffness
                (
                    cDict.get<scalar>("stiffness"), e, mu
                );
            }
            else
            {
                const double mMin = sim_.particles.minMass() < 1e300
                    ? sim_.particles.minMass() : sim_.particles.mass[0];
                law = dem::ContactLaw::linearFromCollisionTime
                (
                    cDict.get<scalar>("collisionTime"), e, 0.5*mMin, mu
                );
            }
        }
        else if (model == "hertzMindlin")
        {
            const scalar E = cDict.get<scalar>("youngModulus");
            const scalar nu = cDict.get<scalar>("poissonRatio");
            law = dem::ContactLaw::hertzMindlinFromMaterials(E, nu, E, nu, e, mu);
        }
        else
        {
            FatalIOErrorInFunction(cDict)
                << "entry model: unknown contact model " << model
                << "; valid: (linearSpringDashpot hertzMindlin)"
                << exit(FatalIOError);
        }
        law.rollingFriction = cDict.getOrDefault<scalar>("rollingFriction", 0);
        sim_.materials.set(0, law);
    }
    catch (const dem::InputError& err)
    {
        FatalIOErrorInFunction(cDict)
            << "contact law: " << err.what() << exit(FatalIOError);
    }

    // The DEM step must divide the fluid step: the sub-cycle then ends
    // exactly at the fluid time
    const Time& runTime = mesh_.time();
    if (runTime.controlDict().getOrDefault<bool>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "entry adjustTimeStep: cfdDemFoam2D needs a fixed fluid time"
            << " step (adjustTimeStep no)" << exit(FatalIOError);
    }
    const scalar dtF = runTime.deltaTValue();
    const scalar dtD = demDict.get<scalar>("deltaT");
    const scalar ratio = dtF/dtD;
    nSub_ = label(std::round(ratio));
    if (!(dtD > 0) || nSub_ < 1 || mag(ratio - nSub_) > 1e-9*ratio)
    {
        FatalIOErrorInFunction(demDict)
            << "entry deltaT " << dtD << " does not divide the fluid time step"
            << " (system/controlDict deltaT " << dtF << ", ratio " << ratio
            << "): the DEM step must be the fluid step divided by a whole"
            << " number" << exit(FatalIOError);
    }
    sim_.dt = dtF/nSub_;

    try
    {
        sim_.setup();
    }
    catch (const dem::InputError& err)
    {
        FatalIOErrorInFunction(demDict)
            << "entry deltaT " << dtD << ": " << err.what()
            << exit(FatalIOError);
    }
    Info<< "DEM: " << sim_.particles.size() << " disks of depth "
        << sim_.particles.depth << " m, " << sim_.walls.size() << " walls, "
        << nSub_ << " sub-steps of " << sim_.dt << " s per fluid step"
        << ", collision time " << sim_.minCollisionTime() << " s"
        << (allFixed_ ? ", all fixed" : "") << endl;
}


void Foam::demCoupling::locateParticles(const bool startup)
{
    const label n = label(sim_.particles.size());
    xFluid_.resize(n);
    rFluid_.resize(n);
    centreCell_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        xFluid_[i] = {sim_.particles.x[i].x(), sim_.particles.x[i].y()};
        rFluid_[i] = dFactor_*sim_.particles.radius[i];
        centreCell_[i] = mesh2D_.findCell(xFluid_[i]);
    }

    labelList owner(n, Pstream::nProcs());
    forAll(owner, i)
    {
        if (centreCell_[i] >= 0) owner[i] = Pstream::myProcNo();
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
    }
    forAll(owner, i)
    {
        if (owner[i] == Pstream::nProcs())
        {
            if (startup)
            {
                FatalIOErrorInFunction(dict_.subDict("particles"))
                    << "particle " << i << " at (" << xFluid_[i].x << ' '
                    << xFluid_[i].y << ") (from entry file or generator) is"
                    << " outside the mesh" << exit(FatalIOError);
            }
            FatalErrorInFunction
                << "particle " << i << " at (" << xFluid_[i].x << ' '
                << xFluid_[i].y << ") left the mesh at time "
                << mesh_.time().timeName() << " (open boundary without a"
                << " wall?)" << exit(FatalError);
        }
        if (owner[i] != Pstream::myProcNo())
        {
            centreCell_[i] = -1;
        }
    }
}


void Foam::demCoupling::openCsv()
{
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if
        (
            !pp.coupled() && !isA<emptyPolyPatch>(pp) && !isA<wallPolyPatch>(pp)
         && !polyPatch::constraintType(pp.type())
        )
        {
            fluxPatches_.append(pp.name());
        }
    }
    if (!Pstream::master()) return;
    const Time& runTime = mesh_.time();
    const fileName dir =
        runTime.rootPath()/runTime.globalCaseName()/"postProcessing"
       /"cfdDemFoam2D"/runTime.timeName();
    mkDir(dir);
    csv_.reset(new OFstream(dir/"coupling.csv"));
    csv_().precision(12);
    csv_()
        << "time,drag_x,drag_y,gradP_x,gradP_y,buoyancy_x,buoyancy_y,"
        << "hydro_x,hydro_y,fluidReaction_x,fluidReaction_y,"
        << "meanUp_x,meanUp_y,meanSlip_x,meanSlip_y";
    for (const word& p : fluxPatches_)
    {
        csv_() << ",flux_" << p.c_str();
    }
    csv_() << ",demSteps" << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCoupling::demCoupling
(
    const fvMesh& mesh,
    const dimensionedScalar& rho,
    const dimensionedScalar& nu,
    const vector& g
)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh2D_(mesh),
    formulation_(formulationNames.get("formulation", dict_)),
    alphaMin_(dict_.get<scalar>("alphaMin")),
    dFactor_(dict_.getOrDefault<scalar>("hydrodynamicDiameterFactor", 1)),
    drag_(),
    voidFraction_(),
    exchange_(),
    rhoF_(rho.value()),
    nuF_(nu.value()),
    g_(g),
    nSub_(1),
    allFixed_(false),
    writeParticles_(dict_.getOrDefault<bool>("writeParticles", true)),
    steadyTol_(dict_.getOrDefault<scalar>("steadyTolerance", 0)),
    alpha_
    (
        IOobject
        (
            "voidfraction", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        "zeroGradient"
    ),
    Kc_field_
    (
        IOobject("Kc", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    fKin_
    (
        IOobject("fKin", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    Ustar_
    (
        IOobject("Ustar", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    ),
    Ksl_
    (
        IOobject
        (
            "Ksl", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimDensity/dimTime, Zero)
    ),
    fParticle_
    (
        IOobject
        (
            "fParticle", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero)
    ),
    sumDrag_(Zero),
    sumGradP_(Zero),
    sumBuoy_(Zero),
    sumReaction_(Zero),
    lastForce_(-1),
    lastFlux_(-1),
    warnedLostArea_(false),
    warnedRelaxation_(false),
    change_(GREAT)
{
    if (!(alphaMin_ > 0 && alphaMin_ < 1))
    {
        FatalIOErrorInFunction(dict_)
            << "entry alphaMin " << alphaMin_ << ": the lower porosity bound"
            << " must lie in (0, 1)" << exit(FatalIOError);
    }
    if (!(dFactor_ > 0 && dFactor_ <= 1))
    {
        FatalIOErrorInFunction(dict_)
            << "entry hydrodynamicDiameterFactor " << dFactor_
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
    if (!(steadyTol_ >= 0))
    {
        FatalIOErrorInFunction(dict_)
            << "entry steadyTolerance " << steadyTol_ << " must be >= 0"
            << exit(FatalIOError);
    }

    drag_ = dragModel::New(dict_.subDict("drag"));
    voidFraction_ = voidFraction::New(dict_.subDict("voidFraction"), mesh2D_);
    exchange_ = momentumExchange::New(dict_.subDict("momentumExchange"));

    const dictionary& iDict = dict_.subOrEmptyDict("interpolation");
    interpU_ = checkedScheme(iDict, "U");
    interpAlpha_ = checkedScheme(iDict, "voidfraction");
    interpGradp_ = checkedScheme(iDict, "gradp");

    Info<< "Coupling: " << formulationNames[formulation_] << ", alphaMin "
        << alphaMin_ << ", hydrodynamic diameter factor " << dFactor_
        << ", interpolation U " << interpU_ << " voidfraction "
        << interpAlpha_ << " gradp " << interpGradp_ << endl;

    setupDEM(dict_.subDict("dem"), dict_.subDict("particles"));
    locateParticles(true);
    updateVoidFraction();
    alpha_.oldTime();
    openCsv();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::demCoupling::pressureCoeff() const
{
    if (formulation_ == cfdDem::Formulation::modelA)
    {
        return tmp<volScalarField>::New("pressureCoeff", alpha_);
    }
    return tmp<volScalarField>::New
    (
        IOobject("pressureCoeff", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("one", dimless, 1.0),
        "zeroGradient"
    );
}


void Foam::demCoupling::updateVoidFraction()
{
    locateParticles(false);
    voidFraction_->weights(xFluid_, rFluid_, centreCell_, w_);

    scalarField solid(mesh_.nCells(), 0);
    double wSum = 0;
    const label n = label(xFluid_.size());
    for (label i = 0; i < n; ++i)
    {
        const double Ai = geometry::pi*rFluid_[i]*rFluid_[i];
        for (label k = w_.start[i]; k < w_.start[i + 1]; ++k)
        {
            solid[w_.cell[k]] += w_.weight[k]*Ai;
            wSum += w_.weight[k];
        }
    }
    scalarField& a = alpha_.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = cfdDem::boundedVoidFraction
        (
            solid[c], mesh2D_.cellArea(c), alphaMin_
        );
    }
    alpha_.correctBoundaryConditions();

    reduce(wSum, sumOp<double>());
    if (!warnedLostArea_ && wSum < n*(1 - 1e-9))
    {
        warnedLostArea_ = true;
        WarningInFunction
            << "particles cover " << (n - wSum)
            << " disk areas outside the mesh (disks cut by a non-periodic"
            << " boundary, e.g. overlapping a wall in a contact): their void"
            << " fraction share is lost (reported once)" << endl;
    }
}


void Foam::demCoupling::computeForces
(
    const volVectorField& U,
    const volScalarField& p
)
{
    const volVectorField gradp(fvc::grad(p));
    autoPtr<interpolation<vector>> iU =
        interpolation<vector>::New(interpU_, U);
    autoPtr<interpolation<scalar>> iA =
        interpolation<scalar>::New(interpAlpha_, alpha_);
    autoPtr<interpolation<vector>> iG =
        interpolation<vector>::New(interpGradp_, gradp);

    const label n = label(xFluid_.size());
    const double h = mesh2D_.depth();
    const double muF = rhoF_*nuF_;
    const cfdDem::Vec gv{g_.x(), g_.y()};

    // Packed per particle: drag (2), gradP (2), buoyancy (2), Kc, u_f (2)
    constexpr label nv = 9;
    scalarList packed(nv*n, 0.0);
    for (label i = 0; i < n; ++i)
    {
        const label c = centreCell_[i];
        if (c < 0) continue;
        const point pt = mesh2D_.point3D(xFluid_[i]);
        const vector uf = iU->interpolate(pt, c);
        const scalar a = min(max(iA->interpolate(pt, c), alphaMin_), 1.0);
        const vector gp = iG->interpolate(pt, c);
        const dem::Vec2& vp = sim_.particles.v[i];
        const cfdDem::Vec ufv{uf.x(), uf.y()};
        const cfdDem::Vec upv{vp.x(), vp.y()};
        const double dh = 2*rFluid_[i];
        const double slip = std::hypot(ufv[0] - upv[0], ufv[1] - upv[1]);
        const double K = h*drag_->K(a, slip, dh, rhoF_, muF);
        const double Kc = cfdDem::exchangeCoefficient(formulation_, K, a);
        const double Vp = cfdDem::diskVolume(dh, h);
        const cfdDem::Vec Fd = cfdDem::dragForce(Kc, ufv, upv);
        const cfdDem::Vec Fg = cfdDem::pressureGradientForce
        (
            formulation_, rhoF_, Vp, {gp.x(), gp.y()}
        );
        const cfdDem::Vec Fb = cfdDem::buoyancyForce(rhoF_, Vp, gv);
        scalar* q = packed.data() + nv*i;
        q[0] = Fd[0]; q[1] = Fd[1];
        q[2] = Fg[0]; q[3] = Fg[1];
        q[4] = Fb[0]; q[5] = Fb[1];
        q[6] = Kc;
        q[7] = ufv[0]; q[8] = ufv[1];
    }
    if (Pstream::parRun())
    {
        // One non-zero contribution per particle: exact in any order
        Pstream::listCombineGather(packed, plusEqOp<scalar>());
        Pstream::listCombineScatter(packed);
    }

    Fdrag_.resize(n);
    FgradP_.resize(n);
    Fbuoy_.resize(n);
    Kc_.resize(n);
    Uf_.resize(n);
    double maxRate = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar* q = packed.cdata() + nv*i;
        Fdrag_[i] = dem::Vec2(q[0], q[1]);
        FgradP_[i] = dem::Vec2(q[2], q[3]);
        Fbuoy_[i] = dem::Vec2(q[4], q[5]);
        Kc_[i] = q[6];
        Uf_[i] = dem::Vec2(q[7], q[8]);
        sim_.particles.fExt[i] = Fdrag_[i] + FgradP_[i] + Fbuoy_[i];
        maxRate = std::max(maxRate, Kc_[i]*sim_.particles.invMass[i]);
    }
    Ustar_ = U;

    // The drag is re-evaluated with the particle velocity at every DEM
    // sub-step (forceHook), which is stable for DEM steps below twice the
    // particle relaxation time m/K
    if (!warnedRelaxation_ && !allFixed_ && maxRate*sim_.dt > 1)
    {
        warnedRelaxation_ = true;
        WarningInFunction
            << "DEM step " << sim_.dt << " s exceeds the shortest particle"
            << " relaxation time m/K = " << 1/maxRate << " s: the drag"
            << " integration may be unstable (reduce dem.deltaT or raise"
            << " alphaMin)" << endl;
    }
}


void Foam::demCoupling::distributeForces()
{
    const label n = label(Fdrag_.size());
    sumDrag_ = sumGradP_ = sumBuoy_ = Zero;

    scalarField& KcF = Kc_field_.primitiveFieldRef();
    vectorField& fK = fKin_.primitiveFieldRef();
    vectorField& fP = fParticle_.primitiveFieldRef();
    KcF = 0;
    fK = Zero;
    fP = Zero;
    const scalarField& V = mesh_.V();

    for (label i = 0; i < n; ++i)
    {
        const dem::Vec2 Ftot = Fdrag_[i] + FgradP_[i] + Fbuoy_[i];
        sumDrag_ += vector(Fdrag_[i].x(), Fdrag_[i].y(), 0);
        sumGradP_ += vector(FgradP_[i].x(), FgradP_[i].y(), 0);
        sumBuoy_ += vector(Fbuoy_[i].x(), Fbuoy_[i].y(), 0);

        for (label k = w_.start[i]; k < w_.start[i + 1]; ++k)
        {
            const label c = w_.cell[k];
            const scalar wk = w_.weight[k];
            KcF[c] += wk*Kc_[i]/(rhoF_*V[c]);
            fK[c] += vector(wk*Fdrag_[i].x(), wk*Fdrag_[i].y(), 0)/(rhoF_*V[c]);
            fP[c] += vector(wk*Ftot.x(), wk*Ftot.y(), 0)/V[c];
        }
    }
    Kc_field_.correctBoundaryConditions();
    fKin_.correctBoundaryConditions();
    fParticle_.correctBoundaryConditions();
    Ksl_.primitiveFieldRef() = rhoF_*KcF;
    Ksl_.correctBoundaryConditions();

    sumReaction_ = Zero;
    forAll(fK, c)
    {
        sumReaction_ -= rhoF_*V[c]*fK[c];
    }
    reduce(sumReaction_, sumOp<vector>());
}


Foam::scalar Foam::demCoupling::forceScale() const
{
    scalar s = 0;
    for (std::size_t i = 0; i < Fdrag_.size(); ++i)
    {
        s = max(s, max(mag(Fdrag_[i].x()), mag(Fdrag_[i].y())));
    }
    return s;
}


void Foam::demCoupling::evolveDEM(const scalar deltaT)
{
    const label n = label(Fdrag_.size());
    if (allFixed_)
    {
        return;
    }
    // Drag from the particle velocity of each sub-step; the force the
    // fluid receives is the mean of the sub-step drags.  Each step()
    // evaluates the forces, and so calls the hook, exactly once: setupDEM
    // ran sim_.setup() and the particle count never changes afterwards.
    std::vector<dem::Vec2> dragSum(n, dem::Vec2::Zero());
    sim_.forceHook = [&](dem::Simulation& s)
    {
        // each i writes only its own slots
        dem::parallelFor(n, [&](int i)
        {
            const dem::Vec2& vp = s.particles.v[i];
            const cfdDem::Vec Fd = cfdDem::dragForce
            (
                Kc_[i], {Uf_[i].x(), Uf_[i].y()}, {vp.x(), vp.y()}
            );
            const dem::Vec2 Fdv(Fd[0], Fd[1]);
            s.particles.fExt[i] = Fdv + FgradP_[i] + Fbuoy_[i];
            dragSum[i] += Fdv;
        });
    };
    for (label k = 0; k < nSub_; ++k)
    {
        sim_.step();
    }
    sim_.forceHook = nullptr;
    for (label i = 0; i < n; ++i)
    {
        Fdrag_[i] = dragSum[i]/nSub_;
    }
}


Foam::scalar Foam::demCoupling::patchFlux
(
    const surfaceScalarField& alphaPhi,
    const word& patchName
) const
{
    const label patchi = mesh_.boundaryMesh().findPatchID(patchName);
    scalar q = 0;
    if (patchi >= 0)
    {
        q = sum(alphaPhi.boundaryField()[patchi]);
    }
    return returnReduce(q, sumOp<scalar>());
}


bool Foam::demCoupling::writeSeries(const surfaceScalarField& alphaPhi)
{
    scalarList q(fluxPatches_.size());
    forAll(fluxPatches_, k)
    {
        q[k] = patchFlux(alphaPhi, fluxPatches_[k]);
    }
    const vector hydro = sumDrag_ + sumGradP_;
    if (csv_.valid())
    {
        OFstream& os = csv_();
        os  << mesh_.time().timeName() << ','
            << sumDrag_.x() << ',' << sumDrag_.y() << ','
            << sumGradP_.x() << ',' << sumGradP_.y() << ','
            << sumBuoy_.x() << ',' << sumBuoy_.y() << ','
            << hydro.x() << ',' << hydro.y() << ','
            << sumReaction_.x() << ',' << sumReaction_.y();
        // Mean particle velocity and slip u_f - u_p (current velocities,
        // fluid velocity at the particles when the forces were computed)
        dem::Vec2 up(0, 0), slip(0, 0);
        const label n = label(sim_.particles.size());
        for (label i = 0; i < n; ++i)
        {
            up += sim_.particles.v[i];
            if (i < label(Uf_.size())) slip += Uf_[i] - sim_.particles.v[i];
        }
        up /= max(n, 1);
        slip /= max(n, 1);
        os  << ',' << up.x() << ',' << up.y() << ',' << slip.x() << ','
            << slip.y();
        for (const scalar v : q)
        {
            os << ',' << v;
        }
        os << ',' << sim_.steps() << nl;
        os.flush();
    }

    // Steady criterion on the hydrodynamic force and the first open
    // patch's flux
    bool steady = false;
    const scalar F = mag(hydro);
    const scalar Q = q.size() ? mag(q[0]) : 0;
    if (lastForce_ >= 0)
    {
        const scalar dF = mag(F - lastForce_)/max(F, VSMALL);
        const scalar dQ = q.size() ? mag(Q - lastFlux_)/max(Q, VSMALL) : 0;
        change_ = max(dF, dQ);
        steady = steadyTol_ > 0 && change_ < steadyTol_;
    }
    lastForce_ = F;
    lastFlux_ = Q;
    return steady;
}


void Foam::demCoupling::write(const bool force) const
{
    const Time& runTime = mesh_.time();
    if ((!runTime.writeTime() && !force) || !writeParticles_)
    {
        return;
    }
    const label n = label(xFluid_.size());

    // Lagrangian cloud of this rank's particles (ParaView: paraFoam, or
    // foamToVTK -> VTK/lagrangian)
    {
        IDLList<passiveParticle> list;
        DynamicList<label> ids;
        for (label i = 0; i < n; ++i)
        {
            if (centreCell_[i] >= 0)
            {
                list.append
                (
                    new passiveParticle
                    (
                        mesh_, mesh2D_.point3D(xFluid_[i]), centreCell_[i]
                    )
                );
                ids.append(i);
            }
        }
        passiveParticleCloud cloud(mesh_, "particles", list);
        cloud.write();
        IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), ids.size());
        IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), ids.size());
        IOField<vector> F(cloud.fieldIOobject("F", IOobject::NO_READ), ids.size());
        IOField<scalar> om(cloud.fieldIOobject("omega", IOobject::NO_READ), ids.size());
        IOField<label> id(cloud.fieldIOobject("origId", IOobject::NO_READ), ids.size());
        forAll(ids, k)
        {
            const label i = ids[k];
            d[k] = 2*sim_.particles.radius[i];
            U[k] = vector(sim_.particles.v[i].x(), sim_.particles.v[i].y(), 0);
            const dem::Vec2 Ft =
                i < label(Fdrag_.size())
              ? dem::Vec2(Fdrag_[i] + FgradP_[i] + Fbuoy_[i])
              : dem::Vec2(0, 0);
            F[k] = vector(Ft.x(), Ft.y(), 0);
            om[k] = sim_.particles.omega[i];
            id[k] = i;
        }
        d.write();
        U.write();
        F.write();
        om.write();
        id.write();
    }

    // All particles as CSV in the case's time folder (restart input)
    if (Pstream::master())
    {
        const fileName dir =
            runTime.rootPath()/runTime.globalCaseName()/runTime.timeName();
        mkDir(dir);
        const fileName tmpName = dir/"particles.csv.tmp";
        {
            std::ofstream os(tmpName);
            os.precision(17);
            os << "x,y,d,vx,vy,omega\n";
            for (label i = 0; i < n; ++i)
            {
                os << sim_.particles.x[i].x() << ',' << sim_.particles.x[i].y()
                   << ',' << 2*sim_.particles.radius[i] << ','
                   << sim_.particles.v[i].x() << ',' << sim_.particles.v[i].y()
                   << ',' << sim_.particles.omega[i] << '\n';
            }
        }
        Foam::mv(tmpName, dir/"particles.csv");
    }
}


// ************************************************************************* //
