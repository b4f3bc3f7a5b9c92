#include "MrptRbpfConfig.h"

#include <rbpf/core/Errors.h>
#include <rbpf/filter/LikelihoodField.h>

#include <mrpt/config/CConfigFile.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <unistd.h>

#include <exception>
#include <fstream>

namespace rbpf::mrpt_rbpf {

namespace {

constexpr auto real = &ParamSpec::real;
constexpr auto integer = &ParamSpec::integer;
constexpr auto flag = &ParamSpec::flag;
constexpr auto text = &ParamSpec::text;
constexpr auto choice = &ParamSpec::choice;

using mrpt::bayes::CParticleFilter;
using mrpt::obs::CActionRobotMovement2D;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

const std::vector<std::string> kAlgorithms = {"pfStandardProposal", "pfAuxiliaryPFStandard",
                                              "pfOptimalProposal", "pfAuxiliaryPFOptimal"};
const std::vector<std::string> kResampling = {"prMultinomial", "prResidual", "prStratified",
                                              "prSystematic"};

std::size_t indexOf(const std::vector<std::string>& names, const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return i;
    return 0;  // ParamSet already validated the choice
}

void loadFromIni(const std::string& path, const std::string& section,
                 mrpt::slam::CMetricMapBuilderRBPF::TConstructionOptions& options) {
    if (!std::ifstream(path).good())
        throw IoError::at(path, 0, "cannot read the MRPT .ini (parameter 'ini_file')");
    try {
        const mrpt::config::CConfigFile ini(path);
        if (!ini.sectionExists(section))
            throw ConfigError("parameter 'ini_section': " + path + " has no section [" + section +
                              "]");
        // As MRPT's rbpf-slam application does: one section holds the PF options, the
        // thresholds, the map list (whose maps name their own sub-sections) and the
        // prediction (ICP, KLD) options.
        options.loadFromConfigFile(ini, section);
    } catch (const ConfigError&) {
        throw;
    } catch (const std::exception& e) {
        throw ConfigError("parameter 'ini_file': MRPT rejected " + path + " [" + section +
                          "]: " + mrptMessage(e.what()));
    }
}

void loadFromParams(const ParamSet& ps,
                    mrpt::slam::CMetricMapBuilderRBPF::TConstructionOptions& options) {
    auto& pf = options.PF_options;
    pf.PF_algorithm = static_cast<CParticleFilter::TParticleFilterAlgorithm>(
        indexOf(kAlgorithms, ps.getString("pf_algorithm")));
    pf.resamplingMethod = static_cast<CParticleFilter::TParticleResamplingAlgorithm>(
        indexOf(kResampling, ps.getString("resampling")));
    pf.adaptiveSampleSize = false;
    pf.BETA = ps.getDouble("beta");
    pf.powFactor = ps.getDouble("pow_factor");
    pf.pfAuxFilterOptimal_MaximumSearchSamples =
        static_cast<unsigned int>(ps.getInt("aux_search_samples"));
    pf.max_loglikelihood_dyn_range = ps.getDouble("max_loglikelihood_dyn_range");
    pf.pfAuxFilterOptimal_MLE = ps.getBool("aux_mle");

    options.insertionLinDistance = static_cast<float>(ps.getDouble("insertion_lin_distance"));
    options.insertionAngDistance = static_cast<float>(ps.getDouble("insertion_ang_distance"));
    options.localizeLinDistance = static_cast<float>(ps.getDouble("localize_lin_distance"));
    options.localizeAngDistance = static_cast<float>(ps.getDouble("localize_ang_distance"));

    mrpt::maps::COccupancyGridMap2D::TMapDefinition grid;
    grid.resolution = static_cast<float>(ps.getDouble("resolution"));
    grid.insertionOpts.maxDistanceInsertion =
        static_cast<float>(ps.getDouble("max_distance_insertion"));
    grid.insertionOpts.maxOccupancyUpdateCertainty =
        static_cast<float>(ps.getDouble("max_occupancy_update_certainty"));
    grid.insertionOpts.considerInvalidRangesAsFreeSpace = ps.getBool("invalid_as_free");
    auto& lf = grid.likelihoodOpts;
    lf.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
    lf.LF_stdHit = static_cast<float>(ps.getDouble("lf_std_hit"));
    lf.LF_zHit = static_cast<float>(ps.getDouble("lf_z_hit"));
    lf.LF_zRandom = static_cast<float>(ps.getDouble("lf_z_random"));
    lf.LF_maxRange = static_cast<float>(ps.getDouble("lf_max_range"));
    lf.LF_decimation = static_cast<std::uint32_t>(ps.getInt("lf_decimation"));
    lf.LF_maxCorrsDistance = static_cast<float>(ps.getDouble("lf_max_corr_dist"));
    lf.enableLikelihoodCache = ps.getBool("lf_cache");
    if (!(lf.LF_zHit + lf.LF_zRandom > 0.0f))
        throw ConfigError("parameters 'lf_z_hit' and 'lf_z_random' must not both be 0");
    options.mapsInitializers.push_back(grid);
    options.predictionOptions.pfOptimalProposal_mapSelection = 0;  // the grid
    options.predictionOptions.ICPGlobalAlign_MinQuality =
        static_cast<float>(ps.getDouble("icp_min_quality"));
}

CActionRobotMovement2D::TMotionModelOptions motionFromParams(const ParamSet& ps) {
    CActionRobotMovement2D::TMotionModelOptions m;
    m.modelSelection = ps.getString("motion_model") == "thrun" ? CActionRobotMovement2D::mmThrun
                                                               : CActionRobotMovement2D::mmGaussian;
    m.gaussianModel.a1 = ps.getDouble("gauss_a1");
    m.gaussianModel.a2 = ps.getDouble("gauss_a2");
    m.gaussianModel.a3 = ps.getDouble("gauss_a3");
    m.gaussianModel.a4 = ps.getDouble("gauss_a4");
    m.gaussianModel.minStdXY = ps.getDouble("gauss_min_std_xy");
    m.gaussianModel.minStdPHI = ps.getDouble("gauss_min_std_phi");
    m.thrunModel.nParticlesCount = static_cast<std::uint32_t>(ps.getInt("thrun_samples"));
    m.thrunModel.alfa1_rot_rot = static_cast<float>(ps.getDouble("thrun_alfa1"));
    m.thrunModel.alfa2_rot_trans = static_cast<float>(ps.getDouble("thrun_alfa2"));
    m.thrunModel.alfa3_trans_trans = static_cast<float>(ps.getDouble("thrun_alfa3"));
    m.thrunModel.alfa4_trans_rot = static_cast<float>(ps.getDouble("thrun_alfa4"));
    return m;
}

}  // namespace

std::vector<ParamSpec> mrptRbpfParams() {
    const filter::LikelihoodParams lf;  // the project's likelihood defaults, for comparability
    const CParticleFilter::TParticleFilterOptions pf;
    const CActionRobotMovement2D::TMotionModelOptions mm;
    return {
        text("ini_file", "",
             "MRPT rbpf-slam .ini; when set, every MRPT option comes from it and the other "
             "parameters except the motion model are ignored"),
        text("ini_section", "MappingApplication", "section of ini_file holding the options"),
        choice("pf_algorithm", "pfOptimalProposal", kAlgorithms,
               "MRPT PF algorithm (enum index from 0: pfStandardProposal 0, "
               "pfAuxiliaryPFStandard 1, pfOptimalProposal 2 = ICP-based Grisetti, "
               "pfAuxiliaryPFOptimal 3)"),
        choice("resampling", "prMultinomial", kResampling, "MRPT resampling method"),
        real("beta", pf.BETA, 0.0, 1.0, "resample when ESS/N < beta (E16)"),
        real("pow_factor", pf.powFactor, 1e-6, 1.0,
             "exponent on the observation likelihood in the weights (lambda of E2)"),
        integer("aux_search_samples",
                static_cast<std::int64_t>(pf.pfAuxFilterOptimal_MaximumSearchSamples), 1, 100000,
                "auxiliary PFs: samples to find the maximum likelihood"),
        real("max_loglikelihood_dyn_range", pf.max_loglikelihood_dyn_range, 0.0, 1e6,
             "pfAuxiliaryPFOptimal: log-likelihood range below which particles are dropped"),
        flag("aux_mle", pf.pfAuxFilterOptimal_MLE,
             "pfAuxiliaryPFOptimal: take the most likely sample instead of rejection sampling"),
        real("resolution", 0.05, 0.005, 1.0, "grid cell size (m)"),
        real("localize_lin_distance", 0.5, 0.0, 100.0,
             "odometry travel (m) that triggers a PF update (MRPT localizeLinDistance)"),
        real("localize_ang_distance", 0.25, 0.0, 100.0,
             "odometry rotation (rad) that triggers a PF update (MRPT localizeAngDistance)"),
        real("insertion_lin_distance", 0.5, 0.0, 100.0,
             "odometry travel (m) that triggers a map insertion (MRPT insertionLinDistance)"),
        real("insertion_ang_distance", 0.25, 0.0, 100.0,
             "odometry rotation (rad) that triggers a map insertion (MRPT insertionAngDistance)"),
        real("max_distance_insertion", 30.0, 0.1, 1000.0,
             "beams are inserted up to this range (m)"),
        real("max_occupancy_update_certainty", 0.65, 0.5, 1.0,
             "occupancy probability of one beam endpoint"),
        flag("invalid_as_free", true, "beams with no return mark free space"),
        real("lf_std_hit", lf.std_hit, 1e-4, 10.0, "likelihood field: sigma of the hit term (m)"),
        real("lf_z_hit", lf.z_hit, 0.0, 1.0, "likelihood field: weight of the hit term"),
        real("lf_z_random", lf.z_random, 0.0, 1.0, "likelihood field: weight of the uniform term"),
        real("lf_max_range", lf.z_max, 0.1, 1000.0,
             "likelihood field: range of the uniform term (m)"),
        integer("lf_decimation", lf.decimation, 1, 1000, "likelihood field: use every n-th beam"),
        real("lf_max_corr_dist", lf.max_corr_dist, 0.0, 5.0,
             "likelihood field: nearest-obstacle search radius (m)"),
        flag("lf_cache", false,
             "MRPT's per-cell likelihood cache: 8 bytes per cell in every particle's grid "
             "(beside the grid's 1), copied at every resampling"),
        real("icp_min_quality", 0.7, 0.0, 1.0,
             "pfOptimalProposal: ICP goodness below which odometry is used instead"),
        choice("motion_model", "gaussian", {"gaussian", "thrun"},
               "CActionRobotMovement2D model built from each odometry increment"),
        real("gauss_a1", mm.gaussianModel.a1, 0.0, 100.0, "Gaussian model a1 (MRPT units)"),
        real("gauss_a2", mm.gaussianModel.a2, 0.0, 100.0, "Gaussian model a2 (MRPT units)"),
        real("gauss_a3", mm.gaussianModel.a3, 0.0, 100.0, "Gaussian model a3 (MRPT units)"),
        real("gauss_a4", mm.gaussianModel.a4, 0.0, 100.0, "Gaussian model a4 (MRPT units)"),
        real("gauss_min_std_xy", mm.gaussianModel.minStdXY, 0.0, 10.0,
             "Gaussian model minimum x/y sigma (m)"),
        real("gauss_min_std_phi", mm.gaussianModel.minStdPHI, 0.0, 10.0,
             "Gaussian model minimum heading sigma (rad)"),
        // MRPT's TOptions_ThrunModel defaults, written as doubles (its fields are float).
        integer("thrun_samples", mm.thrunModel.nParticlesCount, 1, 100000,
                "Thrun model: samples of the increment PDF"),
        real("thrun_alfa1", 0.05, 0.0, 100.0, "Thrun model alfa1_rot_rot"),
        real("thrun_alfa2", 4.0 * kDegToRad, 0.0, 100.0, "Thrun model alfa2_rot_trans"),
        real("thrun_alfa3", 0.01, 0.0, 100.0, "Thrun model alfa3_trans_trans"),
        real("thrun_alfa4", 0.0001 / kDegToRad, 0.0, 100.0, "Thrun model alfa4_trans_rot"),
        integer("max_map_mb", 0, 0, 100000000,
                "stop the run when the particles' grids (dense, one each) could hold more than "
                "this many MB after the next resampling (every particle a copy of the largest); "
                "0: half of this machine's memory"),
    };
}

double physicalMemoryBytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

MrptRbpfConfig makeMrptRbpfConfig(const filter::EngineConfig& config) {
    const ParamSet ps = config.params.specs().empty() ? ParamSet(mrptRbpfParams()) : config.params;
    MrptRbpfConfig c;
    const std::string& ini = ps.getString("ini_file");
    if (ini.empty()) {
        loadFromParams(ps, c.options);
        c.source = "parameters";
    } else {
        const std::string& section = ps.getString("ini_section");
        loadFromIni(ini, section, c.options);
        c.source = ini + " [" + section + "]";
    }
    c.options.PF_options.sampleSize = static_cast<unsigned int>(config.particles);
    c.motion = motionFromParams(ps);
    const auto mb = static_cast<double>(ps.getInt("max_map_mb"));
    c.max_map_bytes = mb > 0.0 ? mb * 1024.0 * 1024.0 : 0.5 * physicalMemoryBytes();
    return c;
}

}  // namespace rbpf::mrpt_rbpf
