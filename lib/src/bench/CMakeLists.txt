target_sources(rbpf_core PRIVATE
  Stats.cpp
  MapQuality.cpp
  JsonReader.cpp
  Plot.cpp
  BenchSpec.cpp
  BenchRunner.cpp
  BenchReport.cpp
  BenchPlots.cpp)
