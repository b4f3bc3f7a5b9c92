include(GoogleTest)
set(RBPF_DATASETS_DIR "${CMAKE_SOURCE_DIR}/../shared/datasets" CACHE PATH
    "The shared datasets folder (radish/ ...)")
if(NOT EXISTS "${RBPF_DATASETS_DIR}/radish/aces.clf.gz")
  message(FATAL_ERROR "RBPF_DATASETS_DIR=${RBPF_DATASETS_DIR} has no radish/aces.clf.gz; "
                      "point it at ../shared/datasets")
endif()
# The logs the quoted figures were measured on (datasets/README.md).
add_test(NAME Datasets.RadishFilesMatchTheirChecksums
         COMMAND sha256sum --check --quiet --strict "${CMAKE_SOURCE_DIR}/datasets/radish.sha256"
         WORKING_DIRECTORY "${RBPF_DATASETS_DIR}")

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
if(RBPF_BUILD_GUI)
  add_subdirectory(gui)
endif()
