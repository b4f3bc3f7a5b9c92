target_sources(rbpf_core PRIVATE
  AllocationLimit.cpp
  BoundedAllocation.cpp
  ConfigValue.cpp
  NumberText.cpp
  Params.cpp
  YamlFile.cpp
)
