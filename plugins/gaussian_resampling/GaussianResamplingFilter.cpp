#include "GaussianResamplingFilter.h"

#include "GaussianResampler.h"

#include <rbpf/filter/Proposal.h>
#include <rbpf/filter/RbpfEngine.h>
#include <rbpf/filter/RbpfParams.h>

namespace rbpf::gaussian_resampling {

std::vector<ParamSpec> gaussianResamplingParams() {
    std::vector<ParamSpec> specs = filter::rbpfCommonParams();
    const GaussianResamplerParams d;
    ParamSpec scale;
    scale.name = "bandwidth_scale";
    scale.type = ParamSpec::Type::Double;
    scale.default_value = d.bandwidth_scale;
    scale.min = 0.0;
    scale.max = 100.0;
    scale.description =
        "multiplies the kernel bandwidth h = (4/(5N))^(1/7) (E32); 0: no dispersion";
    specs.push_back(scale);
    ParamSpec disperse;
    disperse.name = "disperse";
    disperse.type = ParamSpec::Type::Enum;
    disperse.default_value = std::string("all");
    disperse.choices = {"all", "duplicates"};
    disperse.description =
        "which resampled particles the kernel moves: all (regularized PF) or all but the first "
        "copy of each parent";
    specs.push_back(disperse);
    return specs;
}

std::unique_ptr<filter::Engine> makeGaussianResamplingEngine(const filter::EngineConfig& config) {
    const bool defaults = config.params.specs().empty();
    const filter::RbpfParams p =
        defaults ? filter::RbpfParams{} : filter::fromParamSet(config.params);
    GaussianResamplerParams r;
    r.beta = p.beta;
    if (!defaults) {
        r.bandwidth_scale = config.params.getDouble("bandwidth_scale");
        r.disperse_all = config.params.getString("disperse") == "all";
    }
    return std::make_unique<filter::RbpfEngine>(p, config.particles, config.seed,
                                                std::make_unique<filter::MotionProposal>(),
                                                std::make_unique<GaussianResampler>(r));
}

}  // namespace rbpf::gaussian_resampling
