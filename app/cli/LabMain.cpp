// rbpf-lab: convert, sim and bench (app/cli/main.cpp hands them here), the commands that make
// and measure logs: they link rbpf-mrpt (rawlogs written), the simulator and the bench.
#include "Commands.h"
#include "ToolMain.h"

int main(int argc, char** argv) {
    using namespace rbpf::cli;
    return toolMain(argc, argv, {{"convert", runConvert}, {"sim", runSim}, {"bench", runBench}});
}
