// OpenSLAM GMapping on a CARMEN log, offline: every FLASER line is one scan, processed (no
// distance or time threshold), with the settings of GMapping's ROS wrapper otherwise. Writes the
// final best particle's path, one `t x y theta` line per scan, as rbpf map's trajectory.txt.
// A peer for timing only (bench/gmapping-side-by-side.py); it calls GMapping's library as it is.
//   gmapping-peer LOG.clf[.gz] PARTICLES SEED OUT.txt
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gmapping/gridfastslam/gridslamprocessor.h>
#include <gmapping/utils/stat.h>

namespace {

// The ROS wrapper's defaults (slam_gmapping), all of them spelled out here.
constexpr double kMaxRange = 30.0, kMaxUsableRange = 29.9;
constexpr double kSigma = 0.05, kLstep = 0.05, kAstep = 0.05, kLsigma = 0.075, kOgain = 3.0;
constexpr int kKernelSize = 1, kIterations = 5;
constexpr double kSrr = 0.1, kSrt = 0.2, kStr = 0.1, kStt = 0.2;
constexpr double kResampleThreshold = 0.5, kDelta = 0.05, kMapHalfSide = 100.0;
constexpr double kLinearSampleRange = 0.01, kAngularSampleRange = 0.005;

bool readLine(gzFile in, std::string& line) {
    line.clear();
    char buf[65536];
    while (gzgets(in, buf, sizeof buf)) {
        line += buf;
        if (!line.empty() && line.back() == '\n') return true;
    }
    return !line.empty();
}

void configure(GMapping::GridSlamProcessor& gsp, GMapping::RangeSensor* sensor, int particles,
               const GMapping::OrientedPoint& start) {
    GMapping::SensorMap sensors;
    sensors.insert(std::make_pair(sensor->getName(), sensor));
    gsp.setSensorMap(sensors);
    gsp.setMatchingParameters(kMaxUsableRange, kMaxRange, kSigma, kKernelSize, kLstep, kAstep,
                              kIterations, kLsigma, kOgain, 0);
    gsp.setMotionModelParameters(kSrr, kSrt, kStr, kStt);
    gsp.setUpdateDistances(0.0, 0.0, kResampleThreshold);
    gsp.setUpdatePeriod(-1.0);
    gsp.setgenerateMap(false);
    gsp.GridSlamProcessor::init(particles, -kMapHalfSide, -kMapHalfSide, kMapHalfSide, kMapHalfSide,
                                kDelta, start);
    gsp.setllsamplerange(kLinearSampleRange);
    gsp.setllsamplestep(kLinearSampleRange);
    gsp.setlasamplerange(kAngularSampleRange);
    gsp.setlasamplestep(kAngularSampleRange);
    gsp.setminimumScore(0.0);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::cerr << "usage: gmapping-peer LOG.clf[.gz] PARTICLES SEED OUT.txt\n";
        return 2;
    }
    const std::string log = argv[1];
    const int particles = std::atoi(argv[2]);
    const unsigned long seed = std::strtoul(argv[3], nullptr, 10);
    if (particles < 1) {
        std::cerr << "gmapping-peer: PARTICLES must be at least 1, not '" << argv[2] << "'\n";
        return 2;
    }
    std::ofstream out(argv[4]);  // opened first, so a bad path fails before the run
    if (!out) {
        std::cerr << "gmapping-peer: cannot write " << argv[4] << "\n";
        return 2;
    }
    gzFile in = gzopen(log.c_str(), "rb");
    if (!in) {
        std::cerr << "gmapping-peer: cannot read " << log << "\n";
        return 2;
    }
    GMapping::sampleGaussian(1, seed);  // seeds GMapping's generator
    std::ostringstream info;            // GMapping's progress messages, not wanted here
    GMapping::GridSlamProcessor gsp(info);
    GMapping::RangeSensor* sensor = nullptr;  // owned by gsp's sensor map from configure()
    std::string line;
    std::size_t line_no = 0, scans = 0;
    std::vector<double> ranges;
    while (readLine(in, line)) {
        ++line_no;
        std::istringstream fields(line);
        std::string type;
        std::size_t n = 0;
        if (!(fields >> type) || type != "FLASER") continue;
        // FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp ...
        if (!(fields >> n) || n < 2 || (sensor && n != sensor->beams().size())) {
            std::cerr << "gmapping-peer: " << log << " line " << line_no
                      << ": FLASER beam count missing or different from the first scan's\n";
            return 3;
        }
        ranges.resize(n);
        for (double& r : ranges) {
            fields >> r;
            if (!(r > 0.0)) r = kMaxRange;  // as the wrapper: below the minimum is no return
        }
        double lx, ly, lt, ox, oy, ot, t;
        if (!(fields >> lx >> ly >> lt >> ox >> oy >> ot >> t)) {
            std::cerr << "gmapping-peer: " << log << " line " << line_no
                      << ": FLASER line cut short\n";
            return 3;
        }
        const GMapping::OrientedPoint odometry(ox, oy, ot);
        if (!sensor) {
            // CARMEN's fixed 180-degree fan from -90 degrees, as rbpf reads it.
            const double step = M_PI / static_cast<double>(n % 2 == 0 ? n : n - 1);
            sensor = new GMapping::RangeSensor("FLASER", static_cast<unsigned>(n), step,
                                               GMapping::OrientedPoint(0, 0, 0), 0.0, kMaxRange);
            configure(gsp, sensor, particles, odometry);
        }
        GMapping::RangeReading reading(static_cast<unsigned>(n), ranges.data(), sensor, t);
        reading.setPose(odometry);
        gsp.processScan(reading);
        ++scans;
    }
    gzclose(in);
    if (!sensor) {
        std::cerr << "gmapping-peer: " << log << " has no FLASER line\n";
        return 3;
    }
    const auto& best = gsp.getParticles()[gsp.getBestParticleIndex()];
    std::vector<const GMapping::GridSlamProcessor::TNode*> path;
    for (const auto* node = best.node; node; node = node->parent)
        if (node->reading) path.push_back(node);
    out.precision(12);
    for (auto it = path.rbegin(); it != path.rend(); ++it)
        out << (*it)->reading->getTime() << ' ' << (*it)->pose.x << ' ' << (*it)->pose.y << ' '
            << (*it)->pose.theta << '\n';
    if (!out.flush()) {
        std::cerr << "gmapping-peer: cannot write " << argv[4] << "\n";
        return 2;
    }
    std::cerr << "gmapping-peer: " << scans << " scans, " << path.size() << " poses\n";
    return 0;
}
