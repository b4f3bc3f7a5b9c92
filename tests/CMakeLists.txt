include(GoogleTest)
# The logs the tests read: ../shared/datasets beside the clone (all six radish logs), or, in a
# clone alone, the three small ones the project keeps in datasets/radish (datasets/README.md).
set(rbpf_shared_datasets "${CMAKE_SOURCE_DIR}/../shared/datasets")
if(EXISTS "${rbpf_shared_datasets}/radish/aces.clf.gz")
  set(rbpf_default_datasets "${rbpf_shared_datasets}")
else()
  set(rbpf_default_datasets "${CMAKE_SOURCE_DIR}/datasets")
endif()
set(RBPF_DATASETS_DIR "${rbpf_default_datasets}" CACHE PATH
    "The datasets folder the tests read (radish/ ...): ../shared/datasets, or datasets/")
if(NOT EXISTS "${RBPF_DATASETS_DIR}/radish/aces.clf.gz")
  message(FATAL_ERROR "RBPF_DATASETS_DIR=${RBPF_DATASETS_DIR} has no radish/aces.clf.gz; "
                      "point it at ../shared/datasets or at the project's datasets/")
endif()
# The tests on the larger logs (LARGE_LOG_TEST in tests/support/LargeLogs.h) need all three;
# without them they are left out, and configure names them.
set(RBPF_HAVE_LARGE_LOGS 1)
foreach(log freiburg-079 freiburg-campus infinite-corridor)
  if(NOT EXISTS "${RBPF_DATASETS_DIR}/radish/${log}.clf.gz")
    set(RBPF_HAVE_LARGE_LOGS 0)
  endif()
endforeach()
set(RBPF_LARGE_LOG_TESTS)
if(NOT RBPF_HAVE_LARGE_LOGS)
  file(GLOB_RECURSE rbpf_test_sources "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  foreach(source IN LISTS rbpf_test_sources)
    file(STRINGS "${source}" lines REGEX "^LARGE_LOG_TEST(_F)?\\(")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^LARGE_LOG_TEST(_F)?\\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+)\\).*" "\\2.\\3"
             name "${line}")
      list(APPEND RBPF_LARGE_LOG_TESTS "${name}")
    endforeach()
  endforeach()
  list(JOIN RBPF_LARGE_LOG_TESTS ", " left_out)
  message(STATUS "Tests left out: ${left_out}. They read freiburg-079, freiburg-campus or "
                 "infinite-corridor, which ${RBPF_DATASETS_DIR}/radish does not hold (the "
                 "project keeps only the logs under 1 MB); point RBPF_DATASETS_DIR at "
                 "../shared/datasets to run them.")
endif()
# The logs the quoted figures were measured on (datasets/README.md); only those present when
# the larger logs are not.
if(RBPF_HAVE_LARGE_LOGS)
  set(rbpf_checksum_missing)
else()
  set(rbpf_checksum_missing --ignore-missing)
endif()
add_test(NAME Datasets.RadishFilesMatchTheirChecksums
         COMMAND sha256sum --check --quiet --strict ${rbpf_checksum_missing}
                 "${CMAKE_SOURCE_DIR}/datasets/radish.sha256"
         WORKING_DIRECTORY "${RBPF_DATASETS_DIR}")
# The small logs kept in datasets/radish are the shared ones, byte for byte.
add_test(NAME Datasets.KeptLogsMatchTheSharedOnes
         COMMAND sha256sum --check --quiet --strict --ignore-missing
                 "${CMAKE_SOURCE_DIR}/datasets/radish.sha256"
         WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}/datasets")

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(map)
add_subdirectory(filter)
add_subdirectory(plugin)
add_subdirectory(eval)
add_subdirectory(export)
add_subdirectory(run)
add_subdirectory(cli)
add_subdirectory(live)
add_subdirectory(annealed_ga)
add_subdirectory(baselines)
add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(benchmarks)
add_subdirectory(fuzz)
add_subdirectory(packaging)
if(RBPF_BUILD_GUI)
  add_subdirectory(gui)
endif()
