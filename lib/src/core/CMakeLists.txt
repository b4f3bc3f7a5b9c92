target_sources(rbpf_core PRIVATE
  NumberText.cpp
  Params.cpp
  YamlFile.cpp
)
