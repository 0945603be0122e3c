/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: tests of the unresolved CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    GoogleTest checks of the run-time selectable contact laws
    (src/cfdDemCoupling/contactLaws): the table holds exactly the
    framework-free dem::ContactModel names, each constructs the dem law of
    its name from its <type>Coeffs, and the former keyword 'model' or an
    unknown type is a FatalIOError listing the valid names; a law's
    coefficient beside type or an unknown one in <type>Coeffs is refused.  Linked into
    TestCfdDemFoam2D (main there).
\*---------------------------------------------------------------------------*/

#include "contactLaw.H"
#include "IStringStream.H"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace Foam;

namespace
{

dictionary contactDict(const std::string& body)
{
    IStringStream is(body);
    return dictionary(is);
}

// Two disks of d = 1 mm, 2500 kg/m^3
dem::ParticleSet twoDisks()
{
    dem::ParticleSet ps;
    ps.add(dem::Vec2(0, 0), 1e-3, 2500);
    ps.add(dem::Vec2(2e-3, 0), 1e-3, 2500);
    return ps;
}

std::string ioErrorMessage(const std::string& body)
{
    const dem::ParticleSet ps = twoDisks();
    try
    {
        contactLaw::New(contactDict(body), ps);
    }
    catch (const Foam::error& e)
    {
        return e.message();
    }
    ADD_FAILURE() << "no FatalIOError raised";
    return "";
}

std::set<std::string> tableNames()
{
    std::set<std::string> names;
    for (const word& w : contactLaw::dictionaryConstructorTablePtr_->sortedToc())
    {
        names.insert(w);
    }
    return names;
}

const char* const minimalCoeffs =
    " restitution 0.5; friction 0.3;"
    " linearSpringDashpotCoeffs { collisionTime 1e-4; }"
    " hertzMindlinCoeffs { youngModulus 1e7; poissonRatio 0.3; }";

} // End anonymous namespace


TEST(contactLawSelection, tableNames_equalFrameworkFreeModels)
{
    const std::set<std::string> expected
    {
        dem::modelName(dem::ContactModel::linearSpringDashpot),
        dem::modelName(dem::ContactModel::hertzMindlin)
    };
    EXPECT_EQ(tableNames(), expected);
}

TEST(contactLawSelection, everyName_buildsTheDemLawOfItsName)
{
    const dem::ParticleSet ps = twoDisks();
    for (const std::string& name : tableNames())
    {
        SCOPED_TRACE(name);
        autoPtr<contactLaw> law
        (
            contactLaw::New(contactDict("type " + name + ";" + minimalCoeffs), ps)
        );
        ASSERT_TRUE(law.valid());
        EXPECT_EQ(std::string(law->type()), name);
        EXPECT_EQ(dem::modelName(law->law().model), name);
        EXPECT_EQ(law->law().restitution, 0.5);
        EXPECT_EQ(law->law().friction, 0.3);
    }
}

TEST(contactLawSelection, linearFromCollisionTime_usesHalfTheLightestMass)
{
    const dem::ParticleSet ps = twoDisks();
    autoPtr<contactLaw> law
    (
        contactLaw::New
        (
            contactDict
            (
                "type linearSpringDashpot; restitution 0.5;"
                " linearSpringDashpotCoeffs { collisionTime 1e-4; }"
            ),
            ps
        )
    );
    const dem::ContactLaw expected =
        dem::ContactLaw::linearFromCollisionTime(1e-4, 0.5, 0.5*ps.mass[0], 0);
    EXPECT_EQ(law->law().kn, expected.kn);
    EXPECT_EQ(law->law().kt, expected.kt);
}

TEST(contactLawSelection, formerModelKeyword_isFatalIOErrorNamingType)
{
    const std::string msg = ioErrorMessage
    (
        std::string("model linearSpringDashpot;") + minimalCoeffs
    );
    for (const char* what : {"model", "'type'", "linearSpringDashpot", "hertzMindlin"})
    {
        EXPECT_NE(msg.find(what), std::string::npos) << what << " not in: " << msg;
    }
}

TEST(contactLawSelection, unknownName_isFatalIOErrorListingValidNames)
{
    const std::string msg = ioErrorMessage
    (
        std::string("type hooke;") + minimalCoeffs
    );
    EXPECT_NE(msg.find("hooke"), std::string::npos) << msg;
    for (const std::string& name : tableNames())
    {
        EXPECT_NE(msg.find(name), std::string::npos) << name << " not listed: " << msg;
    }
}

TEST(contactLawSelection, coefficientBesideType_isRefusedNamingItsCoeffs)
{
    // hertzMindlin's coefficient at the contact level (the former layout)
    const std::string msg = ioErrorMessage
    (
        "type hertzMindlin; restitution 0.5; youngModulus 1e7;"
        " hertzMindlinCoeffs { youngModulus 1e7; poissonRatio 0.3; }"
    );
    for (const char* what : {"youngModulus", "belongs in hertzMindlinCoeffs"})
    {
        EXPECT_NE(msg.find(what), std::string::npos) << what << " not in: " << msg;
    }
}

TEST(contactLawSelection, unknownCoefficient_namesClosestAndTheLawsList)
{
    const std::string msg = ioErrorMessage
    (
        "type hertzMindlin; restitution 0.5;"
        " hertzMindlinCoeffs { youngsModulus 1e7; poissonRatio 0.3; }"
    );
    for (const char* what :
         {"unknown entry 'youngsModulus'", "did you mean 'youngModulus'",
          "youngModulus, poissonRatio"})
    {
        EXPECT_NE(msg.find(what), std::string::npos) << what << " not in: " << msg;
    }
}

// ************************************************************************* //
