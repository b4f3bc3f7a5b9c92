#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/ThreadPool.h>
#include <rbpf/filter/ParticleSetCodec.h>
#include <rbpf/filter/RbpfEngine.h>
#include <rbpf/filter/Weights.h>
#include <rbpf/map/GridCells.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <tuple>
#include <unordered_set>

namespace rbpf::filter {

namespace {

/// The bits of a double: a total order, NaN included, for sorting.
std::uint64_t bitsOf(double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

/// For each particle, the particle whose scan insert it can take instead of its own: the first
/// (lowest index) of those with the same map content and the same pose (bit for bit), itself
/// when it is the first. Resampling's copies are such particles: inserting the same scan at the
/// same pose into the same cells gives the same cells.
std::vector<std::size_t> insertSources(const std::vector<Particle>& particles) {
    const auto key = [&](std::size_t i) {
        const Particle& p = particles[i];
        return std::make_tuple(p.map.contentId(), bitsOf(p.pose.x), bitsOf(p.pose.y),
                               bitsOf(p.pose.theta));
    };
    std::vector<std::size_t> order(particles.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::make_tuple(key(a), a) < std::make_tuple(key(b), b);
    });
    std::vector<std::size_t> source(particles.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        source[i] = k > 0 && key(order[k - 1]) == key(i) ? source[order[k - 1]] : i;
    }
    return source;
}

}  // namespace

RbpfEngine::RbpfEngine(const RbpfParams& params, std::size_t particles, std::uint64_t seed,
                       std::unique_ptr<Proposal> proposal, std::unique_ptr<Resampler> resampler)
    : params_(params),
      n_(particles),
      seed_(seed),
      proposal_(std::move(proposal)),
      resampler_(std::move(resampler)),
      motion_(params.motion),
      observation_(params.likelihood, params.resolution),
      trigger_(params.linear_update, params.angular_update) {
    if (n_ == 0) throw ConfigError("particles must be >= 1");
    if (!proposal_ || !resampler_)
        throw RuntimeError("RbpfEngine needs a proposal and a resampler");
    particles_.assign(n_, Particle(params_.resolution, params_.max_map_extent));
    const unsigned threads = ThreadPool::resolve(static_cast<unsigned>(params_.threads));
    if (threads > 1 && n_ > 1)
        pool_ =
            std::make_unique<ThreadPool>(static_cast<unsigned>(std::min<std::size_t>(threads, n_)));
}

RbpfEngine::~RbpfEngine() = default;

double RbpfEngine::usableRange(const io::Scan& scan) const {
    // The smallest positive of: our parameter, the source's usable range, the sensor's range.
    double usable = 0.0;
    for (const double r : {params_.max_usable_range, static_cast<double>(scan.max_usable_range),
                           static_cast<double>(scan.max_range)})
        if (r > 0.0) usable = usable > 0.0 ? std::min(usable, r) : r;
    return usable;
}

void RbpfEngine::forEachParticle(const std::function<void(std::size_t)>& fn) {
    forEachIndex(n_, fn);
}

void RbpfEngine::forEachIndex(std::size_t n, const std::function<void(std::size_t)>& fn) {
    // Every particle's work depends only on its own state and random stream: the results are
    // the same for any thread count and any order.
    if (!pool_) {
        for (std::size_t i = 0; i < n; ++i) fn(i);
        return;
    }
    pool_->forEach(n, fn);
}

Pose2 RbpfEngine::displayPose(std::size_t i) const {
    const Particle& p = particles_[i];
    return p.tracked ? p.track : p.pose.oplus(partial_);
}

void RbpfEngine::appendPaths(double t) {
    for (std::size_t i = 0; i < n_; ++i) {
        Particle& p = particles_[i];
        p.path = std::make_shared<const PathNode>(TimedPose{t, displayPose(i)}, p.path);
    }
}

std::size_t RbpfEngine::pickBest(std::size_t reference) const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < n_; ++i) {
        const double a = particles_[i].log_weight, b = particles_[best].log_weight;
        if (a > b || (a == b && particles_[i].ancestor == reference &&
                      particles_[best].ancestor != reference))
            best = i;
    }
    return best;
}

void RbpfEngine::insertScan(const io::Step& step) {
    const io::Scan& s = step.scan;
    const double usable = usableRange(s);
    // The scan goes into one particle of each group with the same map and pose; the others of
    // the group take its map (its cells, sharing its tiles) instead of repeating the insert.
    const std::vector<std::size_t> source = insertSources(particles_);
    std::vector<std::size_t> inserting;
    inserting.reserve(n_);
    for (std::size_t i = 0; i < n_; ++i)
        if (source[i] == i) inserting.push_back(i);
    forEachIndex(inserting.size(), [&](std::size_t k) {
        Particle& p = particles_[inserting[k]];
        p.map.insertScan(p.pose, s.sensor_pose, s.ranges, s.valid, s.angle_min, s.angle_increment,
                         usable, s.max_range, params_.occupancy);
    });
    for (std::size_t i = 0; i < n_; ++i)
        if (source[i] != i) particles_[i].map = particles_[source[i]].map;
}

void RbpfEngine::initialise(const io::Step& step, StepStats& stats) {
    const Pose2 start = step.has_odometry ? step.odometry : Pose2{};
    Particle& first = particles_[0];
    first.pose = first.prev_pose = start;
    const io::Scan& s = step.scan;
    first.map.insertScan(start, s.sensor_pose, s.ranges, s.valid, s.angle_min, s.angle_increment,
                         usableRange(s), s.max_range, params_.occupancy);
    // Every particle starts from the same map: they share its tiles.
    for (std::size_t i = 1; i < n_; ++i) particles_[i] = first;
    for (std::size_t i = 0; i < n_; ++i) particles_[i].ancestor = i;
    if (!s.hasValidBeam()) stats.flags |= StepStats::kEmptyScan;
    started_ = true;
}

StepContext RbpfEngine::context(const io::Step& step, const Pose2& u,
                                const ScanPoints& points) const {
    StepContext ctx;
    ctx.k = updates_;
    ctx.step_index = step.index;
    ctx.u = u;
    ctx.step = &step;
    ctx.points = &points;
    ctx.motion = &motion_;
    ctx.observation = &observation_;
    ctx.seed = seed_;
    return ctx;
}

void RbpfEngine::follow(const io::Step& step, const Pose2& inc, bool with_scan) {
    const bool refine = with_scan && proposal_->refines();
    const bool any_tracked = std::any_of(particles_.begin(), particles_.end(),
                                         [](const Particle& p) { return p.tracked; });
    if (!refine && !any_tracked) return;  // every pose is pose (+) partial_ (displayPose)
    const ScanPoints points =
        refine ? observation_.prepare(step.scan, usableRange(step.scan)) : ScanPoints{};
    const StepContext ctx = context(step, partial_, points);
    forEachParticle([&](std::size_t i) {
        Particle& p = particles_[i];
        Pose2 x = p.tracked ? p.track.oplus(inc) : p.pose.oplus(partial_);
        const bool refined = refine && proposal_->refine(ctx, p, x);
        if (refined || p.tracked) {
            p.track = x;
            p.tracked = true;
        }
    });
}

void RbpfEngine::temper(const std::vector<double>& prev_log_w, StepStats& stats) {
    // The increments the proposal added, raised to gamma (Weights.h cessTemperingExponent).
    std::vector<double> inc(n_);
    for (std::size_t i = 0; i < n_; ++i) inc[i] = particles_[i].log_weight - prev_log_w[i];
    const double gamma = cessTemperingExponent(prev_log_w, inc, params_.temper_cess);
    for (std::size_t i = 0; i < n_; ++i)
        if (std::isfinite(inc[i])) particles_[i].log_weight = prev_log_w[i] + gamma * inc[i];
    stats.tempering = gamma;
}

void RbpfEngine::update(const io::Step& step, const Pose2& u, StepStats& stats) {
    ++updates_;
    const ScanPoints points = observation_.prepare(step.scan, usableRange(step.scan));
    const StepContext ctx = context(step, u, points);

    for (std::size_t i = 0; i < n_; ++i) {
        Particle& p = particles_[i];
        p.prev_pose = p.pose;
        p.info = ProposalInfo{};
        p.ancestor = i;
        p.origin = ParticleOrigin::Proposal;
        p.weight_class = WeightClass::None;
    }
    std::vector<double> prev_log_w(n_);
    for (std::size_t i = 0; i < n_; ++i) prev_log_w[i] = particles_[i].log_weight;
    proposal_->beginStep(ctx);
    forEachParticle([&](std::size_t i) {
        Random rng = Random::stream(seed_, updates_, i);
        proposal_->propose(ctx, particles_[i], rng);
    });
    proposal_->endStep(ctx, particles_, stats);
    if (particles_.size() != n_) throw RuntimeError("the proposal changed the particle count");
    for (const auto& p : particles_) stats.match_failures += p.info.match_failed ? 1 : 0;

    if (params_.temper_cess > 0.0) temper(prev_log_w, stats);

    std::vector<double> log_w(n_);
    for (std::size_t i = 0; i < n_; ++i) log_w[i] = particles_[i].log_weight;
    double n_eff = 0.0;
    const std::vector<double> w = normaliseLogWeights(log_w, n_eff);
    stats.n_eff = n_eff;
    const std::size_t pre_best =
        static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());

    Random rng = Random::stream(seed_, updates_, ~std::uint64_t{0});
    resampler_->resample(ctx, particles_, w, n_eff, rng, stats);
    if (particles_.size() != n_) throw RuntimeError("the resampler changed the particle count");

    // Keep log-weights near 0 (only differences matter), and non-finite ones at the bottom.
    double l_max = -std::numeric_limits<double>::infinity();
    for (const auto& p : particles_)
        if (std::isfinite(p.log_weight)) l_max = std::max(l_max, p.log_weight);
    if (std::isfinite(l_max))
        for (auto& p : particles_) p.log_weight -= l_max;
    for (auto& p : particles_) p.tracked = false;  // x_t is the pose now

    // ALGORITHM.md section 8: the map update comes last, once every final pose is known.
    insertScan(step);
    best_ = pickBest(pre_best);
}

StepStats RbpfEngine::process(const io::Step& step) {
    const auto t0 = std::chrono::steady_clock::now();
    StepStats stats;
    stats.index = step.index;
    stats.timestamp = step.timestamp;
    stats.particles = n_;
    if (!step.has_odometry) stats.flags |= StepStats::kNoOdometry;

    if (!started_) {
        initialise(step, stats);
        last_odometry_ = update_odometry_ = step.has_odometry ? step.odometry : Pose2{};
    } else {
        Pose2 inc;  // odometry since the previous Step
        if (step.has_odometry) {
            inc = step.odometry.ominus(last_odometry_);
            trigger_.add(inc);
            last_odometry_ = step.odometry;
        }
        partial_ = last_odometry_.ominus(update_odometry_);
        const bool empty = !step.scan.hasValidBeam();
        // Without odometry the motion is unknown: update on every scan.
        const bool moved = !step.has_odometry || trigger_.due();
        if (empty || !moved) {
            stats.flags |= empty ? StepStats::kEmptyScan : StepStats::kSkipped;
            follow(step, inc, !empty);
        } else {
            const Pose2 u = partial_;
            partial_ = Pose2{};
            update(step, u, stats);
            update_odometry_ = last_odometry_;
            trigger_.reset();
        }
        if (stats.flags & (StepStats::kEmptyScan | StepStats::kSkipped)) {
            for (std::size_t i = 0; i < n_; ++i) particles_[i].ancestor = i;
            best_ = pickBest(best_);
        }
    }

    appendPaths(step.timestamp);
    odometry_path_.push_back({step.timestamp, last_odometry_});
    ++steps_;
    last_timestamp_ = step.timestamp;

    std::unordered_set<std::size_t> ancestors;
    for (const auto& p : particles_) ancestors.insert(p.ancestor);
    stats.distinct_ancestors = ancestors.size();
    stats.best_pose = displayPose(best_);
    stats.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

std::shared_ptr<const Snapshot> RbpfEngine::snapshot() const {
    auto s = buildSnapshot();
    s->map = std::make_shared<const map::GridCells>(s->grid->toCells());
    return s;
}

std::shared_ptr<const Snapshot> RbpfEngine::viewSnapshot() const { return buildSnapshot(); }

std::shared_ptr<Snapshot> RbpfEngine::buildSnapshot() const {
    auto s = std::make_shared<Snapshot>();
    s->step = steps_;
    s->timestamp = last_timestamp_;
    s->best_index = best_;
    s->grid = std::make_shared<const map::TiledGrid>(particles_[best_].map);
    s->best_path = PathNode::toVector(particles_[best_].path);
    std::vector<double> log_w(n_);
    for (std::size_t i = 0; i < n_; ++i) log_w[i] = particles_[i].log_weight;
    double n_eff = 0.0;
    const std::vector<double> w = normaliseLogWeights(log_w, n_eff);
    s->particles.reserve(n_);
    for (std::size_t i = 0; i < n_; ++i) {
        const Particle& p = particles_[i];
        ParticleView v;
        v.pose = displayPose(i);
        v.weight = w[i];
        v.ancestor = p.ancestor;
        v.origin = p.origin;
        v.weight_class = p.weight_class;
        ProposalView& q = v.proposal;
        q.alpha = p.info.alpha;
        q.match_quality = p.info.match_quality;
        q.match_failed = p.info.match_failed;
        q.has_match = p.info.has_match;
        q.match = p.info.match;
        q.region_linear = p.info.region_linear;
        q.region_angular = p.info.region_angular;
        q.has_gaussian = p.info.has_gaussian;
        q.mean = p.info.mean;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                q.cov[static_cast<std::size_t>(3 * r + c)] = p.info.cov(r, c);
        s->particles.push_back(v);
    }
    s->odometry = odometry_path_;
    return s;
}

// Particles copy cheaply (shared map tiles and path nodes), so a checkpoint costs little.
struct RbpfEngine::SavedState : EngineState {
    std::size_t n = 0;
    std::vector<Particle> particles;
    bool started = false;
    std::size_t steps = 0, updates = 0, best = 0;
    double last_timestamp = 0.0;
    Pose2 last_odometry, update_odometry, partial;
    UpdateTrigger trigger;
    std::vector<TimedPose> odometry_path;
};

std::shared_ptr<const EngineState> RbpfEngine::saveState() const {
    auto s = std::make_shared<SavedState>();
    s->n = n_;
    s->particles = particles_;
    s->started = started_;
    s->steps = steps_;
    s->updates = updates_;
    s->best = best_;
    s->last_timestamp = last_timestamp_;
    s->last_odometry = last_odometry_;
    s->update_odometry = update_odometry_;
    s->partial = partial_;
    s->trigger = trigger_;
    s->odometry_path = odometry_path_;
    return s;
}

void RbpfEngine::restoreState(const EngineState& state) {
    const auto* s = dynamic_cast<const SavedState*>(&state);
    if (!s) throw RuntimeError("restoreState: the state was not saved by an RbpfEngine");
    if (s->n != n_) throw RuntimeError("restoreState: the state has another particle count");
    particles_ = s->particles;
    started_ = s->started;
    steps_ = s->steps;
    updates_ = s->updates;
    best_ = s->best;
    last_timestamp_ = s->last_timestamp;
    last_odometry_ = s->last_odometry;
    update_odometry_ = s->update_odometry;
    partial_ = s->partial;
    trigger_ = s->trigger;
    odometry_path_ = s->odometry_path;
}

namespace {

constexpr std::uint32_t kStateTag = 0x45504252;  // "RBPE"
constexpr std::uint32_t kStateVersion = 1;

}  // namespace

void RbpfEngine::writeState(BinaryWriter& out) const {
    out.u32(kStateTag);
    out.u32(kStateVersion);
    out.u64(n_);
    out.u64(seed_);
    out.boolean(started_);
    out.u64(steps_);
    out.u64(updates_);
    out.u64(best_);
    out.f64(last_timestamp_);
    writePose(out, last_odometry_);
    writePose(out, update_odometry_);
    writePose(out, partial_);
    out.f64(trigger_.travelled());
    out.f64(trigger_.turned());
    out.u64(odometry_path_.size());
    for (const auto& p : odometry_path_) {
        out.f64(p.t);
        writePose(out, p.pose);
    }
    writeParticles(out, particles_);
}

void RbpfEngine::readState(BinaryReader& in) {
    if (in.u32() != kStateTag) in.fail("no state of this filter here");
    if (const std::uint32_t v = in.u32(); v != kStateVersion)
        in.fail("filter state version " + std::to_string(v) + ", this rbpf reads version " +
                std::to_string(kStateVersion));
    if (const std::uint64_t n = in.u64(); n != n_)
        in.fail("a state of " + std::to_string(n) + " particles for a filter of " +
                std::to_string(n_));
    if (const std::uint64_t seed = in.u64(); seed != seed_)
        in.fail("a state of seed " + std::to_string(seed) + " for a filter of seed " +
                std::to_string(seed_));
    const bool started = in.boolean();
    const std::size_t steps = in.u64(), updates = in.u64(), best = in.u64();
    if (best >= n_) in.fail("a best particle beyond the particles");
    const double last_timestamp = in.f64();
    if (!std::isfinite(last_timestamp)) in.fail("a time that is not finite");
    const Pose2 last_odometry = readFilterPose(in), update_odometry = readFilterPose(in),
                partial = readFilterPose(in);
    const double travelled = in.f64(), turned = in.f64();
    if (!(travelled >= 0.0) || !(turned >= 0.0) || !std::isfinite(travelled + turned))
        in.fail("motion since the last update that is not a distance");
    std::vector<TimedPose> odometry_path(in.count(4 * 8));
    for (auto& p : odometry_path) {
        p.t = in.f64();
        p.pose = readFilterPose(in);
    }
    std::vector<Particle> particles = readParticles(in);
    if (particles.size() != n_) in.fail("the particle set does not hold the filter's particles");
    for (const Particle& p : particles) {
        if (p.map.resolution() != params_.resolution || p.map.maxExtent() != params_.max_map_extent)
            in.fail("a map of resolution " + std::to_string(p.map.resolution()) +
                    " m for a filter "
                    "of " +
                    std::to_string(params_.resolution) + " m");
        // The index grows with two tiles of slack on each side (TiledGrid::reserveTiles).
        const auto layout = p.map.layout();
        const double span = map::TiledGrid::kTileSize * params_.resolution *
                            static_cast<double>(std::max(layout.ntx, layout.nty));
        if (params_.max_map_extent > 0.0 &&
            span > params_.max_map_extent + 4.0 * map::TiledGrid::kTileSize * params_.resolution)
            in.fail("a map index wider than max_map_extent");
    }
    // Read in full before anything changes: a corrupt state leaves this engine as it was.
    started_ = started;
    steps_ = steps;
    updates_ = updates;
    best_ = best;
    last_timestamp_ = last_timestamp;
    last_odometry_ = last_odometry;
    update_odometry_ = update_odometry;
    partial_ = partial;
    trigger_.setSums(travelled, turned);
    odometry_path_ = std::move(odometry_path);
    particles_ = std::move(particles);
}

MemoryStats RbpfEngine::memory() const {
    std::vector<const map::TiledGrid*> grids;
    grids.reserve(n_);
    for (const auto& p : particles_) grids.push_back(&p.map);
    MemoryStats m;
    m.map_bytes_total = static_cast<double>(map::TiledGrid::sharedBytes(grids));
    m.map_bytes_per_particle = m.map_bytes_total / static_cast<double>(n_);
    return m;
}

}  // namespace rbpf::filter
