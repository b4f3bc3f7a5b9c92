#include "TempDir.h"

#include <rbpf/bench/MapQuality.h>
#include <rbpf/core/Errors.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using rbpf::bench::Cell;
using rbpf::bench::compareMaps;
using rbpf::bench::TrinaryMap;

// A 40 x 30 free map with a closed rectangle of walls (rows 5 and 24, columns 5 and 34).
TrinaryMap roomMap(double origin_x = 0.0, double origin_y = 0.0) {
    TrinaryMap m;
    m.width = 40;
    m.height = 30;
    m.resolution = 0.1;
    m.origin_x = origin_x;
    m.origin_y = origin_y;
    m.cells.assign(40 * 30, Cell::Free);
    for (int r = 5; r <= 24; ++r)
        for (int c = 5; c <= 34; ++c)
            if (r == 5 || r == 24 || c == 5 || c == 34) m.cells[r * 40 + c] = Cell::Occupied;
    return m;
}

TEST(MapQuality, IdenticalMapsArePerfect) {
    const auto q = compareMaps(roomMap(), roomMap());
    EXPECT_DOUBLE_EQ(q.precision, 1.0);
    EXPECT_DOUBLE_EQ(q.recall, 1.0);
    EXPECT_DOUBLE_EQ(q.f1, 1.0);
    EXPECT_DOUBLE_EQ(q.false_occupied_rate, 0.0);
    EXPECT_EQ(q.estimated_occupied, q.truth_occupied);
    EXPECT_EQ(q.truth_occupied, 2u * 30 + 2u * 18);
}

TEST(MapQuality, OneCellShiftIsStillMatchedWithinOneCell) {
    // The estimate's origin is one cell to the right and one up: every wall moves diagonally.
    const auto q = compareMaps(roomMap(0.1, 0.1), roomMap());
    EXPECT_DOUBLE_EQ(q.precision, 1.0);
    EXPECT_DOUBLE_EQ(q.recall, 1.0);
    EXPECT_DOUBLE_EQ(q.false_occupied_rate, 0.0);
    // With zero tolerance the same shift matches only where the walls cross.
    const auto strict = compareMaps(roomMap(0.1, 0.1), roomMap(), {}, 0);
    EXPECT_LT(strict.precision, 0.1);
    EXPECT_LT(strict.recall, 0.1);
}

TEST(MapQuality, TwoCellShiftScoresLower) {
    const auto q = compareMaps(roomMap(0.2, 0.0), roomMap());
    // The two vertical walls (2 x 20 cells of 96) are two cells off; the horizontal ones still
    // overlap except for their two end cells.
    EXPECT_LT(q.precision, 0.8) << "actual " << q.precision;
    EXPECT_LT(q.recall, 0.8) << "actual " << q.recall;
    EXPECT_GT(q.precision, 0.5);
    EXPECT_GT(q.false_occupied_rate, 0.0);
}

TEST(MapQuality, AlignmentMovesTheEstimateIntoTheTruthFrame) {
    // The estimate is the truth drawn 0.5 m to the left; the alignment (+0.5 m in x) undoes it.
    const auto shifted = roomMap(-0.5, 0.0);
    EXPECT_LT(compareMaps(shifted, roomMap()).precision, 0.7);
    const auto q = compareMaps(shifted, roomMap(), rbpf::Pose2{0.5, 0.0, 0.0});
    EXPECT_DOUBLE_EQ(q.precision, 1.0);
    EXPECT_DOUBLE_EQ(q.recall, 1.0);
}

TEST(MapQuality, SpuriousWallInFreeSpaceIsFalseOccupied) {
    auto est = roomMap();
    for (int c = 10; c < 20; ++c) est.cells[15 * 40 + c] = Cell::Occupied;
    const auto q = compareMaps(est, roomMap());
    EXPECT_DOUBLE_EQ(q.recall, 1.0);
    EXPECT_NEAR(q.precision, 96.0 / 106.0, 1e-12);
    EXPECT_GT(q.false_occupied_rate, 0.0);
}

TEST(MapQuality, ReadsMapServerYamlAndImage) {
    const rbpf::test::TempDir scratch;
    const std::filesystem::path& dir = scratch.dir();
    {
        // 3 x 2 binary PGM: occupied (0), free (254), unknown (205) / free, free, occupied.
        std::ofstream pgm(dir / "m.pgm", std::ios::binary);
        pgm << "P5\n3 2\n255\n";
        const unsigned char px[] = {0, 254, 205, 254, 254, 0};
        pgm.write(reinterpret_cast<const char*>(px), sizeof px);
        std::ofstream yaml(dir / "m.yaml");
        yaml << "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    }
    const auto m = rbpf::bench::readMapYaml((dir / "m.yaml").string());
    EXPECT_EQ(m.width, 3);
    EXPECT_EQ(m.height, 2);
    EXPECT_DOUBLE_EQ(m.resolution, 0.5);
    EXPECT_DOUBLE_EQ(m.origin_x, -1.0);
    EXPECT_DOUBLE_EQ(m.origin_y, 2.0);
    EXPECT_EQ(m.at(0, 0), Cell::Occupied);
    EXPECT_EQ(m.at(0, 1), Cell::Free);
    EXPECT_EQ(m.at(0, 2), Cell::Unknown);
    EXPECT_EQ(m.at(1, 2), Cell::Occupied);
    EXPECT_THROW(rbpf::bench::readMapYaml((dir / "missing.yaml").string()), rbpf::IoError);
    // Keys that are not numbers name the file and the key, trailing characters included.
    for (const char* bad :
         {"resolution: 0.5cm\norigin: [0, 0, 0]", "resolution: 0.5\norigin: [x, 0, 0]",
          "resolution: 0.5\norigin: [0, 1e999, 0]"}) {
        std::ofstream((dir / "bad.yaml").string()) << "image: m.pgm\n" << bad << "\n";
        try {
            rbpf::bench::readMapYaml((dir / "bad.yaml").string());
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const rbpf::IoError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
            EXPECT_TRUE(what.find("resolution") != std::string::npos ||
                        what.find("origin") != std::string::npos)
                << what;
        }
    }
}

}  // namespace
