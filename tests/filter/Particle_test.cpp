#include <rbpf/filter/Particle.h>
#include <rbpf/filter/Proposal.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

using namespace rbpf::filter;
using rbpf::Pose2;
using rbpf::TimedPose;

TEST(PathNode, SharesHistoryAndListsOldestFirst) {
    auto root = std::make_shared<const PathNode>(TimedPose{0.0, {0, 0, 0}}, nullptr);
    auto a = std::make_shared<const PathNode>(TimedPose{1.0, {1, 0, 0}}, root);
    auto b = std::make_shared<const PathNode>(TimedPose{1.0, {0, 1, 0}}, root);
    EXPECT_EQ(a->parent(), b->parent());
    const auto pa = PathNode::toVector(a);
    ASSERT_EQ(pa.size(), 2u);
    EXPECT_EQ(pa[0].t, 0.0);
    EXPECT_EQ(pa[1].pose.x, 1.0);
    EXPECT_EQ(b->length(), 2u);
}

TEST(PathNode, VeryLongChainIsDestroyedWithoutRecursion) {
    std::shared_ptr<const PathNode> tail;
    for (int i = 0; i < 2000000; ++i)
        tail = std::make_shared<const PathNode>(TimedPose{double(i), {}}, tail);
    std::shared_ptr<const PathNode> branch =
        std::make_shared<const PathNode>(TimedPose{-1.0, {}}, tail->parent());
    EXPECT_EQ(tail->length(), 2000000u);
    tail.reset();  // would overflow the stack if destroyed recursively
    EXPECT_EQ(branch->length(), 2000000u) << "the shared history must survive";
    branch.reset();
    SUCCEED();
}

TEST(SystematicResampler, ApplyIndicesGivesEverySlotItsSourceInAnyOrder) {
    // Sources used several times, once, or not at all, in no particular order (the last use of
    // a source takes it by move, the others copy it).
    const std::vector<std::size_t> idx = {2, 0, 2, 4, 0, 2};
    std::vector<Particle> ps(6, Particle(0.05));
    for (std::size_t i = 0; i < ps.size(); ++i) {
        ps[i].pose = {double(i), 1.0, 0.1};
        ps[i].ancestor = 10 + i;
        ps[i].log_weight = -double(i);
        ps[i].map.addLogOdds(int(i), 3, 1.0, 5.0);
        ps[i].path = std::make_shared<const PathNode>(TimedPose{double(i), ps[i].pose}, nullptr);
    }
    const std::vector<Particle> sources = ps;
    SystematicResampler::applyIndices(ps, idx);
    ASSERT_EQ(ps.size(), idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j) {
        const Particle& src = sources[idx[j]];
        EXPECT_EQ(ps[j].pose.x, src.pose.x) << "slot " << j;
        EXPECT_EQ(ps[j].ancestor, src.ancestor) << "slot " << j;
        EXPECT_EQ(ps[j].path, src.path) << "slot " << j << " shares its source's path";
        EXPECT_TRUE(ps[j].map.sharesTileWith(src.map, int(idx[j]), 3))
            << "slot " << j << " shares its source's tiles";
        EXPECT_EQ(ps[j].map.contentId(), src.map.contentId()) << "slot " << j;
        EXPECT_EQ(ps[j].log_weight, 0.0);
        EXPECT_EQ(ps[j].origin, idx[j] == j ? ParticleOrigin::Proposal : ParticleOrigin::Copy);
    }
}

TEST(SystematicResampler, KeepsNAndCopiesOnlyExistingParticles) {
    const std::size_t n = 20;
    std::vector<Particle> ps(n, Particle(0.05));
    std::vector<double> l(n);
    Random rng(3);
    for (std::size_t i = 0; i < n; ++i) {
        ps[i].pose = {double(i), 0, 0};
        ps[i].ancestor = i;
        ps[i].map.addLogOdds(int(i), 0, 1.0, 5.0);
        l[i] = 2.0 * rng.normal();
    }
    l[4] = 8.0;  // make N_eff small
    double n_eff = 0;
    const auto w = normaliseLogWeights(l, n_eff);
    ASSERT_LT(n_eff, 0.5 * n);
    SystematicResampler r(0.5);
    rbpf::filter::StepStats stats;
    r.resample(StepContext{}, ps, w, n_eff, rng, stats);
    EXPECT_TRUE(stats.resampled);
    ASSERT_EQ(ps.size(), n);
    std::set<std::size_t> sources;
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t src = ps[j].ancestor;
        ASSERT_LT(src, n);
        sources.insert(src);
        EXPECT_EQ(ps[j].pose.x, double(src)) << "a copy carries its source's pose";
        EXPECT_TRUE(ps[j].map.occupied(int(src), 0)) << "and its source's map";
        EXPECT_EQ(ps[j].log_weight, 0.0);
        if (src != j) {
            EXPECT_EQ(ps[j].origin, rbpf::filter::ParticleOrigin::Copy);
        }
    }
    EXPECT_TRUE(sources.count(4));
    EXPECT_LT(sources.size(), n);

    // Above the threshold nothing happens.
    std::vector<double> uniform(n, 1.0 / n);
    rbpf::filter::StepStats stats2;
    const auto before = ps[7].pose.x;
    r.resample(StepContext{}, ps, uniform, double(n), rng, stats2);
    EXPECT_FALSE(stats2.resampled);
    EXPECT_EQ(ps[7].pose.x, before);
}
