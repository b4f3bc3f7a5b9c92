include(GoogleTest)
set(RBPF_DATASETS_DIR "${CMAKE_SOURCE_DIR}/../shared/datasets" CACHE PATH
    "The shared datasets folder (radish/ ...)")
if(NOT EXISTS "${RBPF_DATASETS_DIR}/radish/aces.clf.gz")
  message(FATAL_ERROR "RBPF_DATASETS_DIR=${RBPF_DATASETS_DIR} has no radish/aces.clf.gz; "
                      "point it at ../shared/datasets")
endif()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(map)
add_subdirectory(filter)
add_subdirectory(plugin)
add_subdirectory(eval)
add_subdirectory(export)
add_subdirectory(cli)
