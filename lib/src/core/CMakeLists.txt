target_sources(rbpf_core PRIVATE
  Params.cpp
  YamlFile.cpp
)
