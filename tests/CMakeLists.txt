# The test suite: GoogleTest through ctest. Core tests need nothing but the CPU; the renderer
# and UI tests make their own EGL context and skip only where no EGL display exists at all.
add_library(phong_test_support STATIC support/test_paths.cpp)
target_include_directories(phong_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phong_test_support PUBLIC
  PHONG_TEST_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  PHONG_SHARED_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
target_link_libraries(phong_test_support PUBLIC GTest::gtest GTest::gtest_main PRIVATE phong::warnings)

include(GoogleTest)

add_executable(core_tests
  core/command_test.cpp
  core/mesh_test.cpp
  core/preset_test.cpp
  core/reference_test.cpp
  core/session_test.cpp)
target_link_libraries(core_tests PRIVATE phong::core phong_test_support phong::warnings)
gtest_discover_tests(core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# Renderer tests: an EGL context, no window. Mesa allocates at exit in ways LeakSanitizer reports,
# so leak checking is off for the tests that load it (ASan's other checks stay on).
add_executable(render_tests render/analytic_test.cpp render/replay_test.cpp)
target_link_libraries(render_tests PRIVATE phong::headless phong_test_support phong::warnings)
target_compile_definitions(render_tests PRIVATE PHONG_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# UI tests: the real panels with synthetic ImGui input in an EGL context.
add_executable(ui_tests ui/ui_harness.cpp ui/editor_ui_test.cpp)
target_link_libraries(ui_tests PRIVATE phong::editor_ui phong::headless phong_test_support phong::warnings)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(ui_tests TEST_PREFIX "ui." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
