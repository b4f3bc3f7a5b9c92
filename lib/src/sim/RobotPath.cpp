#include <rbpf/sim/RobotPath.h>

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <queue>
#include <sstream>

namespace rbpf::sim {

namespace {

bool parseDouble(const std::string& s, double& v) {
    const auto parsed = parseFinite(s);
    if (parsed) v = *parsed;
    return parsed.has_value();
}

/// True when every point of the segment (sampled at half a cell) satisfies `ok(cx, cy)`.
template <class Ok>
bool segmentClear(const World& w, double x0, double y0, double x1, double y1, Ok ok) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * w.resolution))));
    for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        if (!ok(w.cellX(x0 + t * (x1 - x0)), w.cellY(y0 + t * (y1 - y0)))) return false;
    }
    return true;
}

}  // namespace

std::vector<Waypoint> readWaypoints(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw IoError::at(path, 0, "cannot open waypoints file");
    std::vector<Waypoint> out;
    std::string line;
    std::size_t line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        std::istringstream fields(line);
        std::vector<std::string> tok;
        for (std::string t; fields >> t;) tok.push_back(t);
        if (tok.empty()) continue;
        Waypoint w;
        if (tok.size() != 2 || !parseDouble(tok[0], w.x) || !parseDouble(tok[1], w.y))
            throw IoError::at(path, line_no, "expected 'x y' (metres)");
        out.push_back(w);
    }
    return out;
}

std::vector<Waypoint> parseWaypointList(const std::string& text, const std::string& option) {
    std::vector<Waypoint> out;
    std::stringstream items(text);
    for (std::string item; std::getline(items, item, ';');) {
        if (item.find_first_not_of(" \t") == std::string::npos) continue;
        const auto comma = item.find(',');
        Waypoint w;
        if (comma == std::string::npos || !parseDouble(item.substr(0, comma), w.x) ||
            !parseDouble(item.substr(comma + 1), w.y))
            throw ConfigError(option + ": '" + item + "' is not 'x,y'");
        out.push_back(w);
    }
    return out;
}

void checkWaypoints(const World& world, const std::vector<Waypoint>& wp, const std::string& option,
                    double robot_radius) {
    if (wp.size() < 2) throw ConfigError(option + ": needs at least 2 waypoints");
    const auto free = [&](int cx, int cy) { return !world.isOccupied(cx, cy); };
    const auto name = [&](std::size_t i) {
        return "waypoint " + std::to_string(i + 1) + " (" + formatNumber(wp[i].x) + ", " +
               formatNumber(wp[i].y) + ")";
    };
    const std::string too_close =
        " comes closer to a wall than the robot's radius, " + formatNumber(robot_radius) + " m";
    for (std::size_t i = 0; i < wp.size(); ++i) {
        if (world.isOccupiedAt(wp[i].x, wp[i].y))
            throw ConfigError(option + ": " + name(i) + " is in a wall or outside the world");
        if (i > 0 && !segmentClear(world, wp[i - 1].x, wp[i - 1].y, wp[i].x, wp[i].y, free))
            throw ConfigError(option + ": the segment from waypoint " + std::to_string(i) +
                              " to waypoint " + std::to_string(i + 1) + " crosses a wall");
        if (robot_radius <= 0) continue;
        if (discHitsWall(world, wp[i].x, wp[i].y, robot_radius))
            throw ConfigError(option + ": the robot at " + name(i) + too_close);
        if (i == 0) continue;
        // The robot's disc along the segment, at half a cell.
        const double len = std::hypot(wp[i].x - wp[i - 1].x, wp[i].y - wp[i - 1].y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * world.resolution))));
        for (int k = 1; k < n; ++k) {
            const double t = static_cast<double>(k) / n;
            if (discHitsWall(world, wp[i - 1].x + t * (wp[i].x - wp[i - 1].x),
                             wp[i - 1].y + t * (wp[i].y - wp[i - 1].y), robot_radius))
                throw ConfigError(option + ": the segment from waypoint " + std::to_string(i) +
                                  " to waypoint " + std::to_string(i + 1) + too_close);
        }
    }
}

std::vector<Waypoint> exploreWaypoints(const World& world, const PathParams& p) {
    const std::vector<float> clear = clearanceMap(world);
    const float need = static_cast<float>(p.clearance);
    const auto open = [&](int cx, int cy) {
        return world.inside(cx, cy) && clear[world.index(cx, cy)] >= need;
    };
    // Nodes: the most open cell of each block (ties: the first in row-major order).
    const int block =
        std::max(1, static_cast<int>(std::lround(p.explore_spacing / world.resolution)));
    const int bw = (world.width + block - 1) / block, bh = (world.height + block - 1) / block;
    std::vector<int> node_of(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), -1);
    std::vector<Waypoint> nodes;
    std::vector<std::pair<int, int>> node_cell;
    std::vector<float> node_clear;
    for (int by = 0; by < bh; ++by) {
        for (int bx = 0; bx < bw; ++bx) {
            int best_x = -1, best_y = -1;
            float best = need;
            for (int cy = by * block; cy < std::min(world.height, (by + 1) * block); ++cy)
                for (int cx = bx * block; cx < std::min(world.width, (bx + 1) * block); ++cx)
                    if (clear[world.index(cx, cy)] > best ||
                        (best_x < 0 && clear[world.index(cx, cy)] >= best)) {
                        best = clear[world.index(cx, cy)];
                        best_x = cx;
                        best_y = cy;
                    }
            if (best_x < 0) continue;
            node_of[static_cast<std::size_t>(by * bw + bx)] = static_cast<int>(nodes.size());
            nodes.push_back({world.centreX(best_x), world.centreY(best_y)});
            node_cell.emplace_back(best_x, best_y);
            node_clear.push_back(best);
        }
    }
    if (nodes.empty())
        throw ConfigError("option --clearance: no free space is " + std::to_string(p.clearance) +
                          " m from the walls; nothing to explore");
    // Edges to the nodes of the 8 neighbouring blocks reachable through open cells inside the
    // 3 x 3 blocks around (breadth-first, 8-connected); each edge keeps its cell path.
    std::vector<std::vector<std::pair<int, double>>> adj(nodes.size());
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edge_path;
    {
        std::vector<int> parent(world.occupied.size(), -2);
        std::vector<std::size_t> touched;
        for (int by = 0; by < bh; ++by)
            for (int bx = 0; bx < bw; ++bx) {
                const int a = node_of[static_cast<std::size_t>(by * bw + bx)];
                if (a < 0) continue;
                const int x0 = std::max(0, (bx - 1) * block),
                          x1 = std::min(world.width, (bx + 2) * block);
                const int y0 = std::max(0, (by - 1) * block),
                          y1 = std::min(world.height, (by + 2) * block);
                for (const std::size_t i : touched) parent[i] = -2;
                touched.clear();
                std::deque<std::pair<int, int>> queue{node_cell[static_cast<std::size_t>(a)]};
                const std::size_t root = world.index(queue.front().first, queue.front().second);
                parent[root] = -1;
                touched.push_back(root);
                while (!queue.empty()) {
                    const auto [cx, cy] = queue.front();
                    queue.pop_front();
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const int nx = cx + dx, ny = cy + dy;
                            if ((!dx && !dy) || nx < x0 || nx >= x1 || ny < y0 || ny >= y1)
                                continue;
                            const std::size_t i = world.index(nx, ny);
                            if (parent[i] != -2 || clear[i] < need) continue;
                            parent[i] = static_cast<int>(world.index(cx, cy));
                            touched.push_back(i);
                            queue.emplace_back(nx, ny);
                        }
                }
                for (int oy = -1; oy <= 1; ++oy)
                    for (int ox = -1; ox <= 1; ++ox) {
                        const int nx = bx + ox, ny = by + oy;
                        if ((!ox && !oy) || nx < 0 || nx >= bw || ny < 0 || ny >= bh) continue;
                        const int b = node_of[static_cast<std::size_t>(ny * bw + nx)];
                        if (b < 0 || b < a) continue;  // each pair once, from the lower index
                        const auto [tx, ty] = node_cell[static_cast<std::size_t>(b)];
                        int i = static_cast<int>(world.index(tx, ty));
                        if (parent[static_cast<std::size_t>(i)] == -2) continue;
                        std::vector<std::pair<int, int>> cells;
                        for (; i >= 0; i = parent[static_cast<std::size_t>(i)])
                            cells.emplace_back(i % world.width, i / world.width);
                        std::reverse(cells.begin(), cells.end());  // a -> b
                        double len = 0.0;
                        for (std::size_t k = 1; k < cells.size(); ++k)
                            len += std::hypot(cells[k].first - cells[k - 1].first,
                                              cells[k].second - cells[k - 1].second);
                        len *= world.resolution;
                        adj[static_cast<std::size_t>(a)].push_back({b, len});
                        adj[static_cast<std::size_t>(b)].push_back({a, len});
                        edge_path[{a, b}] = std::move(cells);
                    }
            }
    }
    const std::size_t n = nodes.size();
    // Dijkstra from `src`: distances and predecessors.
    const auto dijkstra = [&](int src, std::vector<double>& dist, std::vector<int>& prev) {
        dist.assign(n, std::numeric_limits<double>::infinity());
        prev.assign(n, -1);
        using Item = std::pair<double, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        dist[static_cast<std::size_t>(src)] = 0.0;
        queue.push({0.0, src});
        while (!queue.empty()) {
            const auto [d, u] = queue.top();
            queue.pop();
            if (d > dist[static_cast<std::size_t>(u)]) continue;
            for (const auto& [v, w] : adj[static_cast<std::size_t>(u)])
                if (d + w < dist[static_cast<std::size_t>(v)]) {
                    dist[static_cast<std::size_t>(v)] = d + w;
                    prev[static_cast<std::size_t>(v)] = u;
                    queue.push({d + w, v});
                }
        }
    };
    // Start at the most open node of the largest connected component.
    std::vector<int> component(n, -1);
    std::vector<std::size_t> sizes;
    for (std::size_t s = 0; s < n; ++s) {
        if (component[s] >= 0) continue;
        std::vector<double> dist;
        std::vector<int> prev;
        dijkstra(static_cast<int>(s), dist, prev);
        std::size_t count = 0;
        for (std::size_t v = 0; v < n; ++v)
            if (std::isfinite(dist[v])) {
                component[v] = static_cast<int>(sizes.size());
                ++count;
            }
        sizes.push_back(count);
    }
    const int main_component =
        static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    int start = -1;
    for (std::size_t v = 0; v < n; ++v)
        if (component[v] == main_component &&
            (start < 0 || node_clear[v] > node_clear[static_cast<std::size_t>(start)]))
            start = static_cast<int>(v);
    // Greedy tour: go to the nearest unvisited node; every node passed on the way is visited.
    std::vector<std::uint8_t> visited(n, 0);
    std::vector<int> tour{start};
    visited[static_cast<std::size_t>(start)] = 1;
    std::size_t left = sizes[static_cast<std::size_t>(main_component)] - 1;
    int current = start;
    std::vector<double> dist;
    std::vector<int> prev;
    const auto walkTo = [&](int target) {
        std::vector<int> back;
        for (int v = target; v != current; v = prev[static_cast<std::size_t>(v)]) back.push_back(v);
        for (auto it = back.rbegin(); it != back.rend(); ++it) {
            tour.push_back(*it);
            if (!visited[static_cast<std::size_t>(*it)]) {
                visited[static_cast<std::size_t>(*it)] = 1;
                --left;
            }
        }
        current = target;
    };
    while (left > 0) {
        dijkstra(current, dist, prev);
        int best = -1;
        for (std::size_t v = 0; v < n; ++v)
            if (!visited[v] && std::isfinite(dist[v]) &&
                (best < 0 || dist[v] < dist[static_cast<std::size_t>(best)]))
                best = static_cast<int>(v);
        if (best < 0) break;
        walkTo(best);
    }
    if (current != start) {
        dijkstra(current, dist, prev);
        walkTo(start);
    }
    // The tour as cells, then shortened: from each kept cell jump as far ahead as a straight
    // open segment allows (doubling, then bisecting the step).
    std::vector<std::pair<int, int>> cells{node_cell[static_cast<std::size_t>(tour[0])]};
    for (std::size_t k = 1; k < tour.size(); ++k) {
        const int a = tour[k - 1], b = tour[k];
        const auto& path = edge_path.at({std::min(a, b), std::max(a, b)});
        if (a < b)
            cells.insert(cells.end(), path.begin() + 1, path.end());
        else
            cells.insert(cells.end(), path.rbegin() + 1, path.rend());
    }
    const auto pt = [&](std::size_t k) {
        return Waypoint{world.centreX(cells[k].first), world.centreY(cells[k].second)};
    };
    // A jump i -> j must be open; with `follow`, every cell it skips must also lie within the
    // clearance of the segment, so an out-and-back stretch is not collapsed into a segment that
    // never reaches the far end.
    const auto clearTo = [&](std::size_t i, std::size_t j, bool follow) {
        const Waypoint a = pt(i), b = pt(j);
        if (!segmentClear(world, a.x, a.y, b.x, b.y, open)) return false;
        if (!follow) return true;
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        for (std::size_t k = i + 1; k < j; ++k) {
            const Waypoint c = pt(k);
            const double u =
                len2 > 0 ? std::clamp(((c.x - a.x) * dx + (c.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
            if (std::hypot(c.x - a.x - u * dx, c.y - a.y - u * dy) > p.clearance) return false;
        }
        return true;
    };
    const auto shorten = [&](bool follow) {
        std::vector<Waypoint> out{pt(0)};
        for (std::size_t i = 0; i + 1 < cells.size();) {
            const std::size_t last = cells.size() - 1;
            std::size_t good = i + 1, step = 1;
            while (good < last) {
                const std::size_t probe = std::min(last, good + step);
                if (!clearTo(i, probe, follow)) break;
                good = probe;
                step *= 2;
            }
            std::size_t bad = std::min(last, good + step);
            while (bad > good + 1 && good < last) {
                const std::size_t mid = good + (bad - good) / 2;
                if (clearTo(i, mid, follow))
                    good = mid;
                else
                    bad = mid;
            }
            out.push_back(pt(good));
            i = good;
        }
        return out;
    };
    std::vector<Waypoint> out = shorten(false);
    // A tour that is one out-and-back line (a corridor) collapses to its start that way: then
    // keep to the tour.
    const bool collapsed = std::all_of(out.begin(), out.end(), [&](const Waypoint& w) {
        return std::hypot(w.x - out[0].x, w.y - out[0].y) <= p.clearance;
    });
    if (collapsed && cells.size() > 1) out = shorten(true);
    if (out.size() < 2) out.push_back(out.front());  // a single open node: stand still
    return out;
}

namespace {

/// A motion primitive: rotate on the spot or drive straight, from `from`, lasting `duration`.
struct Primitive {
    bool rotate = false;
    Pose2 from;
    double amount = 0.0;  ///< rad (signed) or m
    double t0 = 0.0, duration = 0.0;
};

Pose2 poseAt(const Primitive& m, double t, const PathParams& p) {
    const double dt = std::clamp(t - m.t0, 0.0, m.duration);
    if (m.rotate) {
        const double turned = m.amount >= 0 ? p.turn_rate * dt : -p.turn_rate * dt;
        return {m.from.x, m.from.y,
                wrapAngle(m.from.theta + (dt >= m.duration ? m.amount : turned))};
    }
    const double d = dt >= m.duration ? m.amount : p.speed * dt;
    return {m.from.x + d * std::cos(m.from.theta), m.from.y + d * std::sin(m.from.theta),
            m.from.theta};
}

}  // namespace

std::vector<PathSample> samplePath(const std::vector<Waypoint>& wp_in, const PathParams& p) {
    validate(p);
    if (wp_in.size() < 2) throw ConfigError("waypoints: needs at least 2 waypoints");
    std::vector<Waypoint> wp;
    for (int lap = 0; lap < p.laps; ++lap)
        for (std::size_t i = 0; i < wp_in.size(); ++i)
            if (lap == 0 || i > 0 ||
                std::hypot(wp_in.back().x - wp_in.front().x, wp_in.back().y - wp_in.front().y) >
                    1e-9)
                wp.push_back(wp_in[i]);
    // Primitives: turn to face the next waypoint, then drive to it.
    std::vector<Primitive> prims;
    double t = 0.0;
    Pose2 pose{wp[0].x, wp[0].y, 0.0};
    bool first_heading = true;
    for (std::size_t i = 1; i < wp.size(); ++i) {
        const double dx = wp[i].x - pose.x, dy = wp[i].y - pose.y;
        const double len = std::hypot(dx, dy);
        if (len < 1e-9) continue;
        const double heading = std::atan2(dy, dx);
        if (first_heading) {
            pose.theta = heading;  // sample 0 already faces the first segment
            first_heading = false;
        } else {
            const double turn = wrapAngle(heading - pose.theta);
            if (std::abs(turn) > 1e-12) {
                prims.push_back({true, pose, turn, t, std::abs(turn) / p.turn_rate});
                t += prims.back().duration;
                pose.theta = heading;
            }
        }
        prims.push_back({false, pose, len, t, len / p.speed});
        t += prims.back().duration;
        pose = {wp[i].x, wp[i].y, heading};
    }
    if (prims.empty()) throw ConfigError("waypoints: all waypoints are at the same place");
    const double total = t;
    const auto count = static_cast<std::size_t>(std::floor(total * p.rate + 1e-9)) + 1;
    std::vector<PathSample> out;
    out.reserve(count);
    std::size_t m = 0;  // primitive containing the previous sample time
    double t_prev = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
        const double tk = std::min(total, static_cast<double>(k) / p.rate);
        PathSample s;
        while (m + 1 < prims.size() && prims[m].t0 + prims[m].duration <= tk) {
            if (k > 0) {
                // The rest of primitive m, from the previous sample (or its start) to its end.
                const double a = std::max(t_prev, prims[m].t0);
                const Pose2 from = poseAt(prims[m], a, p);
                const Pose2 to = poseAt(prims[m], prims[m].t0 + prims[m].duration, p);
                if (prims[m].t0 + prims[m].duration > a) s.pieces.push_back(to.ominus(from));
            }
            ++m;
        }
        const Pose2 here = poseAt(prims[m], tk, p);
        if (k > 0) {
            const double a = std::max(t_prev, prims[m].t0);
            if (tk > a) s.pieces.push_back(here.ominus(poseAt(prims[m], a, p)));
        }
        s.pose = {p.start_time + static_cast<double>(k) / p.rate, here};
        out.push_back(std::move(s));
        t_prev = tk;
    }
    return out;
}

void validate(const PathParams& p) {
    const auto check = [](bool ok, const char* option, const char* what) {
        if (!ok) throw ConfigError(std::string("option --") + option + ": " + what);
    };
    check(p.speed > 0 && p.speed <= 10, "speed", "must be in (0, 10] m/s");
    check(p.turn_rate > 0 && p.turn_rate <= 20, "turn-rate", "must be in (0, 1145] deg/s");
    check(p.rate > 0 && p.rate <= 1000, "rate", "must be in (0, 1000] scans per second");
    check(p.clearance >= 0 && p.clearance <= 10, "clearance", "must be in [0, 10] m");
    check(p.explore_spacing >= 0.2 && p.explore_spacing <= 50, "explore-spacing",
          "must be in [0.2, 50] m");
    check(p.laps >= 1 && p.laps <= 1000, "laps", "must be in [1, 1000]");
    check(std::isfinite(p.start_time) && p.start_time > 0 && p.start_time < 1e10, "start-time",
          "must be in (0, 1e10) s");
}

}  // namespace rbpf::sim
