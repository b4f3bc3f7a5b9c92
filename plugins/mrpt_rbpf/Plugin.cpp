// Entry point of rbpf-plugin-mrpt-rbpf.so; the adapter lives in the static target.

#include "MrptRbpfEngine.h"

#include <rbpf/plugin/PluginApi.h>

RBPF_DECLARE_PLUGIN("mrpt-rbpf",
                    "MRPT's own RBPF (CMetricMapBuilderRBPF: its four PF algorithms), "
                    "configured from an rbpf-slam .ini or from parameters",
                    rbpf::mrpt_rbpf::mrptRbpfParams, rbpf::mrpt_rbpf::makeMrptRbpfEngine)
