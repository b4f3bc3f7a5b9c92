# rbpf_mrpt: what builds MRPT's observation and map objects: rawlogs read (rbpf-core opens this
# library on the first one, rbpf/core/SiblingLibrary.h) and written, scans and grids converted
# to and from MRPT's classes. Only the processes that link or open it load mrpt-obs and
# mrpt-maps (and the 150-odd libraries they bring); `rbpf map` on a CARMEN log does not.
rbpf_add_library(rbpf_mrpt
  SOURCES
    Grids.cpp
    MrptObjectGuard.cpp
    Observations.cpp
    RawlogEntry.cpp
    RawlogSource.cpp
    RawlogWriter.cpp
  LINK mrpt::maps mrpt::obs)
target_include_directories(rbpf_mrpt PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../io")
