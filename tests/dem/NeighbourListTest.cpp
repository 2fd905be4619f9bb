// Neighbour search: the Verlet list equals the brute-force pair set, stays complete until a
// particle has moved half the skin, and carries contact history across rebuilds.
#include "DemTestScenes.hpp"

#include "dem/NeighbourList.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

namespace softgrain::dem {
namespace {

// A polydisperse cloud (radii uniform in [r, 3r], size ratio 3) at a solid fraction near 0.3,
// overlaps allowed: every pair configuration the cell grid must handle.
ParticleData polydisperseCloud(std::size_t count, unsigned seed)
{
    const MaterialTable materials{test::particleMaterial()};
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double r = 1e-3, box = 0.03;
    ParticleData p;
    for (std::size_t i = 0; i < count; ++i)
        p.addSphere({box * unit(random), box * unit(random), 0.5 * box * unit(random)}, r * (1.0 + 2.0 * unit(random)), 0,
                    materials);
    return p;
}

std::set<std::pair<int, int>> listedPairs(const NeighbourList& list)
{
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i + 1 < list.rowStart().size(); ++i)
        for (std::size_t k = list.rowStart()[i]; k < list.rowStart()[i + 1]; ++k)
            pairs.insert({static_cast<int>(i), list.partner()[k]});
    return pairs;
}

std::set<std::pair<int, int>> bruteForcePairs(const ParticleData& p, double margin)
{
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const double reach = p.radius[i] + p.radius[j] + margin;
            if (squaredNorm(p.position(i) - p.position(j)) < reach * reach)
                pairs.insert({static_cast<int>(i), static_cast<int>(j)});
        }
    return pairs;
}

// Reference: brute force over all N(N-1)/2 pairs. Tolerance: exact set equality.
TEST(NeighbourList, EqualsBruteForceForSizeRatioThree)
{
    const ParticleData p = polydisperseCloud(3000, 7);
    const double skin = 2e-4;
    NeighbourList list(skin);
    list.rebuild(p);
    const auto listed = listedPairs(list);
    EXPECT_EQ(listed, bruteForcePairs(p, skin));
    EXPECT_GT(listed.size(), 1000u);
    // Rows are sorted by partner, which the history merge relies on.
    for (std::size_t i = 0; i + 1 < list.rowStart().size(); ++i)
        for (std::size_t k = list.rowStart()[i] + 1; k < list.rowStart()[i + 1]; ++k)
            EXPECT_LT(list.partner()[k - 1], list.partner()[k]);
}

// Reference: the skin argument. After moves below half the skin, every touching pair is still in
// the list and no rebuild is asked for; one larger move asks for one.
TEST(NeighbourList, StaysCompleteBelowHalfSkinAndRebuildsAbove)
{
    ParticleData p = polydisperseCloud(2000, 11);
    const double skin = 2e-4;
    NeighbourList list(skin);
    list.rebuild(p);
    const ParticleData original = p;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> component(-1.0, 1.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec3 move{component(random), component(random), component(random)};
        move *= 0.49 * skin / std::sqrt(3.0); // |move| < 0.49 skin
        p.setPosition(i, p.position(i) + move);
    }
    EXPECT_FALSE(list.needsRebuild(p));
    const auto listed = listedPairs(list);
    for (const auto& pair : bruteForcePairs(p, 0.0))
        EXPECT_TRUE(listed.contains(pair)) << pair.first << " " << pair.second;
    p.x[17] = original.x[17] + 0.51 * skin;
    EXPECT_TRUE(list.needsRebuild(p));
    // Growth counts like motion.
    p.x[17] = original.x[17];
    p.radius[5] += 0.6 * skin;
    EXPECT_TRUE(list.needsRebuild(p));
}

TEST(NeighbourList, CarriesContactHistoryAcrossRebuilds)
{
    ParticleData p = polydisperseCloud(500, 5);
    NeighbourList list(2e-4);
    list.rebuild(p);
    ASSERT_GT(list.pairCount(), 10u);
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i + 1 < list.rowStart().size(); ++i)
        for (std::size_t k = list.rowStart()[i]; k < list.rowStart()[i + 1]; ++k) {
            list.contactHistory()[k] = {static_cast<double>(i), static_cast<double>(list.partner()[k]), 1.0};
            pairs.emplace_back(static_cast<int>(i), list.partner()[k]);
        }
    // Move one particle far away: its pairs go, every other pair keeps its history.
    p.x[0] += 1.0;
    list.rebuild(p);
    std::size_t kept = 0;
    for (std::size_t i = 0; i + 1 < list.rowStart().size(); ++i)
        for (std::size_t k = list.rowStart()[i]; k < list.rowStart()[i + 1]; ++k) {
            const Vec3 h = list.contactHistory()[k];
            EXPECT_EQ(h.x, static_cast<double>(i));
            EXPECT_EQ(h.y, static_cast<double>(list.partner()[k]));
            ++kept;
        }
    EXPECT_GT(kept, 0u);
    EXPECT_EQ(list.buildCount(), 2u);
}

} // namespace
} // namespace softgrain::dem
