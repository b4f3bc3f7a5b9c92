// rbpf-tools: every `rbpf` command but live (app/cli/main.cpp hands them here).
#include "Commands.h"
#include "ToolMain.h"

int main(int argc, char** argv) {
    using namespace rbpf::cli;
    return toolMain(argc, argv,
                    {{"map", runMap},
                     {"eval", runEval},
                     {"convert", runConvert},
                     {"info", runInfo},
                     {"filters", runFilters},
                     {"sim", runSim},
                     {"bench", runBench}});
}
