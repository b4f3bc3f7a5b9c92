#include <rbpf/sim/WorldGenerator.h>

#include <rbpf/core/Errors.h>
#include <rbpf/filter/Random.h>

#include <algorithm>
#include <cmath>
#include <deque>

namespace rbpf::sim {

WorldGenParams worldPreset(const std::string& name, const std::string& option) {
    WorldGenParams p;
    if (name == "lab") {
        p.size_x = 6.0;
        p.size_y = 3.2;
        p.max_room = 100.0;  // one room
        p.islands = 1;
        p.clutter = 4;
        p.clutter_max = 0.6;
    } else if (name == "corridor") {
        p.size_x = 12.0;
        p.size_y = 2.0;
        p.max_room = 100.0;
        p.extra_door_probability = 0.0;
    } else if (name == "office") {
        p.size_x = 24.0;
        p.size_y = 16.0;
        p.max_room = 6.0;
        p.islands = 1;
        p.clutter = 20;
    } else if (name == "building") {
        p.size_x = 60.0;
        p.size_y = 40.0;
        p.min_room = 3.5;
        p.max_room = 8.0;
        p.islands = 3;
        p.clutter = 80;
    } else {
        std::string known;
        for (const auto& n : worldPresetNames()) known += (known.empty() ? "" : ", ") + n;
        throw ConfigError("option " + option + ": '" + name + "' is not a preset (" + known +
                          ") nor an existing image, map YAML or "
                          ".gridmap file");
    }
    return p;
}

std::vector<std::string> worldPresetNames() { return {"lab", "corridor", "office", "building"}; }

namespace {

struct Rect {
    double x0, y0, x1, y1;
    double w() const { return x1 - x0; }
    double h() const { return y1 - y0; }
};

/// A gap in a wall: the wall runs along y when `vertical`; `at` is the wall's centre line,
/// [a0, a1] the gap along the wall.
struct Door {
    bool vertical;
    double at, a0, a1;
};

class Generator {
   public:
    Generator(const WorldGenParams& p, std::uint64_t seed)
        : p_(p),
          rng_(filter::Random::stream(seed, 0x776f726c64ULL, 0)),
          world_(static_cast<int>(std::lround(p.size_x / p.resolution)),
                 static_cast<int>(std::lround(p.size_y / p.resolution)), p.resolution) {}

    World run() {
        const double t = p_.wall_thickness;
        world_.fillBox(0, 0, p_.size_x, p_.size_y, true);
        const Rect inner{t, t, p_.size_x - t, p_.size_y - t};
        world_.fillBox(inner.x0, inner.y0, inner.x1, inner.y1, false);
        split(inner);
        placeIslands();
        placeClutter();
        return std::move(world_);
    }

   private:
    /// True when a wall across `r` at coordinate `s` (vertical: x = s) with half-width `half`
    /// would run into a door on r's boundary.
    bool blocked(const Rect& r, bool vertical, double s, double half) const {
        const double t = p_.wall_thickness, margin = 0.1;
        for (const Door& d : doors_) {
            if (d.vertical == vertical) continue;  // a parallel wall cannot meet this one
            const double lo = vertical ? r.y0 - t : r.x0 - t;
            const double hi = vertical ? r.y1 + t : r.x1 + t;
            if (d.at < lo || d.at > hi) continue;
            if (d.a1 > s - half - margin && d.a0 < s + half + margin) return true;
        }
        return false;
    }

    /// A wall box across `r` (vertical: along y at x in [c0, c1]).
    void wall(const Rect& r, bool vertical, double c0, double c1) {
        if (vertical)
            world_.fillBox(c0, r.y0, c1, r.y1, true);
        else
            world_.fillBox(r.x0, c0, r.x1, c1, true);
    }

    /// Carves a door of width door_width centred at `pos` along the wall [c0, c1].
    void door(bool vertical, double c0, double c1, double pos) {
        const double half = 0.5 * p_.door_width, eps = 0.5 * p_.resolution;
        if (vertical)
            world_.fillBox(c0 - eps, pos - half, c1 + eps, pos + half, false);
        else
            world_.fillBox(pos - half, c0 - eps, pos + half, c1 + eps, false);
        doors_.push_back({vertical, 0.5 * (c0 + c1), pos - half, pos + half});
        keys_.push_back(vertical ? std::pair{0.5 * (c0 + c1), pos}
                                 : std::pair{pos, 0.5 * (c0 + c1)});
    }

    /// Door positions along [a0, a1]: one random, maybe a second one far from it.
    void randomDoors(bool vertical, double c0, double c1, double a0, double a1) {
        const double lo = a0 + 0.5 * p_.door_width + p_.wall_thickness;
        const double hi = a1 - 0.5 * p_.door_width - p_.wall_thickness;
        if (hi < lo) return;
        const double first = rng_.uniform(lo, hi);
        door(vertical, c0, c1, first);
        if (rng_.uniform() < p_.extra_door_probability) {
            const double second = rng_.uniform(lo, hi);
            if (std::abs(second - first) > 2.5 * p_.door_width) door(vertical, c0, c1, second);
        }
    }

    void split(const Rect& r) {
        const double t = p_.wall_thickness;
        const bool vertical = r.w() >= r.h();  // split the longer side
        const double side = vertical ? r.w() : r.h();
        const double span = vertical ? r.h() : r.w();
        const double base = vertical ? r.x0 : r.y0;
        if (side <= p_.max_room && span <= p_.max_room) return leaf(r);
        const bool corridor =
            span >= p_.corridor_min_span && side >= 2 * p_.min_room + p_.corridor_width + 2 * t;
        const double half = corridor ? 0.5 * p_.corridor_width + t : 0.5 * t;
        const double lo = base + p_.min_room + half, hi = base + side - p_.min_room - half;
        if (hi <= lo) return leaf(r);
        double s = 0.0;
        bool found = false;
        for (int attempt = 0; attempt < 30 && !found; ++attempt) {
            // Corridors prefer the middle third; rooms anywhere in range.
            s = corridor
                    ? rng_.uniform(std::max(lo, base + side / 3), std::min(hi, base + 2 * side / 3))
                    : rng_.uniform(lo, hi);
            found = !blocked(r, vertical, s, half);
        }
        if (!found) return leaf(r);
        const double a0 = vertical ? r.y0 : r.x0, a1 = vertical ? r.y1 : r.x1;
        Rect first = r, second = r;
        (vertical ? first.x1 : first.y1) = s - half;
        (vertical ? second.x0 : second.y0) = s + half;
        if (!corridor) {
            wall(r, vertical, s - half, s + half);
            randomDoors(vertical, s - half, s + half, a0, a1);
        } else {
            const double cw = 0.5 * p_.corridor_width;
            for (const double c0 : {s - cw - t, s + cw}) {
                wall(r, vertical, c0, c0 + t);
                // Doors along the corridor at about the spacing, jittered, at least one.
                const double usable = a1 - a0 - p_.door_width - 2 * t;
                const int n = std::max(1, static_cast<int>(usable / p_.corridor_door_spacing));
                for (int k = 0; k < n; ++k) {
                    const double cell = usable / n;
                    const double pos =
                        a0 + t + 0.5 * p_.door_width + cell * (k + rng_.uniform(0.2, 0.8));
                    door(vertical, c0, c0 + t, pos);
                }
            }
            keys_.push_back(vertical ? std::pair{s, 0.5 * (a0 + a1)}
                                     : std::pair{0.5 * (a0 + a1), s});
        }
        split(first);
        split(second);
    }

    void leaf(const Rect& r) {
        rooms_.push_back(r);
        keys_.push_back({0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)});
    }

    void placeIslands() {
        std::vector<Rect> big;
        const double need = 2 * (2 * p_.robot_clearance + 0.3);
        for (const Rect& r : rooms_)
            if (r.w() >= p_.island_size_x + need && r.h() >= p_.island_size_y + need)
                big.push_back(r);
        std::stable_sort(big.begin(), big.end(), [](const Rect& a, const Rect& b) {
            return a.w() * a.h() > b.w() * b.h();
        });
        for (int i = 0; i < p_.islands && i < static_cast<int>(big.size()); ++i) {
            const Rect& r = big[static_cast<std::size_t>(i)];
            const double cx = 0.5 * (r.x0 + r.x1), cy = 0.5 * (r.y0 + r.y1);
            world_.fillBox(cx - 0.5 * p_.island_size_x, cy - 0.5 * p_.island_size_y,
                           cx + 0.5 * p_.island_size_x, cy + 0.5 * p_.island_size_y, true);
            // The room's key point moves beside the island, where the robot can stand.
            for (auto& k : keys_)
                if (k.first == cx && k.second == cy)
                    k.second = 0.5 * (r.y0 + (cy - 0.5 * p_.island_size_y));
        }
    }

    /// Cells reachable from the first key point with clearance >= robot_clearance.
    bool keysConnected() const {
        const std::vector<float> clear = clearanceMap(world_);
        const float need = static_cast<float>(p_.robot_clearance);
        std::vector<std::uint8_t> seen(clear.size(), 0);
        std::deque<std::pair<int, int>> queue;
        const auto push = [&](int cx, int cy) {
            if (!world_.inside(cx, cy)) return;
            const std::size_t i = world_.index(cx, cy);
            if (seen[i] || clear[i] < need) return;
            seen[i] = 1;
            queue.emplace_back(cx, cy);
        };
        if (keys_.empty()) return true;
        push(world_.cellX(keys_[0].first), world_.cellY(keys_[0].second));
        while (!queue.empty()) {
            const auto [cx, cy] = queue.front();
            queue.pop_front();
            push(cx + 1, cy);
            push(cx - 1, cy);
            push(cx, cy + 1);
            push(cx, cy - 1);
        }
        for (const auto& [x, y] : keys_) {
            const int cx = world_.cellX(x), cy = world_.cellY(y);
            if (!world_.inside(cx, cy) || !seen[world_.index(cx, cy)]) return false;
        }
        return true;
    }

    void placeClutter() {
        if (p_.clutter <= 0 || rooms_.empty()) return;
        if (!keysConnected()) return;  // a world too tight for the robot: leave it uncluttered
        for (int k = 0; k < p_.clutter; ++k) {
            const Rect& r = rooms_[static_cast<std::size_t>(
                rng_.below(static_cast<std::uint64_t>(rooms_.size())))];
            const double sx = rng_.uniform(p_.clutter_min, p_.clutter_max);
            const double sy = rng_.uniform(p_.clutter_min, p_.clutter_max);
            if (sx >= r.w() || sy >= r.h()) continue;
            // Furniture stands against a wall more often than not.
            double x0 = rng_.uniform(r.x0, r.x1 - sx), y0 = rng_.uniform(r.y0, r.y1 - sy);
            const double side = rng_.uniform();
            if (side < 0.2)
                x0 = r.x0;
            else if (side < 0.4)
                x0 = r.x1 - sx;
            else if (side < 0.5)
                y0 = r.y0;
            else if (side < 0.6)
                y0 = r.y1 - sy;
            // Furniture may only change the open space locally: the open regions around the
            // box stay as many as before and every key point nearby stays open.
            const double margin = 2 * p_.robot_clearance + 0.5;
            const Rect window{x0 - margin, y0 - margin, x0 + sx + margin, y0 + sy + margin};
            const int regions = openRegions(window);
            const World before = world_;
            world_.fillBox(x0, y0, x0 + sx, y0 + sy, true);
            if (regions < 0 || openRegions(window) != regions) world_ = before;
        }
    }

    /// Number of 4-connected regions of cells at >= robot_clearance inside `window`, or -1 when
    /// a key point inside the window is not at that clearance. The clearance is computed on the
    /// window plus a border wide enough that walls outside it cannot matter.
    int openRegions(const Rect& window) const {
        const double pad = p_.robot_clearance + 2 * p_.resolution;
        const int ix0 = world_.cellX(window.x0), iy0 = world_.cellY(window.y0);
        const int ix1 = world_.cellX(window.x1), iy1 = world_.cellY(window.y1);
        const int border = static_cast<int>(std::ceil(pad / p_.resolution));
        const int ox = ix0 - border, oy = iy0 - border;
        World local(ix1 - ix0 + 1 + 2 * border, iy1 - iy0 + 1 + 2 * border, p_.resolution);
        for (int cy = 0; cy < local.height; ++cy)
            for (int cx = 0; cx < local.width; ++cx)
                local.set(cx, cy, world_.isOccupied(ox + cx, oy + cy));
        const std::vector<float> clear = clearanceMap(local);
        const float need = static_cast<float>(p_.robot_clearance);
        const auto open = [&](int cx, int cy) {  // window cells only, world cell coordinates
            return cx >= ix0 && cx <= ix1 && cy >= iy0 && cy <= iy1 &&
                   clear[local.index(cx - ox, cy - oy)] >= need;
        };
        for (const auto& [x, y] : keys_) {
            const int cx = world_.cellX(x), cy = world_.cellY(y);
            if (cx >= ix0 && cx <= ix1 && cy >= iy0 && cy <= iy1 && !open(cx, cy)) return -1;
        }
        std::vector<std::uint8_t> seen(clear.size(), 0);
        int regions = 0;
        for (int sy = iy0; sy <= iy1; ++sy)
            for (int sx = ix0; sx <= ix1; ++sx) {
                if (!open(sx, sy) || seen[local.index(sx - ox, sy - oy)]) continue;
                ++regions;
                std::deque<std::pair<int, int>> queue{{sx, sy}};
                seen[local.index(sx - ox, sy - oy)] = 1;
                while (!queue.empty()) {
                    const auto [cx, cy] = queue.front();
                    queue.pop_front();
                    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                        const int nx = cx + dx, ny = cy + dy;
                        if (!open(nx, ny) || seen[local.index(nx - ox, ny - oy)]) continue;
                        seen[local.index(nx - ox, ny - oy)] = 1;
                        queue.emplace_back(nx, ny);
                    }
                }
            }
        return regions;
    }

    WorldGenParams p_;
    filter::Random rng_;
    World world_;
    std::vector<Door> doors_;
    std::vector<Rect> rooms_;
    std::vector<std::pair<double, double>> keys_;  ///< room centres, doors, corridor centres
};

void check(bool ok, const std::string& what) {
    if (!ok) throw ConfigError("world generator: " + what);
}

}  // namespace

World generateWorld(const WorldGenParams& p, std::uint64_t seed) {
    check(p.resolution > 0.0 && p.resolution <= 1.0, "resolution must be in (0, 1] m");
    check(p.wall_thickness >= p.resolution, "wall_thickness must be at least one cell");
    check(p.size_x > 2 * p.wall_thickness + 1.0 && p.size_y > 2 * p.wall_thickness + 1.0,
          "size must leave at least 1 m inside the outer walls");
    check(p.size_x / p.resolution * p.size_y / p.resolution <= 2.5e7,
          "world too large for the resolution (over 25 million cells)");
    check(p.min_room > p.door_width + 2 * p.wall_thickness, "min_room must exceed the door width");
    check(p.max_room >= 2 * p.min_room, "max_room must be at least twice min_room");
    check(p.clutter_min > 0 && p.clutter_max >= p.clutter_min,
          "clutter sizes must be 0 < min <= max");
    return Generator(p, seed).run();
}

}  // namespace rbpf::sim
