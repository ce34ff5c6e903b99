# libFuzzer targets for every parser of user input (the fuzz preset: clang with ASan and UBSan).
# Each feeds the same core code the program uses; seed corpora and crash regressions are in
# corpus/<target>/. `./run.sh fuzz [SECONDS]` runs them long; ctest runs each for
# PHONG_FUZZ_SECONDS (20 by default), so the test command catches regressions.
set(PHONG_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")
foreach(target session preset scene property_path obj mtl gltf export environment texture_image)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE phong::core phong::warnings)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh $<TARGET_FILE:${target}_fuzz>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${PHONG_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT 600)
endforeach()

# The window's own files (recent, autosave), through the editor's readers: the fuzz build has the
# core only, so the recent-files reader (which needs nothing but the core) is compiled in here.
add_executable(window_files_fuzz window_files_fuzz.cpp ${PROJECT_SOURCE_DIR}/app/editor/recent_files.cpp)
target_include_directories(window_files_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/app/editor)
target_link_libraries(window_files_fuzz PRIVATE phong::core phong::warnings)
target_link_options(window_files_fuzz PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz.window_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh $<TARGET_FILE:window_files_fuzz>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/window_files ${PHONG_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(fuzz.window_files PROPERTIES TIMEOUT 600)

# The OBJ target again with inputs up to 4 MiB: what the quadratic reader hid from 64 KiB inputs
# (100,000 faces around one position, 100,000 parts) is within its reach here.
add_test(NAME fuzz.obj_large
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh $<TARGET_FILE:obj_fuzz>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/obj ${PHONG_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/artifacts 4194304)
set_tests_properties(fuzz.obj_large PROPERTIES TIMEOUT 600)
