// rbpf-live: `rbpf live` (app/cli/main.cpp hands it here), the only command that loads the
// drivers and the device simulators.
#include "Commands.h"
#include "ToolMain.h"

int main(int argc, char** argv) {
    return rbpf::cli::toolMain(argc, argv, {{"live", rbpf::cli::runLive}});
}
