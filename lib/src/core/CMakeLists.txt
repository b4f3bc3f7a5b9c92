target_sources(rbpf_core PRIVATE
  AllocationLimit.cpp
  BinaryStream.cpp
  SiblingLibrary.cpp
  ThreadPool.cpp
  ConfigValue.cpp
  NumberText.cpp
  Params.cpp
  YamlFile.cpp
)

# The bounded operator new (core/AllocationLimit.h). Under AddressSanitizer (RBPF_SANITIZE) the
# sanitizer's runtime is searched before rbpf-core, so there every target links its own copy
# (the top-level CMakeLists.txt), and the one in the executable is the one used.
if(NOT RBPF_SANITIZE)
  target_sources(rbpf_core PRIVATE BoundedAllocation.cpp)
endif()
