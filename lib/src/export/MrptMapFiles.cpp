#include <rbpf/core/Errors.h>
#include <rbpf/export/MrptMapFiles.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

namespace rbpf::exporter {

void writeGridmap(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path) {
    try {
        mrpt::io::CFileGZOutputStream out;
        if (!out.open(path)) throw IoError(path + ": cannot write file");
        auto archive = mrpt::serialization::archiveFrom(out);
        archive << grid;
        out.close();
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError(path + ": cannot write file: " + e.what());
    }
}

void writeSimplemap(
    const std::vector<TimedPose>& path,
    const std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>>& scans,
    const std::string& file) {
    if (path.size() != scans.size())
        throw RuntimeError(file + ": " + std::to_string(path.size()) + " poses for " +
                           std::to_string(scans.size()) + " scans");
    mrpt::maps::CSimpleMap map;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (!scans[i]) continue;
        const Pose2& p = path[i].pose;
        auto pose = std::make_shared<mrpt::poses::CPose3DPDFGaussian>(
            mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta, 0.0, 0.0));
        auto frame = std::make_shared<mrpt::obs::CSensoryFrame>();
        // The frame only holds the scan; the file is written from it, nothing changes it.
        frame->insert(std::const_pointer_cast<mrpt::obs::CObservation2DRangeScan>(scans[i]));
        map.insert(pose, frame);
    }
    bool ok = false;
    try {
        ok = map.saveToFile(file);
    } catch (const std::exception& e) {
        throw IoError(file + ": cannot write file: " + e.what());
    }
    if (!ok) throw IoError(file + ": cannot write file");
}

}  // namespace rbpf::exporter
