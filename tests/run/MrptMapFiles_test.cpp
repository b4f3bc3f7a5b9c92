// map.gridmap and map.simplemap are read back by MRPT itself: the grid is the final map cell for
// cell, the simple map holds the final path's poses with the scans taken there.
#include "Datasets.h"
#include "TempDir.h"

#include <rbpf/map/GridCells.h>
#include <rbpf/mrpt/Observations.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/Session.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>

using namespace rbpf;

TEST(MrptMapFiles, MrptReadsTheGridAndTheSimpleMapBack) {
    run::MapConfig config;
    config.filter = "basic";
    config.particles = 4;
    config.write_octomap = false;
    auto registry =
        std::make_shared<const plugin::FilterRegistry>(plugin::FilterRegistry::discover());
    auto session = run::Session::openLog(rbpf::test::radish("aces.clf.gz"), config, registry);
    for (int i = 0; i < 40; ++i) ASSERT_TRUE(session->step());
    const auto final_state = session->engine().snapshot();
    test::TempDir out;
    session->finish(out.path());

    mrpt::io::CFileGZInputStream in(out.file("map.gridmap"));
    mrpt::serialization::CSerializable::Ptr object;
    auto archive = mrpt::serialization::archiveFrom(in);
    archive >> object;
    const auto grid = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(object);
    ASSERT_TRUE(grid) << "map.gridmap does not hold a COccupancyGridMap2D";
    const auto& map = *final_state->map;
    ASSERT_EQ(grid->getSizeX(), map.size_x);
    ASSERT_EQ(grid->getSizeY(), map.size_y);
    EXPECT_FLOAT_EQ(grid->getResolution(), map.resolution);
    EXPECT_FLOAT_EQ(grid->getXMin(), map.x_min);
    std::size_t differ = 0, occupied = 0;
    for (unsigned y = 0; y < map.size_y; ++y)
        for (unsigned x = 0; x < map.size_x; ++x) {
            differ += grid->getRow(static_cast<int>(y))[x] != map.at(x, y);
            occupied += grid->getCell(x, y) < 0.3f;
        }
    EXPECT_EQ(differ, 0u);
    EXPECT_GT(occupied, 100u);

    mrpt::maps::CSimpleMap simple;
    ASSERT_TRUE(simple.loadFromFile(out.file("map.simplemap")));
    ASSERT_EQ(simple.size(), 40u);
    const auto& path = final_state->best_path;
    for (std::size_t i : {0u, 20u, 39u}) {
        const auto [pose, frame] = simple.get(i);
        ASSERT_TRUE(pose && frame) << i;
        const auto mean = pose->getMeanVal();
        EXPECT_NEAR(mean.x(), path[i].pose.x, 1e-9) << i;
        EXPECT_NEAR(mean.y(), path[i].pose.y, 1e-9) << i;
        EXPECT_NEAR(mean.yaw(), path[i].pose.theta, 1e-9) << i;
        const auto scan = frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
        ASSERT_TRUE(scan) << i;
        // The very observation the step carried: MRPT writes it again byte for byte.
        ASSERT_TRUE(session->record().observations[i]) << i;
        EXPECT_EQ(io::objectBytes(*scan), *session->record().observations[i]) << i;
        EXPECT_GT(scan->getScanSize(), 100u) << i;
    }
}
