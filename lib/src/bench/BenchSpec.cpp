#include <rbpf/bench/BenchSpec.h>
#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace rbpf::bench {

namespace fs = std::filesystem;
using mrpt::containers::yaml;

namespace {

struct Ctx {
    std::string file;
    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw ConfigError(file + ": " + key + ": " + what);
    }
    void onlyKeys(const yaml& node, const std::string& prefix,
                  const std::set<std::string>& known) const {
        for (const auto& kv : node.asMap()) {
            const std::string k = kv.first.as<std::string>();
            if (!known.count(k)) fail(prefix + k, "unknown key");
        }
    }
    std::string scalar(const yaml& node, const std::string& key) const {
        if (!node.isScalar()) fail(key, "must be a scalar");
        return node.as<std::string>();
    }
    std::vector<std::string> list(const yaml& node, const std::string& key) const {
        std::vector<std::string> out;
        if (node.isScalar()) return {node.as<std::string>()};
        if (!node.isSequence()) fail(key, "must be a list");
        for (const auto& v : node.asSequence()) out.push_back(scalar(v, key));
        return out;
    }
    std::uint64_t count(const std::string& text, const std::string& key, bool allow_zero) const {
        try {
            return static_cast<std::uint64_t>(config::toInteger(text, key, allow_zero ? 0 : 1));
        } catch (const ConfigError& e) {
            throw ConfigError(file + ": " + e.what());
        }
    }
    // A mapping of option -> value as command-line arguments; true -> a bare flag.
    std::vector<std::string> options(const yaml& node, const std::string& key) const {
        if (!node.isMap()) fail(key, "must be a mapping of option: value");
        std::vector<std::string> out;
        for (const auto& kv : node.asMap()) {
            const std::string k = kv.first.as<std::string>();
            const std::string v = scalar(kv.second, key + "." + k);
            if (v == "false") continue;
            out.push_back("--" + k);
            if (v != "true") out.push_back(v);
        }
        return out;
    }
};

fs::path relativeTo(const std::string& base_file, const std::string& p) {
    const fs::path path(p);
    if (path.is_absolute()) return path;
    return fs::absolute(fs::path(base_file).parent_path() / path).lexically_normal();
}

}  // namespace

BenchSpec loadBenchSpec(const std::string& path) {
    const yaml doc = readYamlFile(path, "bench spec");
    const Ctx ctx{path};
    if (!doc.isMap()) throw ConfigError(path + ": the top level must be a mapping");
    ctx.onlyKeys(doc, "",
                 {"name", "description", "notes", "datasets_dir", "datasets", "filters",
                  "particles", "seeds", "map_args", "target"});
    BenchSpec spec;
    spec.path = fs::absolute(path).string();
    spec.name = doc.has("name") ? ctx.scalar(doc["name"], "name") : fs::path(path).stem().string();
    if (doc.has("description")) spec.description = ctx.scalar(doc["description"], "description");
    if (doc.has("notes")) spec.notes = ctx.scalar(doc["notes"], "notes");
    if (doc.has("datasets_dir"))
        spec.datasets_dir = relativeTo(spec.path, ctx.scalar(doc["datasets_dir"], "datasets_dir"));

    if (!doc.has("datasets") || !doc["datasets"].isSequence() ||
        doc["datasets"].asSequence().empty())
        ctx.fail("datasets", "must be a non-empty list");
    std::set<std::string> names;
    for (std::size_t i = 0; i < doc["datasets"].asSequence().size(); ++i) {
        const yaml& d = doc["datasets"].asSequence()[i];
        const std::string key = "datasets[" + std::to_string(i) + "]";
        if (!d.isMap()) ctx.fail(key, "must be a mapping");
        ctx.onlyKeys(
            d, key + ".",
            {"name", "sim", "radish", "log", "reference", "relations", "loops", "map", "odometry"});
        DatasetSpec ds;
        const int kinds = d.has("sim") + d.has("radish") + d.has("log");
        if (kinds != 1) ctx.fail(key, "needs exactly one of sim, radish, log");
        if (d.has("sim")) {
            ds.simulated = true;
            ds.sim_args = ctx.options(d["sim"], key + ".sim");
        } else if (d.has("radish")) {
            ds.log = "radish:" + ctx.scalar(d["radish"], key + ".radish");
        } else {
            ds.log = relativeTo(spec.path, ctx.scalar(d["log"], key + ".log"));
            auto file = [&](const char* k) {
                return d.has(k) ? relativeTo(spec.path, ctx.scalar(d[k], key + "." + k)).string()
                                : std::string();
            };
            ds.reference = file("reference");
            ds.local_relations = file("relations");
            ds.loop_relations = file("loops");
            ds.truth_map = file("map");
        }
        if (d.has("odometry")) {
            const std::string o = ctx.scalar(d["odometry"], key + ".odometry");
            if (o != "log" && o != "reference")
                ctx.fail(key + ".odometry", "must be log or reference, not '" + o + "'");
            if (ds.simulated && o == "reference")
                ctx.fail(key + ".odometry", "reference needs a recorded log, not sim");
            ds.reference_odometry = o == "reference";
        }
        if (d.has("name"))
            ds.name = ctx.scalar(d["name"], key + ".name");
        else if (d.has("radish"))
            ds.name = ctx.scalar(d["radish"], key + ".radish");
        else
            ctx.fail(key + ".name", "is required");
        if (ds.name.empty() || ds.name.find('/') != std::string::npos)
            ctx.fail(key + ".name", "must be a non-empty name without '/'");
        if (!names.insert(ds.name).second) ctx.fail(key + ".name", "duplicate '" + ds.name + "'");
        spec.datasets.push_back(ds);
    }

    if (!doc.has("filters") || !doc["filters"].isSequence() || doc["filters"].asSequence().empty())
        ctx.fail("filters", "must be a non-empty list");
    std::set<std::string> labels;
    for (std::size_t i = 0; i < doc["filters"].asSequence().size(); ++i) {
        const yaml& f = doc["filters"].asSequence()[i];
        const std::string key = "filters[" + std::to_string(i) + "]";
        FilterSpec entry;
        if (f.isScalar()) {
            entry.filter = entry.label = f.as<std::string>();
        } else {
            if (!f.isMap()) ctx.fail(key, "must be a filter name or a mapping");
            ctx.onlyKeys(f, key + ".", {"label", "filter", "params", "peer", "config"});
            if (f.has("peer")) {
                // Another program on the same logs (MRPT's rbpf-slam), not an rbpf filter.
                if (f.has("filter") || f.has("params"))
                    ctx.fail(key + ".peer", "runs its own config, not filter or params");
                entry.peer = ctx.scalar(f["peer"], key + ".peer");
                if (!f.has("config")) ctx.fail(key + ".config", "is required with peer");
                entry.peer_config =
                    relativeTo(spec.path, ctx.scalar(f["config"], key + ".config")).string();
                if (!fs::is_regular_file(entry.peer_config))
                    ctx.fail(key + ".config", "no such file: " + entry.peer_config);
                entry.filter = fs::path(entry.peer).filename().string();
            } else {
                if (f.has("config")) ctx.fail(key + ".config", "is for peers only");
                if (!f.has("filter")) ctx.fail(key + ".filter", "is required");
                entry.filter = ctx.scalar(f["filter"], key + ".filter");
            }
            entry.label = f.has("label") ? ctx.scalar(f["label"], key + ".label") : entry.filter;
            if (f.has("params")) {
                if (!f["params"].isMap()) ctx.fail(key + ".params", "must be a mapping");
                for (const auto& kv : f["params"].asMap()) {
                    const std::string k = kv.first.as<std::string>();
                    entry.params.emplace_back(k, ctx.scalar(kv.second, key + ".params." + k));
                }
            }
        }
        if (entry.label.empty() || entry.label.find('/') != std::string::npos)
            ctx.fail(key + ".label", "must be a non-empty label without '/'");
        if (!labels.insert(entry.label).second)
            ctx.fail(key + ".label", "duplicate '" + entry.label + "'");
        spec.filters.push_back(entry);
    }

    if (!doc.has("particles")) ctx.fail("particles", "is required");
    for (const auto& v : ctx.list(doc["particles"], "particles"))
        spec.particles.push_back(static_cast<std::size_t>(ctx.count(v, "particles", false)));
    if (doc.has("seeds"))
        for (const auto& v : ctx.list(doc["seeds"], "seeds"))
            spec.seeds.push_back(ctx.count(v, "seeds", true));
    else
        spec.seeds = {1};
    if (doc.has("map_args")) spec.map_args = ctx.list(doc["map_args"], "map_args");

    if (doc.has("target")) {
        const yaml& t = doc["target"];
        if (!t.isMap()) ctx.fail("target", "must be a mapping");
        ctx.onlyKeys(t, "target.", {"metric", "at_least", "at_most"});
        QualityTarget q;
        if (!t.has("metric")) ctx.fail("target.metric", "is required");
        q.metric = ctx.scalar(t["metric"], "target.metric");
        if (t.has("at_least") == t.has("at_most"))
            ctx.fail("target", "needs exactly one of at_least, at_most");
        q.higher_is_better = t.has("at_least");
        const std::string k = q.higher_is_better ? "at_least" : "at_most";
        try {
            q.threshold = config::toReal(ctx.scalar(t[k], "target." + k), "target." + k);
        } catch (const ConfigError& e) {
            throw ConfigError(path + ": " + e.what());
        }
        spec.target = q;
    }
    return spec;
}

void resolveDatasets(BenchSpec& spec, const std::string& out_dir, const std::string& datasets_dir) {
    std::string dir = datasets_dir.empty() ? spec.datasets_dir : datasets_dir;
    if (dir.empty())
        if (const char* env = std::getenv("RBPF_DATASETS_DIR")) dir = env;
    for (auto& d : spec.datasets) {
        if (d.simulated) {
            const fs::path base = fs::absolute(fs::path(out_dir) / "datasets" / d.name);
            d.log = (base / "sim.rawlog").string();
            d.reference = (base / "groundtruth.txt").string();
            d.local_relations = (base / "sim.relations").string();
            d.loop_relations = (base / "sim.loops").string();
            d.truth_map = (base / "map.yaml").string();
        } else if (d.log.rfind("radish:", 0) == 0) {
            const std::string name = d.log.substr(7);
            if (dir.empty())
                throw ConfigError("dataset '" + d.name +
                                  "': radish log but no datasets folder (use --datasets DIR, "
                                  "datasets_dir in the spec or $RBPF_DATASETS_DIR)");
            const fs::path base = fs::absolute(fs::path(dir) / "radish" / name);
            d.log = base.string() + ".clf.gz";
            if (!fs::exists(d.log))
                throw ConfigError("dataset '" + d.name + "': " + d.log + " does not exist");
            auto opt = [&](const char* ext) {
                const std::string p = base.string() + ext;
                return fs::exists(p) ? p : std::string();
            };
            d.reference = opt(".ref.txt");
            d.local_relations = opt(".relations");
            d.loop_relations = opt(".loops");
        }
        if (d.reference_odometry) {
            if (d.reference.empty())
                throw ConfigError("dataset '" + d.name +
                                  "': odometry: reference needs a reference trajectory");
            d.source_log = d.log;
            d.log = (fs::absolute(fs::path(out_dir) / "datasets" / d.name) /
                     "reference-odometry.rawlog")
                        .string();
        }
    }
}

}  // namespace rbpf::bench
