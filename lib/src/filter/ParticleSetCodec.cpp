#include <rbpf/filter/ParticleSetCodec.h>

#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

namespace rbpf::filter {

namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "tiles are stored as little-endian int16 cells, copied as they are in memory");

constexpr std::uint32_t kTag = 0x54455350;  // "PSET"
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kTileBytes = sizeof(map::TiledGrid::Tile::cells);
constexpr std::size_t kNodeBytes = 5 * 8;
constexpr std::size_t kMinParticleBytes = 200;  // poses, weight, grid header, proposal report
/// Tile coordinates a grid's index may start at or span: cells stay far inside int (2^25 x 32).
constexpr int kMaxTileCoordinate = 1 << 20;
constexpr double kMaxCoordinate = 1e6;  // m

void writeInfo(BinaryWriter& out, const ProposalInfo& q) {
    out.f64(q.alpha);
    out.f64(q.match_quality);
    out.boolean(q.match_failed);
    out.boolean(q.has_match);
    writePose(out, q.match);
    out.f64(q.region_linear);
    out.f64(q.region_angular);
    out.boolean(q.has_gaussian);
    writePose(out, q.mean);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.f64(q.cov(r, c));
    out.f64(q.log_target);
}

ProposalInfo readInfo(BinaryReader& in) {
    ProposalInfo q;
    q.alpha = in.f64();
    q.match_quality = in.f64();
    q.match_failed = in.boolean();
    q.has_match = in.boolean();
    q.match = readPose(in);
    q.region_linear = in.f64();
    q.region_angular = in.f64();
    q.has_gaussian = in.boolean();
    q.mean = readPose(in);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) q.cov(r, c) = in.f64();
    q.log_target = in.f64();
    return q;
}

/// Ids (1-based; 0: none) of the tiles and path nodes of a particle set, each once.
struct SharedParts {
    std::unordered_map<const map::TiledGrid::Tile*, std::uint64_t> tile_ids;
    std::vector<const map::TiledGrid::Tile*> tiles;
    std::unordered_map<const PathNode*, std::uint64_t> node_ids;
    std::vector<const PathNode*> nodes;  ///< every parent before its children

    void addPath(const PathNode* tail) {
        std::vector<const PathNode*> unseen;
        for (const PathNode* n = tail; n && !node_ids.count(n); n = n->parent().get())
            unseen.push_back(n);
        for (auto it = unseen.rbegin(); it != unseen.rend(); ++it) {
            nodes.push_back(*it);
            node_ids[*it] = nodes.size();
        }
    }
    void addTiles(const map::TiledGrid& grid) {
        for (const auto& t : grid.tiles())
            if (t && tile_ids.emplace(t.get(), tiles.size() + 1).second) tiles.push_back(t.get());
    }
};

}  // namespace

void writePose(BinaryWriter& out, const Pose2& p) {
    out.f64(p.x);
    out.f64(p.y);
    out.f64(p.theta);
}

Pose2 readPose(BinaryReader& in) {
    Pose2 p;
    p.x = in.f64();
    p.y = in.f64();
    p.theta = in.f64();
    return p;
}

Pose2 readFilterPose(BinaryReader& in) {
    const Pose2 p = readPose(in);
    if (!(std::fabs(p.x) <= kMaxCoordinate) || !(std::fabs(p.y) <= kMaxCoordinate) ||
        !std::isfinite(p.theta))
        in.fail("a pose beyond any map or not finite");
    return p;
}

void writeParticles(BinaryWriter& out, const std::vector<Particle>& particles) {
    SharedParts parts;
    for (const Particle& p : particles) {
        parts.addTiles(p.map);
        parts.addPath(p.path.get());
    }
    out.u32(kTag);
    out.u32(kVersion);
    out.u64(parts.tiles.size());
    for (const auto* t : parts.tiles) out.bytes(t->cells.data(), kTileBytes);
    out.u64(parts.nodes.size());
    for (const PathNode* n : parts.nodes) {
        out.f64(n->pose().t);
        writePose(out, n->pose().pose);
        out.u64(n->parent() ? parts.node_ids.at(n->parent().get()) : 0);
    }
    out.u64(particles.size());
    for (const Particle& p : particles) {
        writePose(out, p.pose);
        writePose(out, p.prev_pose);
        out.f64(p.log_weight);
        out.f64(p.map.resolution());
        out.f64(p.map.maxExtent());
        const auto layout = p.map.layout();
        out.i32(layout.tx0);
        out.i32(layout.ty0);
        out.i32(layout.ntx);
        out.i32(layout.nty);
        out.u64(p.map.tiles().size());
        for (const auto& t : p.map.tiles())
            out.u32(t ? static_cast<std::uint32_t>(parts.tile_ids.at(t.get())) : 0u);
        out.u64(p.path ? parts.node_ids.at(p.path.get()) : 0);
        out.u64(p.ancestor);
        out.u8(static_cast<std::uint8_t>(p.origin));
        out.u8(static_cast<std::uint8_t>(p.weight_class));
        writeInfo(out, p.info);
        out.boolean(p.tracked);
        writePose(out, p.track);
    }
}

std::vector<Particle> readParticles(BinaryReader& in) {
    if (in.u32() != kTag) in.fail("no particle set here");
    if (const std::uint32_t v = in.u32(); v != kVersion)
        in.fail("particle set version " + std::to_string(v) + ", this rbpf reads version " +
                std::to_string(kVersion));
    std::vector<std::shared_ptr<const map::TiledGrid::Tile>> tiles(in.count(kTileBytes));
    for (auto& t : tiles) {
        auto tile = std::make_shared<map::TiledGrid::Tile>();
        in.bytes(tile->cells.data(), kTileBytes);
        tile->rebuildOccupied();
        t = std::move(tile);
    }
    std::vector<std::shared_ptr<const PathNode>> nodes(in.count(kNodeBytes));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        TimedPose pose;
        pose.t = in.f64();
        pose.pose = readFilterPose(in);
        const std::uint64_t parent = in.u64();
        if (parent > i) in.fail("a path node's parent comes after it");
        nodes[i] = std::make_shared<const PathNode>(pose, parent ? nodes[parent - 1] : nullptr);
    }
    std::vector<Particle> particles(in.count(kMinParticleBytes));
    for (Particle& p : particles) {
        p.pose = readFilterPose(in);
        p.prev_pose = readFilterPose(in);
        p.log_weight = in.f64();
        if (std::isnan(p.log_weight) || p.log_weight == std::numeric_limits<double>::infinity())
            in.fail("a log-weight of " + std::to_string(p.log_weight));
        const double resolution = in.f64();
        const double max_extent = in.f64();
        if (!(resolution > 0.0) || !std::isfinite(resolution) || std::isnan(max_extent))
            in.fail("a map resolution of " + std::to_string(resolution) + " m");
        map::TiledGrid::Layout layout;
        layout.tx0 = in.i32();
        layout.ty0 = in.i32();
        layout.ntx = in.i32();
        layout.nty = in.i32();
        std::vector<std::shared_ptr<const map::TiledGrid::Tile>> slots(in.count(4));
        const auto outside = [](int v) {
            return v < -kMaxTileCoordinate || v > kMaxTileCoordinate;
        };
        if (outside(layout.tx0) || outside(layout.ty0) || outside(layout.ntx) ||
            outside(layout.nty))
            in.fail("a map index at tile " + std::to_string(layout.tx0) + ", " +
                    std::to_string(layout.ty0) + " is beyond any map");
        if (layout.ntx < 0 || layout.nty < 0 ||
            slots.size() !=
                static_cast<std::size_t>(layout.ntx) * static_cast<std::size_t>(layout.nty))
            in.fail("a map index of " + std::to_string(layout.ntx) + " x " +
                    std::to_string(layout.nty) + " tiles holds " + std::to_string(slots.size()));
        for (auto& slot : slots) {
            const std::uint32_t id = in.u32();
            if (id > tiles.size()) in.fail("a map tile index beyond the tiles stored");
            if (id) slot = tiles[id - 1];
        }
        p.map = map::TiledGrid::fromTiles(resolution, max_extent, layout, std::move(slots));
        const std::uint64_t node = in.u64();
        if (node > nodes.size()) in.fail("a path index beyond the nodes stored");
        p.path = node ? nodes[node - 1] : nullptr;
        p.ancestor = static_cast<std::size_t>(in.u64());
        if (p.ancestor >= particles.size()) in.fail("an ancestor index beyond the particles");
        const std::uint8_t origin = in.u8();
        if (origin > static_cast<std::uint8_t>(ParticleOrigin::Move))
            in.fail("a particle origin of " + std::to_string(origin));
        p.origin = static_cast<ParticleOrigin>(origin);
        const std::uint8_t weight_class = in.u8();
        if (weight_class > static_cast<std::uint8_t>(WeightClass::Low))
            in.fail("a weight class of " + std::to_string(weight_class));
        p.weight_class = static_cast<WeightClass>(weight_class);
        p.info = readInfo(in);
        p.tracked = in.boolean();
        p.track = readFilterPose(in);
    }
    return particles;  // `tiles` and `nodes` let go: the particles alone share them now
}

}  // namespace rbpf::filter
