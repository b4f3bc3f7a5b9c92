# rbpf_bench: bench specs, their runs as `rbpf map` processes, the scoring, tables and plots.
rbpf_add_library(rbpf_bench
  SOURCES
    Stats.cpp
    MapQuality.cpp
    ReportJson.cpp
    Plot.cpp
    BenchSpec.cpp
    BenchRunner.cpp
    PeerRun.cpp
    BenchReport.cpp
    BenchPlots.cpp
  LINK mrpt::io ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_include_directories(rbpf_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
