#include <rbpf/annealed_ga/AnnealedGaFilter.h>
#include <rbpf/annealed_ga/AnnealedProposal.h>
#include <rbpf/annealed_ga/GaResampler.h>

namespace rbpf::annealed_ga {

std::unique_ptr<filter::RbpfEngine> makeAnnealedGaEngine(const AnnealedGaParams& params,
                                                         std::size_t particles,
                                                         std::uint64_t seed) {
    return std::make_unique<filter::RbpfEngine>(params.common, particles, seed,
                                                std::make_unique<AnnealedProposal>(params.proposal),
                                                std::make_unique<GaResampler>(params.ga));
}

std::unique_ptr<filter::RbpfEngine> makeAnnealedGaEngine(const filter::EngineConfig& config) {
    const ParamSet defaults(annealedGaParamSpecs());
    const ParamSet& ps = config.params.specs().empty() ? defaults : config.params;
    return makeAnnealedGaEngine(annealedGaParamsFrom(ps), config.particles, config.seed);
}

}  // namespace rbpf::annealed_ga
