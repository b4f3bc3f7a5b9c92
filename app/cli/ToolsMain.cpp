// rbpf-tools: map, eval, info and filters (app/cli/main.cpp hands them here). It links
// rbpf-core alone: MRPT's observation and map libraries are loaded only when a rawlog is read.
#include "Commands.h"
#include "ToolMain.h"

int main(int argc, char** argv) {
    using namespace rbpf::cli;
    return toolMain(
        argc, argv,
        {{"map", runMap}, {"eval", runEval}, {"info", runInfo}, {"filters", runFilters}});
}
