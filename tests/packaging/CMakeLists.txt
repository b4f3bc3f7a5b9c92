# The product as a user installs it: cmake --install into a prefix, and the Debian package.
add_test(NAME Packaging.InstallsIntoAPrefixAndRuns
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install-and-run.sh" "${CMAKE_BINARY_DIR}"
                 "${CMAKE_SOURCE_DIR}")
add_test(NAME Packaging.DebianPackageHoldsTheProduct
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/deb-contents.sh" "${CMAKE_BINARY_DIR}")
set_tests_properties(Packaging.InstallsIntoAPrefixAndRuns Packaging.DebianPackageHoldsTheProduct
                     PROPERTIES TIMEOUT 600)
