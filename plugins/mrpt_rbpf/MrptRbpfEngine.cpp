#include "MrptRbpfEngine.h"

#include <rbpf/core/Errors.h>
#include <rbpf/mrpt/Grids.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/system/datetime.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

namespace rbpf::mrpt_rbpf {

namespace {

using mrpt::bayes::CParticleFilter;

Pose2 toPose2(const mrpt::math::TPose3D& p) { return {p.x, p.y, p.yaw}; }

/// The Step's scan as MRPT wants it: the source's own observation when there is one, else one
/// built from the normalised Scan (beams symmetric about the sensor's x axis, so an
/// asymmetric fan is expressed by turning the sensor pose).
mrpt::obs::CObservation2DRangeScan::Ptr toObservation(const io::Step& step) {
    if (step.observation) return io::observationOf(step);
    const io::Scan& s = step.scan;
    auto obs = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
    const std::size_t n = s.size();
    obs->resizeScan(n);
    for (std::size_t k = 0; k < n; ++k) {
        obs->setScanRange(k, s.ranges[k]);
        obs->setScanRangeValidity(k, k < s.valid.size() && s.valid[k] != 0);
    }
    const double aperture = n > 1 ? s.angle_increment * static_cast<double>(n - 1) : 0.0;
    obs->aperture = static_cast<float>(aperture);
    obs->rightToLeft = true;
    obs->maxRange = s.max_range;
    obs->sensorPose =
        mrpt::poses::CPose3D(s.sensor_pose.x, s.sensor_pose.y, 0.0,
                             s.sensor_pose.theta + s.angle_min + aperture / 2.0, 0.0, 0.0);
    obs->timestamp = mrpt::Clock::fromDouble(step.timestamp);
    return obs;
}

bool drawsNewSetEachUpdate(CParticleFilter::TParticleFilterAlgorithm a) {
    return a == CParticleFilter::pfAuxiliaryPFStandard ||
           a == CParticleFilter::pfAuxiliaryPFOptimal;
}

}  // namespace

MrptRbpfEngine::MrptRbpfEngine(const MrptRbpfConfig& config, std::uint64_t seed) : config_(config) {
    auto options = config.options;
    options.verbosity_level = mrpt::system::LVL_ERROR;
    const auto& pf = options.PF_options;
    // executeOn() tests ESS < BETA only for these two; the engine does it (class comment).
    own_resampling_ =
        !pf.adaptiveSampleSize && (pf.PF_algorithm == CParticleFilter::pfStandardProposal ||
                                   pf.PF_algorithm == CParticleFilter::pfOptimalProposal);
    if (own_resampling_) options.PF_options.BETA = 0.0;
    try {
        mrpt::random::getRandomGenerator().randomize(static_cast<std::uint32_t>(seed));
        builder_ = std::make_unique<mrpt::slam::CMetricMapBuilderRBPF>(options);
    } catch (const std::exception& e) {
        throw ConfigError("mrpt-rbpf (" + config.source +
                          "): MRPT rejected the options: " + mrptMessage(e.what()));
    }
    builder_->setMinLoggingLevel(mrpt::system::LVL_ERROR);
    builder_->mapPDF.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    builder_->options.enableMapUpdating = true;
    if (builder_->mapPDF.m_particles.empty() ||
        builder_->mapPDF.m_particles[0]
                .d->mapTillNow.countMapsByClass<mrpt::maps::COccupancyGridMap2D>() == 0)
        throw ConfigError("mrpt-rbpf (" + config.source +
                          "): the maps hold no occupancy grid (occupancyGrid_count >= 1 needed)");
}

MrptRbpfEngine::~MrptRbpfEngine() = default;

std::size_t MrptRbpfEngine::particleCount() const { return builder_->mapPDF.particlesCount(); }

std::size_t MrptRbpfEngine::bestIndex() const {
    const auto& ps = builder_->mapPDF.m_particles;
    std::size_t best = 0;
    for (std::size_t i = 1; i < ps.size(); ++i)
        if (ps[i].log_w > ps[best].log_w) best = i;
    return best;
}

Pose2 MrptRbpfEngine::lastPose(std::size_t i) const {
    const auto& path = builder_->mapPDF.m_particles[i].d->robotPath;
    return path.empty() ? Pose2{} : toPose2(path.back());
}

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> MrptRbpfEngine::gridOf(std::size_t i) const {
    return builder_->mapPDF.m_particles[i]
        .d->mapTillNow.mapByClass<mrpt::maps::COccupancyGridMap2D>(0);
}

Pose2 MrptRbpfEngine::poseAt(const std::vector<Pose2>& path, const StepRecord& r) const {
    const Pose2 base = r.path_index < path.size() ? path[r.path_index] : Pose2{};
    return base.oplus(r.odometry.ominus(r.anchor_odometry));
}

filter::StepStats MrptRbpfEngine::process(const io::Step& step) {
    const auto t0 = std::chrono::steady_clock::now();
    filter::StepStats stats;
    stats.index = step.index;
    stats.timestamp = step.timestamp;
    if (!step.has_odometry) stats.flags |= filter::StepStats::kNoOdometry;
    const Pose2 odometry = step.has_odometry ? step.odometry : last_odometry_;

    try {
        if (!started_) {
            const mrpt::poses::CPosePDFGaussian x0(
                mrpt::poses::CPose2D(odometry.x, odometry.y, odometry.theta));
            builder_->initialize(mrpt::maps::CSimpleMap(), &x0);
            last_odometry_ = anchor_odometry_ = odometry;
            started_ = true;
        }
        auto& pdf = builder_->mapPDF;
        const std::size_t length_before =
            pdf.m_particles.empty() ? 0 : pdf.m_particles[0].d->robotPath.size();

        if (!step.scan.hasValidBeam()) {
            // Nothing to weigh or insert: keep the increment for the next call.
            stats.flags |= filter::StepStats::kEmptyScan;
        } else {
            const Pose2 u = odometry.ominus(last_odometry_);
            mrpt::obs::CActionRobotMovement2D act;
            act.computeFromOdometry(mrpt::poses::CPose2D(u.x, u.y, u.theta), config_.motion);
            act.timestamp = mrpt::Clock::fromDouble(step.timestamp);
            mrpt::obs::CActionCollection actions;
            actions.insert(act);
            mrpt::obs::CSensoryFrame frame;
            frame.insert(toObservation(step));
            // Without odometry the motion is unknown: update on every scan.
            builder_->options.debugForceInsertion = !step.has_odometry;
            builder_->processActionObservation(actions, frame);
            last_odometry_ = odometry;

            const std::size_t length_after =
                pdf.m_particles.empty() ? 0 : pdf.m_particles[0].d->robotPath.size();
            if (length_after > length_before) {
                ++updates_;
                anchor_odometry_ = odometry;
                const std::size_t n = pdf.particlesCount();
                // Normalised by executeOn(); the scan insertion does not touch weights.
                stats.n_eff = pdf.ESS() * static_cast<double>(n);
                if (own_resampling_ && pdf.ESS() < config_.options.PF_options.BETA) {
                    pdf.performResampling(config_.options.PF_options);
                    stats.resampled = true;
                } else if (drawsNewSetEachUpdate(config_.options.PF_options.PF_algorithm)) {
                    stats.resampled = true;
                }
            } else {
                stats.flags |= filter::StepStats::kSkipped;
            }
        }
    } catch (const std::exception& e) {
        throw RuntimeError("mrpt-rbpf: MRPT failed on step " + std::to_string(step.index) + ": " +
                           mrptMessage(e.what()));
    }
    checkMapMemory(step.index);

    const auto& path = builder_->mapPDF.m_particles[0].d->robotPath;
    steps_.push_back(
        {step.timestamp, odometry, path.empty() ? 0 : path.size() - 1, anchor_odometry_});
    stats.particles = particleCount();
    stats.best_pose = lastPose(bestIndex()).oplus(odometry.ominus(anchor_odometry_));
    stats.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

std::shared_ptr<const filter::Snapshot> MrptRbpfEngine::snapshot() const {
    auto s = std::make_shared<filter::Snapshot>();
    s->step = steps_.size();
    s->timestamp = steps_.empty() ? 0.0 : steps_.back().t;
    const auto& ps = builder_->mapPDF.m_particles;
    const std::size_t best = bestIndex();
    s->best_index = best;
    const auto grid = gridOf(best);
    if (grid) s->map = std::make_shared<const map::GridCells>(map::toGridCells(*grid));

    std::vector<Pose2> path;
    for (const auto& p : ps[best].d->robotPath) path.push_back(toPose2(p));
    s->best_path.reserve(steps_.size());
    s->odometry.reserve(steps_.size());
    for (const auto& r : steps_) {
        s->best_path.push_back({r.t, poseAt(path, r)});
        s->odometry.push_back({r.t, r.odometry});
    }

    double max_log_w = -std::numeric_limits<double>::infinity();
    for (const auto& p : ps) max_log_w = std::max(max_log_w, p.log_w);
    double sum = 0.0;
    for (const auto& p : ps) sum += std::exp(p.log_w - max_log_w);
    const Pose2 since = last_odometry_.ominus(anchor_odometry_);
    s->particles.reserve(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        filter::ParticleView v;
        v.pose = lastPose(i).oplus(since);
        v.weight = sum > 0.0 ? std::exp(ps[i].log_w - max_log_w) / sum : 0.0;
        v.ancestor = i;  // MRPT does not expose ancestry
        s->particles.push_back(v);
    }
    return s;
}

double MrptRbpfEngine::gridBytes(std::size_t i) const {
    const auto grid = gridOf(i);
    if (!grid) return 0.0;
    // With lf_cache, MRPT keeps a double per cell beside the cell (filled as scans are scored):
    // counted whole, so the figure bounds what the grids can take.
    const double per_cell = sizeof(mrpt::maps::COccupancyGridMap2D::cellType) +
                            (grid->likelihoodOptions.enableLikelihoodCache ? sizeof(double) : 0);
    return static_cast<double>(grid->getSizeX()) * grid->getSizeY() * per_cell;
}

std::size_t MrptRbpfEngine::largestGrid() const {
    std::size_t largest = 0;
    double most = -1.0;
    for (std::size_t i = 0; i < particleCount(); ++i)
        if (const double b = gridBytes(i); b > most) {
            most = b;
            largest = i;
        }
    return largest;
}

double MrptRbpfEngine::worstCaseMapBytes() const {
    if (particleCount() == 0) return 0.0;
    return std::max(memory().map_bytes_total,
                    gridBytes(largestGrid()) * static_cast<double>(particleCount()));
}

void MrptRbpfEngine::checkMapMemory(std::size_t step) const {
    if (!(config_.max_map_bytes > 0.0)) return;
    const double worst = worstCaseMapBytes();
    if (worst <= config_.max_map_bytes) return;
    const auto largest = gridOf(largestGrid());
    const std::size_t w = largest ? largest->getSizeX() : 0, h = largest ? largest->getSizeY() : 0;
    constexpr double kMb = 1024.0 * 1024.0;
    char text[480];
    std::snprintf(text, sizeof text,
                  "mrpt-rbpf: step %zu: MRPT's grids hold %.0f MB (%zu particles, one dense grid "
                  "each, the largest %zu x %zu cells); a resampling that copied the largest to "
                  "every particle would make that %.0f MB, over the limit of %.0f MB (parameter "
                  "max_map_mb; 0 is half of this machine's memory)",
                  step, memory().map_bytes_total / kMb, particleCount(), w, h, worst / kMb,
                  config_.max_map_bytes / kMb);
    throw RuntimeError(text);
}

filter::MemoryStats MrptRbpfEngine::memory() const {
    // Every MRPT particle owns a full grid (no sharing).
    double total = 0.0;
    for (std::size_t i = 0; i < particleCount(); ++i) total += gridBytes(i);
    filter::MemoryStats m;
    m.map_bytes_total = total;
    const std::size_t n = particleCount();
    m.map_bytes_per_particle = n ? total / static_cast<double>(n) : 0.0;
    return m;
}

std::unique_ptr<filter::Engine> makeMrptRbpfEngine(const filter::EngineConfig& config) {
    if (config.particles == 0) throw ConfigError("particles must be >= 1");
    return std::make_unique<MrptRbpfEngine>(makeMrptRbpfConfig(config), config.seed);
}

}  // namespace rbpf::mrpt_rbpf
