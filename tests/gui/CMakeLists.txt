# GUI tests: the real MainWindow driven through its public API, under a virtual X server.
# One CTest entry per test group, each `xvfb-run -a <exe> --gtest_filter=...`.
add_executable(gui_tests MainWindow_test.cpp MainWindowFiles_test.cpp MainWindowLive_test.cpp
                         ParamForm_test.cpp StudioCommandLine_test.cpp
                         MainWindowShortcuts_test.cpp MainWindowStaleState_test.cpp
                         MainWindowLayout_test.cpp)
rbpf_target_defaults(gui_tests)
set_target_properties(gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(gui_tests PRIVATE rbpf_studio_gui mrpt::maps mrpt::obs Qt5::Test GTest::gtest_main)
target_include_directories(gui_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests/support")
target_compile_definitions(gui_tests PRIVATE
  RBPF_DATASETS_DIR="${RBPF_DATASETS_DIR}"
  RBPF_HAVE_LARGE_LOGS=${RBPF_HAVE_LARGE_LOGS}
  RBPF_PLUGIN_DIR="${RBPF_PLUGIN_OUTPUT_DIR}"
  RBPF_GUI_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots"
  RBPF_STUDIO_EXE="$<TARGET_FILE:rbpf-studio>")
add_dependencies(gui_tests rbpf-studio)
find_program(RBPF_XVFB_RUN xvfb-run)
if(RBPF_XVFB_RUN)
  set(gui_launcher ${RBPF_XVFB_RUN} -a)
  set(gui_platform xcb)
else()
  message(WARNING "xvfb-run not found (packaging/debian-packages.txt lists xvfb): "
                  "the GUI tests run on Qt's offscreen platform instead")
  set(gui_launcher)
  set(gui_platform offscreen)
endif()
foreach(group MainWindowTest.OpenStepAndSeekBack MainWindowTest.SwitchFilter MainWindowTest.Export
              MainWindowTest.BadFileShowsDialog MainWindowTest.FrameRateAtFullSpeed
              MainWindowTest.CompareInLockstep MainWindowTest.ScanDrawnOnTheMapWalls
              MainWindowTest.IntelMidRunScoresAgainstGroundTruth
              MainWindowTest.ErrorPlotFollowsTheReferenceAndAClickSeeksThere
              MainWindowTest.MapHasAScaleBarALegendAGridAndZoomButtons
              MainWindowTest.InputWarningsAreShownInTheWindow
              MainWindowTest.LargestLogKeepsTheWindowResponsive
              MainWindowTest.RealTimePacingFollowsTheSpeed
              MainWindowTest.RealTimePacingPlaysOnWhereTheLogsClockJumps
              MainWindowTest.SelectedParticleShowsItsMatchRegionAndGaussian
              MainWindowTest.ParticlesAreClickableAtEveryZoom
              MainWindowTest.ScanInspectorMarksNoReturnAndInvalidBeams
              MainWindowTest.ALogCutShortOpensWithWhatWasReadable
              MainWindowTest.ASavedSessionOpensAgainAndGoesOnAsTheRunItWasSavedFrom
              LiveWindowTest.SimulatedRobotDrivenByKeysAndPadStopsOnRelease
              LiveWindowTest.TourFromTheMenuEndsTheSessionAndSavesTheMap
              LiveWindowTest.ClosingTheWindowMidSessionSavesEverything
              LiveWindowTest.TeleopIntoAWallStopsAtItWithTheBumperShown
              LiveWindowTest.ClosingTheWindowWhileDrivingSavesEverything
              LiveWindowTest.DevicesThatDoNotAnswerGiveADialog
              LiveWindowTest.StoppedSessionCountsTheStepsItRecorded
              LiveWindowTest.ALiveSessionEndsTheComparisonOfTheLogBefore
              LiveWindowTest.ALiveConfigsFilterAndDurationAreThoseRun
              LiveWindowTest.AFailedLiveStartKeepsTheLogShown
              MainWindowFilesTest.DragEnterAcceptsOnlyLocalFiles MainWindowFilesTest.DropOpensLogs
              MainWindowFilesTest.DropOfNonLogShowsDialog
              MainWindowFilesTest.OpenDialogOpensTheTypedPath
              MainWindowFilesTest.ExportDialogsWriteDecodableFiles
              MainWindowFilesTest.SettingsComeBackInTheNextWindow
              MainWindowFilesTest.RecentFilesMostRecentFirstAtMostEight
              MainWindowFilesTest.MapImageShowsTheExportedGrid
              MainWindowFilesTest.TheMapRedrawnTileByTileIsTheWholeMapRedrawn
              ParamFormTest.* StudioCommandLine.* MainWindowShortcutsTest.*
              MainWindowStaleStateTest.*)
  if(group IN_LIST RBPF_LARGE_LOG_TESTS)
    continue()  # left out without the larger logs (tests/CMakeLists.txt)
  endif()
  add_test(NAME gui.${group} COMMAND ${gui_launcher} $<TARGET_FILE:gui_tests> --gtest_filter=${group})
  set_tests_properties(gui.${group} PROPERTIES
    ENVIRONMENT "RBPF_PLUGIN_PATH=;QT_QPA_PLATFORM=${gui_platform}" TIMEOUT 300)
endforeach()
# The window's size on a 1366 x 768 laptop screen.
if(RBPF_XVFB_RUN)
  set(laptop_launcher ${gui_launcher} -s "-screen 0 1366x768x24")
else()
  set(laptop_launcher)
endif()
add_test(NAME gui.MainWindowLayoutTest.OnALaptopScreen
         COMMAND ${laptop_launcher} $<TARGET_FILE:gui_tests> --gtest_filter=MainWindowLayoutTest.*)
set_tests_properties(gui.MainWindowLayoutTest.OnALaptopScreen PROPERTIES
  ENVIRONMENT "RBPF_PLUGIN_PATH=;QT_QPA_PLATFORM=${gui_platform}" TIMEOUT 300)
# The filter-switch and compare tests load the plugins from the build tree.
foreach(plugin rbpf_plugin_annealed_ga rbpf_plugin_gaussian_resampling)
  if(TARGET ${plugin})
    add_dependencies(gui_tests ${plugin})
  endif()
endforeach()
