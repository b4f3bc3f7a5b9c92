#include <rbpf/filter/BasicFilter.h>
#include <rbpf/filter/Proposal.h>
#include <rbpf/filter/RbpfEngine.h>
#include <rbpf/filter/RbpfParams.h>

namespace rbpf::filter {

std::vector<rbpf::ParamSpec> basicFilterParams() {
    // With the motion model as the only proposal, its noise is what spreads the hypotheses: it
    // should match the odometry's real error. GMapping's 0.1/0.2 (made for a scan-matching
    // proposal) made N_eff collapse on every update and lost to plain odometry locally on aces;
    // 0.03/0.05 beat odometry on ATE, local and loop error on aces and intel (seeds 1, 2).
    std::vector<ParamSpec> specs = rbpfCommonParams();
    for (auto& s : specs) {
        if (s.name == "srr" || s.name == "str") s.default_value = 0.03;
        if (s.name == "srt" || s.name == "stt") s.default_value = 0.05;
    }
    return specs;
}

rbpf::filter::EnginePtr makeBasicEngine(const rbpf::filter::EngineConfig& config) {
    // An empty ParamSet (no specs declared) means "all defaults".
    const ParamSet params =
        config.params.specs().empty() ? ParamSet(basicFilterParams()) : config.params;
    const RbpfParams p = fromParamSet(params);
    return EnginePtr(
        new RbpfEngine(p, config.particles, config.seed, std::make_unique<MotionProposal>(),
                       std::make_unique<SystematicResampler>(p.beta)),
        [](Engine* e) { delete e; });
}

}  // namespace rbpf::filter
