// The readers fuzzParticles feeds, on inputs the fuzzer is unlikely to build by itself: the
// committed seeds are complete files of their kinds (so the fuzzer starts deep in each reader),
// a long run's step count is not mistaken for a corrupt length, and values that once reached an
// undefined conversion (found by fuzzParticles) are refused with an InputError naming the file.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/FemStateFile.hpp"
#include "io/StateFiles.hpp"
#include "ScratchDirectory.hpp"

using namespace softgrain;

namespace {

const std::filesystem::path seeds = std::filesystem::path(FUZZ_CORPUS_DIR) / "particles";

std::string bytesOf(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The error message of reading `read`, or "" when it did not throw an InputError.
template <class Read> std::string inputError(Read read)
{
    try {
        read();
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(StateFileReaders, SeedsAreCompleteFilesOfTheirKinds)
{
    std::ifstream particles(seeds / "particles");
    EXPECT_EQ(io::readParticles(particles, "particles", 3).size(), 2u);
    std::ifstream membrane(seeds / "membrane");
    EXPECT_EQ(io::readMembrane(membrane, "membrane", 2).position.size(), 2u);
    const auto dem = coupling::parseDemState(bytesOf(seeds / "dem.state"), "dem.state");
    EXPECT_EQ(dem.particles.size(), 2u);
    EXPECT_EQ(dem.pairSprings.size(), 1u);
    ASSERT_EQ(dem.wallContacts.size(), 1u);
    EXPECT_EQ(dem.wallContacts[0][0].size(), 1u);
    const auto fem = coupling::parseFemState(bytesOf(seeds / "fem.state"), "fem.state");
    EXPECT_EQ(fem.position.size(), 2u);
    EXPECT_EQ(fem.stepCount, 12500);
    EXPECT_EQ(fem.rigidBodies.size(), 1u);
    EXPECT_EQ(fem.calibratedCriticalStep, 1.2e-5);
    EXPECT_EQ(fem.calibrationElementEstimate, 1.3e-5);
    EXPECT_EQ(fem.calibrationModel, 0x1234u);
}

// Version 2 (before the critical-step calibration was saved) still reads: no calibration, so the
// restart calibrates again at its state.
TEST(StateFileReaders, FemStateOfVersion2ReadsWithoutACalibration)
{
    const auto fem = coupling::parseFemState(bytesOf(seeds / "fem-version2.state"), "fem.state");
    EXPECT_EQ(fem.position.size(), 2u);
    EXPECT_EQ(fem.previousKinetic, 1e-4);   // read up to its last field
    EXPECT_EQ(fem.calibratedCriticalStep, 0.0);
    EXPECT_EQ(fem.calibrationElementEstimate, 0.0);
}

// Found by fuzzParticles: the arrays of a state without particles (the pneumatic tutorial's empty
// chambers) were read with memcpy from a null pointer (undefined behaviour; UBSan stops here).
TEST(StateFileReaders, EmptyDemStateReads)
{
    const auto dem = coupling::parseDemState(bytesOf(seeds / "regression-empty-dem.state"), "dem.state");
    EXPECT_EQ(dem.particles.size(), 0u);
    EXPECT_EQ(dem.time, 0.125);
    EXPECT_TRUE(dem.wallContacts.empty());
}

// The step count was read as a length and so bounded by the bytes after it: a restart of a
// run with more FEM steps than (roughly) doubles in its file was refused as corrupt.
TEST(StateFileReaders, LongRunStepCountRoundTrips)
{
    fem::SolverState state;
    state.time = 2.5;
    state.stepCount = 1'000'000'000;
    state.position = fem::NodalVectors(2);
    state.velocity = fem::NodalVectors(2);
    state.calibratedCriticalStep = 1.5e-5;
    state.calibrationElementEstimate = 1.7e-5;
    state.calibrationModel = 0xfedcba9876543210u;
    const auto file = softgrain::testSupport::scratchDirectory("stateFileReaders") / ("stateFileReaders-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".fem.state");
    coupling::writeFemState(file, state);
    const auto back = coupling::readFemState(file);
    std::filesystem::remove(file);
    EXPECT_EQ(back.stepCount, 1'000'000'000);
    EXPECT_EQ(back.position.size(), 2u);
    EXPECT_EQ(back.calibratedCriticalStep, 1.5e-5);
    EXPECT_EQ(back.calibrationElementEstimate, 1.7e-5);
    EXPECT_EQ(back.calibrationModel, 0xfedcba9876543210u);
}

TEST(StateFileReaders, FemStateWithAnInvalidCalibrationIsCorrupt)
{
    // An infinite limit would pass for a calibration and be reported later as a collapsed element.
    for (const auto& [step, estimate] : {std::pair{std::numeric_limits<double>::infinity(), 1e-5}, std::pair{1e-5, 0.0}, std::pair{-1e-5, 1e-5}}) {
        fem::SolverState state;
        state.position = fem::NodalVectors(2);
        state.velocity = fem::NodalVectors(2);
        state.calibratedCriticalStep = step;
        state.calibrationElementEstimate = estimate;
        const auto file = softgrain::testSupport::scratchDirectory("stateFileReaders") / ("stateFileReaders-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-calibration.fem.state");
        coupling::writeFemState(file, state);
        const auto message = inputError([&] { (void)coupling::readFemState(file); });
        std::filesystem::remove(file);
        EXPECT_NE(message.find("critical-step calibration"), std::string::npos) << step << " " << estimate << ": " << message;
    }
}

TEST(StateFileReaders, IndexBeyondIntIsAnInputErrorNotAConversion)
{
    // A chamber of 1e300 was converted to int (undefined behaviour), also for the utilities that
    // pass no material limit.
    const std::string text = "# softgrain particles 1\n1\n1e300 0 0.002 1e-05 0 0 0 0 0 0 0 0 0\n";
    for (const std::size_t materials : {std::size_t{3}, std::numeric_limits<std::size_t>::max()}) {
        std::istringstream in(text);
        const auto message = inputError([&] { (void)io::readParticles(in, "case/0/particles", materials); });
        EXPECT_NE(message.find("case/0/particles:3"), std::string::npos) << message;
        EXPECT_NE(message.find("chamber"), std::string::npos) << message;
    }
    std::istringstream in("# softgrain particles 1\n1\n0 3e10 0.002 1e-05 0 0 0 0 0 0 0 0 0\n");
    const auto message = inputError([&] { (void)io::readParticles(in, "case/0/particles", std::numeric_limits<std::size_t>::max()); });
    EXPECT_NE(message.find("material index"), std::string::npos) << message;
}

TEST(StateFileReaders, NonIntegerIndexInDemStateIsCorrupt)
{
    // The seed's material array is the 19th array after the time; its first value made NaN.
    std::string bytes = bytesOf(seeds / "dem.state");
    const std::size_t materialArray = std::strlen("softgrain dem.state 1\n") + 8 + 18 * (8 + 2 * 8);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(bytes.data() + materialArray + 8, &nan, sizeof nan);
    const auto message = inputError([&] { (void)coupling::parseDemState(bytes, "case/0.1/dem.state"); });
    EXPECT_NE(message.find("case/0.1/dem.state"), std::string::npos) << message;
    EXPECT_NE(message.find("material index is not an integer"), std::string::npos) << message;
}

TEST(StateFileReaders, NodalVectorOfUnequalComponentsIsCorrupt)
{
    // x with two values, y and z with one: once accepted, and read past y's end later.
    fem::SolverState state;
    state.position = fem::NodalVectors(2);
    state.velocity = fem::NodalVectors(2);
    state.position.y.pop_back();
    state.position.z.pop_back();
    const auto file = softgrain::testSupport::scratchDirectory("stateFileReaders") / ("stateFileReaders-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-unequal.fem.state");
    coupling::writeFemState(file, state);
    const auto message = inputError([&] { (void)coupling::readFemState(file); });
    std::filesystem::remove(file);
    EXPECT_NE(message.find("different lengths"), std::string::npos) << message;
}
