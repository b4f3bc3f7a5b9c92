# The fuzz targets (docs/RELIABILITY.md). With RBPF_FUZZ (clang): one libFuzzer executable per
# target, fuzz-<name>, and fuzz-seeds; the `fuzz` target builds them all. In the ordinary test
# build: fuzz_corpus_test replays the kept corpora in corpus/<name>/ and the defects' inputs in
# regressions/<name>/ through the same targets.
set(rbpf_fuzz_target_sources
  targets/LogReaders.cpp
  targets/DeviceCodecs.cpp
  targets/Configs.cpp
  targets/SessionFiles.cpp)
# name:function, one per corpus folder.
set(rbpf_fuzz_targets
  carmen-reader:carmenReader
  rawlog-reader:rawlogReader
  kobuki-packets:kobukiPackets
  scip-commands:scipCommands
  sick-cola:sickCola
  sick-lms2xx:sickLms2xx
  yaml-config:yamlConfig
  set-assignments:setAssignments
  session-file:sessionFile)

if(RBPF_FUZZ)
  add_library(rbpf_fuzz_targets STATIC ${rbpf_fuzz_target_sources})
  rbpf_target_defaults(rbpf_fuzz_targets)
  target_link_libraries(rbpf_fuzz_targets PUBLIC rbpf::core rbpf_live rbpf_devsim
                                                 rbpf_live_session)
  add_custom_target(fuzz)
  foreach(entry IN LISTS rbpf_fuzz_targets)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 function)
    add_executable(fuzz-${name} FuzzMain.cpp
                                "${CMAKE_SOURCE_DIR}/lib/src/core/BoundedAllocation.cpp")
    target_compile_definitions(fuzz-${name} PRIVATE RBPF_FUZZ_ENTRY=rbpf::fuzz::${function})
    target_link_libraries(fuzz-${name} PRIVATE rbpf_fuzz_targets)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz fuzz-${name})
  endforeach()
  add_executable(fuzz-seeds SeedWriter.cpp)
  target_link_libraries(fuzz-seeds PRIVATE rbpf_devsim)
  add_dependencies(fuzz fuzz-seeds)
else()
  rbpf_add_test(fuzz_corpus_test FuzzCorpus_test.cpp ${rbpf_fuzz_target_sources})
  target_compile_definitions(fuzz_corpus_test PRIVATE
    RBPF_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
