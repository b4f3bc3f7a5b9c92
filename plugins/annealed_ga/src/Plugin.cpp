// Entry point of rbpf-plugin-annealed-ga.so: the algorithm lives in rbpf_annealed_ga.

#include <rbpf/annealed_ga/AnnealedGaFilter.h>
#include <rbpf/plugin/PluginApi.h>

namespace {

std::unique_ptr<rbpf::filter::RbpfEngine> createEngine(const rbpf::filter::EngineConfig& config) {
    return rbpf::annealed_ga::makeAnnealedGaEngine(config);
}

}  // namespace

RBPF_DECLARE_PLUGIN("annealed-ga",
                    "Annealed mixture proposal with adaptive genetic resampling (modes P and S)",
                    rbpf::annealed_ga::annealedGaParamSpecs, createEngine)
