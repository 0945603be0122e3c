/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: tests of the unresolved CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    GoogleTest checks of src/cfdDemCoupling and the solver's set-up:
    - the pure force formulas (couplingFormulas.hpp);
    - void fraction: the particle area spread over the cells equals the
      particles' total area to round-off, for centre and exact, with disks
      straddling cyclic patches and cells smaller than the disks;
    - reciprocity: the force the fluid receives is minus the drag on the
      particles to round-off;
    - bad input in constant/couplingProperties: each a FatalIOError naming
      the dictionary (its file) and the key, unknown names listing the
      valid ones.

    Run from the repository root (the test case is
    tests/cfdDemFoam2D/cases/periodicBox, copied to a temporary folder and
    edited per test).
\*---------------------------------------------------------------------------*/

#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "demCoupling.H"
#include "couplingFormulas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <string>

using namespace Foam;
namespace fs = std::filesystem;

namespace
{

const fs::path sourceCase = "tests/cfdDemFoam2D/cases/periodicBox";

std::string readText(const fs::path& p)
{
    std::ifstream is(p);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

void writeText(const fs::path& p, const std::string& s)
{
    std::ofstream os(p);
    os << s;
}

// A private copy of the test case, removed at the end of the test
class caseCopy
{
public:
    fs::path root;
    fs::path dir;

    caseCopy()
    {
        char tmpl[] = "/tmp/TestCfdDemFoam2D-XXXXXX";
        root = mkdtemp(tmpl);
        dir = root/"case";
        fs::copy(sourceCase, dir, fs::copy_options::recursive);
    }

    ~caseCopy()
    {
        std::error_code ec;
        fs::remove_all(root, ec);
    }

    //- Replace the first occurrence of 'from' by 'to' in a case file
    void edit(const std::string& file, const std::string& from,
              const std::string& to)
    {
        std::string s = readText(dir/file);
        const auto pos = s.find(from);
        ASSERT_NE(pos, std::string::npos) << from << " not in " << file;
        s.replace(pos, from.size(), to);
        writeText(dir/file, s);
    }
};

// Time, mesh and coupling of a case folder
struct caseObjects
{
    std::unique_ptr<Time> runTime;
    std::unique_ptr<fvMesh> mesh;
    std::unique_ptr<volVectorField> U;
    std::unique_ptr<volScalarField> p;
    std::unique_ptr<demCoupling> coupling;

    explicit caseObjects(const caseCopy& c)
    {
        runTime.reset(new Time
        (
            Time::controlDictName, fileName(c.root.string()),
            fileName("case"), word("system"), word("constant"), false, false
        ));
        mesh.reset(new fvMesh
        (
            IOobject(fvMesh::defaultRegion, runTime->timeName(), *runTime,
                     IOobject::MUST_READ)
        ));
        U.reset(new volVectorField
        (
            IOobject("U", runTime->timeName(), *mesh, IOobject::MUST_READ),
            *mesh
        ));
        p.reset(new volScalarField
        (
            IOobject("p", runTime->timeName(), *mesh, IOobject::MUST_READ),
            *mesh
        ));
        coupling.reset(new demCoupling
        (
            *mesh,
            dimensionedScalar("rho", dimDensity, 1000),
            dimensionedScalar("nu", dimViscosity, 1e-6),
            vector(0, -9.81, 0)
        ));
    }
};

// Runs f expecting a FatalIOError; returns "file|message"
std::string fatalIOMessage(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const Foam::IOerror& e)
    {
        return std::string(e.ioFileName()) + "|" + e.message();
    }
    catch (const Foam::error& e)
    {
        ADD_FAILURE() << "FatalError, not FatalIOError: " << e.message();
        return "";
    }
    ADD_FAILURE() << "no FatalIOError raised";
    return "";
}

bool contains(const std::string& s, const std::string& what)
{
    return s.find(what) != std::string::npos;
}

// Total area of the fluid-side disks in the case's particle file
double particleArea(const demCoupling& c)
{
    double A = 0;
    const auto& r = c.dem().particles.radius;
    for (const double ri : r)
    {
        A += geometry::pi*ri*ri;
    }
    return A;
}

// Solid area the void fraction field holds: sum_c (1 - eps_c) A_c
double solidArea(const demCoupling& c)
{
    const volScalarField& a = c.voidfraction();
    double A = 0;
    forAll(a, celli)
    {
        A += (1 - a[celli])*c.grid().cellArea(celli);
    }
    return A;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Formulas  * * * * * * * * * * * * * * * * //

TEST(couplingFormulas, modelsAAndBGiveTheSameTotalForceOnAUniformBed)
{
    // Uniform fixed bed: model A's drag balances eps grad p per unit
    // volume, F_d = -eps grad p V/N; model B's particle force F_d/eps must
    // equal model A's F_d - rho V_p grad p (Zhou et al. 2010)
    const double eps = 0.7, V = 2e-4, N = 50, rho = 1000;
    const double Vp = (1 - eps)*V/N;
    const cfdDem::Vec gradp{-3e-3, 1e-3};
    const cfdDem::Vec Fd{-eps*V*rho*gradp[0]/N, -eps*V*rho*gradp[1]/N};
    const cfdDem::Vec FgA = cfdDem::pressureGradientForce
    (
        cfdDem::Formulation::modelA, rho, Vp, gradp
    );
    const cfdDem::Vec FgB = cfdDem::pressureGradientForce
    (
        cfdDem::Formulation::modelB, rho, Vp, gradp
    );
    EXPECT_EQ(FgB[0], 0.0);
    for (int k = 0; k < 2; ++k)
    {
        EXPECT_NEAR(Fd[k]/eps, Fd[k] + FgA[k], 1e-15*std::abs(Fd[k]));
    }
    // Exchange coefficient: K (A), K/eps (B)
    EXPECT_EQ(cfdDem::exchangeCoefficient(cfdDem::Formulation::modelA, 2.0, 0.5), 2.0);
    EXPECT_EQ(cfdDem::exchangeCoefficient(cfdDem::Formulation::modelB, 2.0, 0.5), 4.0);
    EXPECT_EQ(cfdDem::pressureGradientCoefficient(cfdDem::Formulation::modelA, 0.6), 0.6);
    EXPECT_EQ(cfdDem::pressureGradientCoefficient(cfdDem::Formulation::modelB, 0.6), 1.0);
}

TEST(couplingFormulas, buoyancyIsArchimedesAndDragIsOdd)
{
    // Disk d = 2 mm, depth 0.01 m: V = pi 1e-6 0.01
    const double V = cfdDem::diskVolume(2e-3, 0.01);
    EXPECT_NEAR(V, 3.14159265358979e-8, 1e-20);
    const cfdDem::Vec Fb = cfdDem::buoyancyForce(1000, V, {0, -9.81});
    EXPECT_DOUBLE_EQ(Fb[1], 1000*9.81*V);
    EXPECT_EQ(Fb[0], 0.0);
    const cfdDem::Vec F1 = cfdDem::dragForce(3.0, {1, 2}, {0.5, -1});
    const cfdDem::Vec F2 = cfdDem::dragForce(3.0, {0.5, -1}, {1, 2});
    EXPECT_EQ(F1[0], -F2[0]);
    EXPECT_EQ(F1[1], 9.0);
    EXPECT_EQ(cfdDem::boundedVoidFraction(0.25, 1.0, 0.3), 0.75);
    EXPECT_EQ(cfdDem::boundedVoidFraction(0.9, 1.0, 0.3), 0.3);
}


// * * * * * * * * * * * * * * Void fraction  * * * * * * * * * * * * * * * //

// (plain TESTs calling a helper, not TEST_P: foamTests.cmake registers
// one ctest test per 'Suite.name')
void checkAreaSum(const std::string& method)
{
    caseCopy c;
    c.edit("constant/couplingProperties", "type exact;", "type " + method + ";");
    // No bound: the field must hold the whole solid area
    c.edit("constant/couplingProperties", "alphaMin        0.3;", "alphaMin        1e-12;");
    if (method == "centre")
    {
        // The centre method needs cells larger than the disks: disks of
        // 0.4 mm (cells here are 1.2 mm and up), one centred 0.1 mm from
        // the cyclic patch
        writeText
        (
            c.dir/"constant/particles.csv",
            "x,y,d\n0.0001,0.005,4e-4\n0.0199,0.002,4e-4\n"
            "0.01,0.005,4e-4\n0.005,0.0078,3e-4\n0.0142,0.0079,2e-4\n"
        );
    }
    caseObjects o(c);
    const demCoupling& cp = *o.coupling;

    const double A = particleArea(cp);
    EXPECT_NEAR(solidArea(cp), A, 1e-14*A);

    // Every disk's weights add to 1
    const particleWeights& w = cp.weights();
    const label n = label(cp.dem().particles.size());
    ASSERT_EQ(label(w.start.size()), n + 1);
    for (label i = 0; i < n; ++i)
    {
        double s = 0;
        for (label k = w.start[i]; k < w.start[i + 1]; ++k) s += w.weight[k];
        EXPECT_NEAR(s, 1.0, 1e-14) << "particle " << i;
    }

    if (method == "exact")
    {
        // Disk 0 straddles the cyclic x = 0: it must cover cells at both
        // ends of the box, and more cells than one (cells < disk)
        const vectorField& C = o.mesh->C();
        bool left = false, right = false;
        for (label k = w.start[0]; k < w.start[1]; ++k)
        {
            left = left || C[w.cell[k]].x() < 0.005;
            right = right || C[w.cell[k]].x() > 0.015;
        }
        EXPECT_TRUE(left && right) << "disk 0 does not wrap the cyclic";
        EXPECT_GT(w.start[1] - w.start[0], 2);
        EXPECT_TRUE(cp.grid().periodic(0));
        EXPECT_FALSE(cp.grid().periodic(1));
    }
}

TEST(voidFractionArea, centre_cellShareSumsToParticleArea)
{
    checkAreaSum("centre");
}

TEST(voidFractionArea, exact_cellShareSumsToParticleAreaIncludingCyclics)
{
    checkAreaSum("exact");
}


TEST(mesh2D, wallsAreMergedSegmentsAndDepthIsTheMeshDepth)
{
    caseCopy c;
    caseObjects o(c);
    const mesh2D& g = o.coupling->grid();
    EXPECT_NEAR(g.depth(), 0.005, 1e-15);
    // y = 0 and y = 0.01 walls, each one segment over the box length
    ASSERT_EQ(g.walls().size(), 2u);
    for (const mesh2D::segment& s : g.walls())
    {
        EXPECT_NEAR(std::abs(s.b.x - s.a.x), 0.02, 1e-15);
        EXPECT_NEAR(s.a.y, s.b.y, 1e-15);
    }
    EXPECT_EQ(o.coupling->dem().particles.depth, g.depth());
    EXPECT_TRUE(o.coupling->dem().domain.periodicX);
}


TEST(particles, generatorFillsTheMeshBoxAtTheTargetPorosity)
{
    caseCopy c;
    c.edit
    (
        "constant/couplingProperties", "file        \"particles.csv\";",
        "generator { method compaction; porosity 0.8; diameter 1e-3; seed 3; }"
    );
    caseObjects o(c);
    const demCoupling& cp = *o.coupling;
    const double box = 0.02*0.01;
    EXPECT_GT(cp.dem().particles.size(), 10u);
    // Monodisperse with the diameter given: dem::makePacking rounds the
    // count to whole disks, so the porosity is within half a disk's area
    const double halfDisk = 0.5*geometry::pi*0.25e-6/box;
    EXPECT_NEAR(1 - particleArea(cp)/box, 0.8, halfDisk);
    for (const double r : cp.dem().particles.radius)
    {
        EXPECT_DOUBLE_EQ(2*r, 1e-3);
    }
    EXPECT_NEAR(solidArea(cp), particleArea(cp), 1e-13*particleArea(cp));
}


// * * * * * * * * * * * * * * Reciprocity  * * * * * * * * * * * * * * * * //

void checkReciprocity(const std::string& method)
{
    caseCopy c;
    c.edit("constant/couplingProperties", "type exact;", "type " + method + ";");
    caseObjects o(c);
    demCoupling& cp = *o.coupling;

    // A non-uniform flow and pressure
    const vectorField& C = o.mesh->C();
    forAll(*o.U, celli)
    {
        (*o.U)[celli] = vector
        (
            0.02*std::sin(300*C[celli].y()), 0.01*std::cos(200*C[celli].x()), 0
        );
        (*o.p)[celli] = 1e-3*C[celli].x() - 2e-3*C[celli].y();
    }
    o.U->correctBoundaryConditions();
    o.p->correctBoundaryConditions();

    cp.computeForces(*o.U, *o.p);
    cp.evolveDEM(o.runTime->deltaTValue());
    cp.distributeForces();

    const vector Fd = cp.totalDrag();
    const vector Fr = cp.totalReaction();
    const double scale = cp.forceScale()*cp.dem().particles.size();
    ASSERT_GT(mag(Fd), 1e-3*scale) << "no drag to check";
    EXPECT_NEAR(Fr.x(), -Fd.x(), 1e-13*scale);
    EXPECT_NEAR(Fr.y(), -Fd.y(), 1e-13*scale);
}

TEST(reciprocity, centre_fluidReceivesMinusTheDragOnTheParticles)
{
    checkReciprocity("centre");
}

TEST(reciprocity, exact_fluidReceivesMinusTheDragOnTheParticles)
{
    checkReciprocity("exact");
}


// * * * * * * * * * * * * * * * Bad input  * * * * * * * * * * * * * * * * //

namespace
{

std::string setupError(const std::string& file, const std::string& from,
                       const std::string& to)
{
    caseCopy c;
    c.edit(file, from, to);
    return fatalIOMessage([&c] { caseObjects o(c); });
}

// Each of the names occurs in the error message m
void expectNames(const std::string& m, std::initializer_list<const char*> names)
{
    for (const char* name : names)
    {
        EXPECT_TRUE(contains(m, name)) << '"' << name << "\" not in: " << m;
    }
}

} // End anonymous namespace

TEST(badInput, unknownDragModel_listsValidNames)
{
    const std::string m = setupError
    (
        "constant/couplingProperties", "type proposed2D;", "type Stokes2D;"
    );
    expectNames
    (
        m,
        {
            "couplingProperties", "Stokes2D",
            "DiFelice", "Gidaspow", "proposed2D", "powerLaw"
        }
    );
}

TEST(badInput, unknownVoidFractionModel_listsValidNames)
{
    const std::string m = setupError
    (
        "constant/couplingProperties", "type exact;", "type divided;"
    );
    expectNames
    (
        m, {"couplingProperties", "voidFraction", "divided", "centre", "exact"}
    );
}

TEST(badInput, unknownMomentumExchangeAndFormulation_listValidNames)
{
    std::string m = setupError
    (
        "constant/couplingProperties", "type implicit;", "type semi;"
    );
    expectNames(m, {"couplingProperties", "implicit", "explicitSource"});
    m = setupError("constant/couplingProperties", "modelA;", "modelC;");
    expectNames(m, {"couplingProperties", "modelA", "modelB"});
}

TEST(badInput, contactLawSelectedWithFormerModelKey_namesFileKeyAndType)
{
    const std::string m = setupError
    (
        "constant/couplingProperties", "type            linearSpringDashpot;",
        "model           linearSpringDashpot;"
    );
    expectNames
    (
        m,
        {"couplingProperties", "contact", "entry model", "'type'",
         "linearSpringDashpot", "hertzMindlin"}
    );
}

TEST(badInput, unknownInterpolation_listsValidNames)
{
    const std::string m = setupError
    (
        "constant/couplingProperties", "U cellPoint;", "U cellPointy;"
    );
    // valid names that are not part of the echoed bad name "cellPointy"
    expectNames
    (
        m, {"couplingProperties", "entry U", "cellPointy", "cellPointFace",
            "pointMVC"}
    );
}

TEST(badInput, porosityBoundOutsideZeroOne_namesAlphaMin)
{
    for (const char* bad : {"0", "1", "1.5", "-0.2"})
    {
        SCOPED_TRACE(std::string("alphaMin ") + bad);
        const std::string m = setupError
        (
            "constant/couplingProperties", "alphaMin        0.3;",
            std::string("alphaMin        ") + bad + ";"
        );
        expectNames(m, {"couplingProperties", "alphaMin", "(0, 1)"});
    }
}

TEST(badInput, demStepNotDividingFluidStep_namesDemDeltaT)
{
    const std::string m = setupError
    (
        "constant/couplingProperties", "deltaT      1e-4;", "deltaT      3e-4;"
    );
    expectNames
    (
        m, {"couplingProperties", "dem", "deltaT", "does not divide"}
    );
}

TEST(badInput, particleOutsideMesh_namesParticlesFile)
{
    const std::string m = setupError
    (
        "constant/particles.csv", "0.0142,0.0079,", "0.0142,0.0179,"
    );
    expectNames
    (
        m,
        {"couplingProperties", "particles", "outside the mesh", "particle 4"}
    );
}

TEST(badInput, unreadableParticleFile_namesFileKey)
{
    const std::string m = setupError
    (
        "constant/particles.csv", "0.0142,0.0079,0.002", "0.0142,0.0079,abc"
    );
    expectNames(m, {"couplingProperties", "entry file", "line 6"});
}


// * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * * //

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    Foam::messageStream::level = 0;
    return RUN_ALL_TESTS();
}

// ************************************************************************* //
