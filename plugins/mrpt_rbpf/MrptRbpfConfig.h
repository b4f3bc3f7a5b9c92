#pragma once

// Configuration of the `mrpt-rbpf` adapter: MRPT's own CMetricMapBuilderRBPF options, built
// either from an MRPT rbpf-slam .ini (as MRPT's rbpf-slam application reads it) or from the
// filter's parameters.
//
// PF algorithm numbering: MRPT's enum CParticleFilter::TParticleFilterAlgorithm counts from 0,
// and an .ini's `PF_algorithm = <int>` uses that 0-based index:
//   0 pfStandardProposal, 1 pfAuxiliaryPFStandard, 2 pfOptimalProposal, 3 pfAuxiliaryPFOptimal.
// Counting from 1 (as some texts do, "PF algorithm 3"), pfOptimalProposal is the third. The
// `pf_algorithm` parameter takes the enum names, never numbers, to avoid that ambiguity.

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>

#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/slam/CMetricMapBuilderRBPF.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rbpf::mrpt_rbpf {

/// Everything the adapter engine is built from.
struct MrptRbpfConfig {
    /// Passed to CMetricMapBuilderRBPF as is, except that the engine itself applies
    /// PF_options.BETA (see MrptRbpfEngine) and silences MRPT's logging.
    mrpt::slam::CMetricMapBuilderRBPF::TConstructionOptions options;
    /// How each Step's odometry increment becomes a CActionRobotMovement2D.
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion;
    std::string source;  ///< "parameters" or the .ini path and section, for reports
    /// The run stops (RuntimeError) once the particles' grids could hold more than this many
    /// bytes after the next resampling (MrptRbpfEngine::worstCaseMapBytes): MRPT's grids are
    /// dense, so a particle that wanders off grows its grid to the whole box.
    double max_map_bytes = 0.0;
};

/// Bytes of physical memory on this machine (0 when unknown).
double physicalMemoryBytes();

/// The parameters of `mrpt-rbpf` (names, defaults, ranges; see their descriptions).
std::vector<ParamSpec> mrptRbpfParams();

/// The MRPT options for `config`: from `ini_file` (section `ini_section`) when it is set, else
/// from the other parameters; the motion model always comes from the parameters (an rbpf-slam
/// .ini has none: MRPT's rawlogs carry their actions). The particle count is always
/// `config.particles` (an .ini's sampleSize is overridden, so `--particles` works the same for
/// every filter). An empty ParamSet means all defaults. Throws IoError naming the file when
/// the .ini cannot be read, ConfigError naming the file, section or key when MRPT rejects it.
MrptRbpfConfig makeMrptRbpfConfig(const filter::EngineConfig& config);

}  // namespace rbpf::mrpt_rbpf
