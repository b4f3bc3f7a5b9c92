#include <rbpf/core/Errors.h>
#include <rbpf/filter/RbpfParams.h>

namespace rbpf::filter {

namespace {

constexpr auto real = &ParamSpec::real;
constexpr auto integer = &ParamSpec::integer;
constexpr auto flag = &ParamSpec::flag;

}  // namespace

std::vector<ParamSpec> rbpfCommonParams() {
    const RbpfParams d;
    return {
        real("resolution", d.resolution, 0.005, 1.0, "grid cell size (m)"),
        real("srr", d.motion.srr, 0.0, 10.0, "motion noise: m of x/y per m travelled (E1)"),
        real("srt", d.motion.srt, 0.0, 10.0, "motion noise: rad of heading per m travelled"),
        real("str", d.motion.str, 0.0, 10.0, "motion noise: m of x/y per rad turned"),
        real("stt", d.motion.stt, 0.0, 10.0, "motion noise: rad of heading per rad turned"),
        real("sigma0", d.motion.sigma0, 1e-6, 1.0, "motion noise floor, x/y (m)"),
        real("sigma0_theta", d.motion.sigma0_theta, 1e-6, 1.0, "motion noise floor, heading (rad)"),
        real("lf_std_hit", d.likelihood.std_hit, 1e-4, 10.0,
             "likelihood field: sigma of the hit term (m) (E2)"),
        real("lf_z_hit", d.likelihood.z_hit, 0.0, 1.0, "likelihood field: weight of the hit term"),
        real("lf_z_random", d.likelihood.z_random, 0.0, 1.0,
             "likelihood field: weight of the uniform term"),
        real("lf_z_max", d.likelihood.z_max, 0.1, 1000.0,
             "likelihood field: range of the uniform term (m)"),
        real("lf_max_corr_dist", d.likelihood.max_corr_dist, 0.0, 5.0,
             "likelihood field: nearest-obstacle search radius (m)"),
        integer("lf_decimation", d.likelihood.decimation, 1, 1000,
                "likelihood field: use every n-th valid beam"),
        real("lambda", d.likelihood.lambda, 1e-6, 1.0,
             "tempering exponent of the likelihood, the same everywhere"),
        real("beta", d.beta, 0.0, 1.0, "resample when N_eff < beta N (E16)"),
        real("temper_cess", d.temper_cess, 0.0, 0.999,
             "adaptive tempering: each update's weight increments are raised to the largest "
             "exponent in (0, 1] whose conditional ESS is at least this fraction of N (0: off)"),
        real("linear_update", d.linear_update, 0.0, 100.0,
             "odometry travel (m) that triggers a filter update; below it scans are skipped"),
        real("angular_update", d.angular_update, 0.0, 100.0,
             "odometry rotation (rad) that triggers a filter update"),
        real("max_usable_range", d.max_usable_range, 0.0, 1000.0,
             "beams longer than this (m) carry free space only; 0: the sensor's max range"),
        real("max_map_extent", d.max_map_extent, 10.0, 1e6,
             "widest and tallest a map may grow (m); beyond it the run stops with an error"),
        real("occ_log_odds_hit", d.occupancy.hit, 0.0, 20.0, "log-odds added at a beam endpoint"),
        real("occ_log_odds_miss", d.occupancy.miss, -20.0, 0.0,
             "log-odds added to each cell a beam crosses"),
        real("occ_log_odds_clamp", d.occupancy.clamp, 0.1, 30.0,
             "cells saturate at +-this log-odds"),
        integer("threads", d.threads, 0, 256,
                "threads for per-particle work (0: one per core); results are the same for any"),
    };
}

RbpfParams fromParamSet(const ParamSet& ps) {
    RbpfParams p;
    p.resolution = ps.getDouble("resolution");
    p.motion.srr = ps.getDouble("srr");
    p.motion.srt = ps.getDouble("srt");
    p.motion.str = ps.getDouble("str");
    p.motion.stt = ps.getDouble("stt");
    p.motion.sigma0 = ps.getDouble("sigma0");
    p.motion.sigma0_theta = ps.getDouble("sigma0_theta");
    p.likelihood.std_hit = ps.getDouble("lf_std_hit");
    p.likelihood.z_hit = ps.getDouble("lf_z_hit");
    p.likelihood.z_random = ps.getDouble("lf_z_random");
    p.likelihood.z_max = ps.getDouble("lf_z_max");
    p.likelihood.max_corr_dist = ps.getDouble("lf_max_corr_dist");
    p.likelihood.decimation = static_cast<int>(ps.getInt("lf_decimation"));
    p.likelihood.lambda = ps.getDouble("lambda");
    p.beta = ps.getDouble("beta");
    p.temper_cess = ps.getDouble("temper_cess");
    p.linear_update = ps.getDouble("linear_update");
    p.angular_update = ps.getDouble("angular_update");
    p.max_usable_range = ps.getDouble("max_usable_range");
    p.max_map_extent = ps.getDouble("max_map_extent");
    p.occupancy.hit = ps.getDouble("occ_log_odds_hit");
    p.occupancy.miss = ps.getDouble("occ_log_odds_miss");
    p.occupancy.clamp = ps.getDouble("occ_log_odds_clamp");
    p.threads = static_cast<int>(ps.getInt("threads"));
    if (!(p.likelihood.z_hit + p.likelihood.z_random > 0.0))
        throw ConfigError("parameters 'lf_z_hit' and 'lf_z_random' must not both be 0");
    return p;
}

}  // namespace rbpf::filter
