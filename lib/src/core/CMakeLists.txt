target_sources(rbpf_core PRIVATE
  ConfigValue.cpp
  NumberText.cpp
  Params.cpp
  YamlFile.cpp
)
