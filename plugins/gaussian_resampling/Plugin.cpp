// Entry point of rbpf-plugin-gaussian-resampling.so; the algorithm lives in the static target.

#include "GaussianResamplingFilter.h"

#include <rbpf/plugin/PluginApi.h>

RBPF_DECLARE_PLUGIN("gaussian-resampling",
                    "Motion-model proposal, resampling with Gaussian-kernel dispersion "
                    "(regularized PF; the paper's literature [11], E31-E32)",
                    rbpf::gaussian_resampling::gaussianResamplingParams,
                    rbpf::gaussian_resampling::makeGaussianResamplingEngine)
