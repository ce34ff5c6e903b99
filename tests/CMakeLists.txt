# The test suite: GoogleTest through ctest. Core tests need nothing but the CPU; the renderer
# and UI tests make their own EGL context and skip only where no EGL display exists at all.
add_library(phong_test_support STATIC support/test_paths.cpp)
target_include_directories(phong_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phong_test_support PUBLIC
  PHONG_TEST_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  PHONG_SHARED_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models"
  PHONG_SHARED_MEASURED_DIR="${PROJECT_SOURCE_DIR}/../shared/measured"
  PHONG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(phong_test_support PUBLIC GTest::gtest GTest::gtest_main PRIVATE phong::warnings)

include(GoogleTest)

add_executable(core_tests
  core/command_test.cpp
  core/display_test.cpp
  core/environment_test.cpp
  core/environment_sampling_test.cpp
  core/equation_views_test.cpp
  core/gltf_draco_test.cpp
  core/gltf_data_uri_test.cpp
  core/gltf_test.cpp
  core/hostile_json_test.cpp
  core/material_fit_test.cpp
  core/input_output_test.cpp
  core/materials_test.cpp
  core/measured_brdf_test.cpp
  core/measured_fit_test.cpp
  core/mesh_simplify_test.cpp
  core/mesh_test.cpp
  core/obj_reader_test.cpp
  core/preset_test.cpp
  core/reference_test.cpp
  core/session_test.cpp
  core/texture_map_test.cpp
  core/three_export_test.cpp
  core/light_rig_test.cpp
  core/model_replace_test.cpp
  core/trust_test.cpp
  core/view_changes_test.cpp)
target_link_libraries(core_tests PRIVATE phong::core phong_test_support phong::warnings third_party::stb meshoptimizer::meshoptimizer draco::draco ZLIB::ZLIB) # stb: the peer our .hdr reader is compared with; zlib deflates the PNGs the inflation check reads; meshoptimizer and draco encode what the EXT_meshopt_compression and KHR_draco_mesh_compression tests read
gtest_discover_tests(core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# Inputs that once made the OBJ reader quadratic, under a time limit far above a linear reader's
# need and far below the quadratic one's (obj_scale_test.cpp).
add_executable(core_scale_tests core/obj_scale_test.cpp)
target_link_libraries(core_scale_tests PRIVATE phong::core phong_test_support phong::warnings)
# 20 s per case in an optimised build; a Debug build (the ASan preset, about 20 times slower here)
# gets more, so that a busy machine does not fail it: the optimised run is the one that times.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(phong_scale_timeout 180)
else()
  set(phong_scale_timeout 20)
endif()
gtest_discover_tests(core_scale_tests TEST_PREFIX "core.scale." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${phong_scale_timeout})

# Renderer tests: an EGL context, no window. Mesa allocates at exit in ways LeakSanitizer reports,
# so leak checking is off for the tests that load it (ASan's other checks stay on).
add_executable(render_tests render/analytic_test.cpp render/coverage_test.cpp render/equation_views_test.cpp render/material_fit_round_trip_test.cpp render/glsl_export_test.cpp render/replay_test.cpp render/panorama_thumbnail_test.cpp render/shadow_catcher_test.cpp render/shadow_test.cpp render/texture_test.cpp render/viewport_test.cpp support/allocation_counter.cpp)
target_link_libraries(render_tests PRIVATE phong::headless phong_test_support phong::warnings)
target_compile_definitions(render_tests PRIVATE PHONG_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PHONG_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
gtest_discover_tests(render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# UI tests: the real panels with synthetic ImGui input in an EGL context.
add_executable(ui_tests ui/ui_harness.cpp ui/document_ui_test.cpp ui/editor_ui_test.cpp ui/texture_maps_ui_test.cpp ui/trust_ui_test.cpp support/allocation_counter.cpp)
target_link_libraries(ui_tests PRIVATE phong::editor_ui phong::services phong::headless phong_test_support phong::warnings)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(ui_tests TEST_PREFIX "ui." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# The real window under an Xvfb server the test starts and stops itself.
add_executable(window_tests window/xvfb_server.cpp window/window_smoke_test.cpp)
target_link_libraries(window_tests PRIVATE phong::image phong_test_support phong::warnings)
target_compile_definitions(window_tests PRIVATE PHONG_EDITOR_BINARY="$<TARGET_FILE:phong-editor>")
add_dependencies(window_tests phong-editor)
gtest_discover_tests(window_tests TEST_PREFIX "window." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 120)

# The command line's exit codes, run as a script would run it.
set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
function(phong_cli_test name code)
  cmake_parse_arguments(arg "" "STDERR;STDOUT;EMPTY_DIR;MAKE_DIR" "ARGS" ${ARGN})
  string(REPLACE ";" "|" command "$<TARGET_FILE:phong-editor>;${arg_ARGS}")
  set(defs -DCOMMAND=${command} -DEXPECT_CODE=${code})
  if(arg_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${arg_STDERR}")
  endif()
  if(arg_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${arg_STDOUT}")
  endif()
  if(arg_EMPTY_DIR)
    list(APPEND defs -DEMPTY_DIR=${arg_EMPTY_DIR})
  endif()
  if(arg_MAKE_DIR)
    list(APPEND defs -DMAKE_DIR=${arg_MAKE_DIR})
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_check.cmake)
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endfunction()

# --render reads the scene on a thread of its own while the context starts: without a context
# (glvnd pointed at no driver) a good scene exits 3, and a bad one still exits 2 with its own error.
phong_cli_test(render_without_a_context_exits_3 3 ARGS --headless --render --primitive sphere --size 32x32
  --out ${cli_out}/no-context/s.png STDERR "cannot render: no EGL" MAKE_DIR ${cli_out}/no-context)
phong_cli_test(render_input_error_comes_before_the_missing_context 2 ARGS --headless --render
  --model ${cli_out}/absent.obj --size 32x32 --out ${cli_out}/no-context-bad/s.png STDERR "absent.obj: no such file"
  EMPTY_DIR ${cli_out}/no-context-bad)
foreach(t render_without_a_context_exits_3 render_input_error_comes_before_the_missing_context)
  set_tests_properties(cli.${t} PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0;__EGL_VENDOR_LIBRARY_FILENAMES=${cli_out}/no-such-vendor.json")
endforeach()

phong_cli_test(replay_matches_goldens 0 ARGS --headless --replay ${CMAKE_CURRENT_SOURCE_DIR}/sessions/lights.json
  --out ${cli_out}/lights --size 128x128 --expect ${CMAKE_CURRENT_SOURCE_DIR}/goldens/lights STDOUT "PASS start")
phong_cli_test(replay_mismatch_exits_1 1 ARGS --headless --replay ${CMAKE_CURRENT_SOURCE_DIR}/sessions/lights.json
  --out ${cli_out}/mismatch --size 128x128 --expect ${CMAKE_CURRENT_SOURCE_DIR}/goldens/material STDOUT "FAIL ")
phong_cli_test(bad_session_exits_2 2 ARGS --headless --replay ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_session.json
  --out ${cli_out}/bad STDERR "bad_session.json: events\\[1\\]: no light with id \"nobody\"" EMPTY_DIR ${cli_out}/bad)
phong_cli_test(missing_session_exits_2 2 ARGS --headless --replay ${cli_out}/absent.json --out ${cli_out}/absent
  STDERR "absent.json: no such file" EMPTY_DIR ${cli_out}/absent)
phong_cli_test(bad_size_exits_2 2 ARGS --headless --render --out ${cli_out}/x.png --size 12by12 STDERR "--size")
phong_cli_test(unknown_flag_exits_2 2 ARGS --headless --sparkle STDERR "sparkle")
phong_cli_test(render_still 0 ARGS --headless --render --primitive cube --size 64x64 --out ${cli_out}/cube.png STDOUT "wrote")
phong_cli_test(render_with_a_light_rig 0 ARGS --headless --render --primitive sphere --lights-rig three-point --size 64x64
  --out ${cli_out}/rig.png STDOUT "wrote")
phong_cli_test(unknown_light_rig_exits_2 2 ARGS --headless --render --primitive sphere --lights-rig nowhere --size 64x64
  --out ${cli_out}/norig.png STDERR "nor a built-in light rig")
phong_cli_test(bench_prints_json 0 ARGS --headless --bench --model ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/obj/cube_no_normals.obj
  --lights 4 --size 64x64 --frames 3 STDOUT "\"median_ms\":.*\"triangles\":12")
phong_cli_test(bench_with_shadows_reuses_the_maps_at_rest 0 ARGS --headless --bench --shadows
  --model ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/obj/cube_no_normals.obj --lights 5 --size 64x64 --frames 3
  STDOUT "\"median_still_ms\":.*\"shadow_layers_drawn_still\":0,.*\"shadowed_lights\":4,\"shadows\":true")
phong_cli_test(bench_counts_triangles_exactly 0 ARGS --headless --bench --model ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/obj/concave_far.obj
  --lights 1 --size 32x32 --frames 2 STDOUT "\"triangles\":12[,}]")
phong_cli_test(no_display_falls_back_to_a_still 3 ARGS --fresh STDERR "no display")
set_tests_properties(cli.no_display_falls_back_to_a_still PROPERTIES ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;ASAN_OPTIONS=detect_leaks=0")

# Hostile paths and flags: device nodes, FIFOs, links, limits, escapes (tests/cli/hostile_cli.sh).
foreach(case out_device_untouched out_fifo_untouched out_folder_for_render out_link_followed replay_out_is_a_file
    fifo_session_refused fifo_model_named_in_session device_model_refused fifo_preset_refused msaa_over_the_gl_limit
    msaa_negative size_over_the_gl_limit max_fraction_nan frames_bounded expect_folder_missing out_is_expect_refused
    quiet_prints_errors_only escapes_control_characters escapes_file_names long_values_cut version_does_not_wrap deep_nesting_refused
    xz_quad_is_framed extreme_coordinates_framed camera_option_checked analysis_options_checked fit_options_checked
    out_is_an_input_refused outputs_never_replace_what_the_scene_reads builtin_presets_by_name empty_and_case_options fit_says_when_not_to_trust_it
    fit_of_a_large_reference_is_bounded same_named_parts_are_named_in_linear_time no_display_still_is_private unknown_part_assignment_warned
    bad_textures_still_render a_line_feed_in_an_outputs_name_stays_on_one_line)
  add_test(NAME cli.hostile.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_cli.sh ${case} $<TARGET_FILE:phong-editor> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.hostile.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endforeach()

# --export-material: GLSL compiled by glslangValidator, three.js JSON read by three's MaterialLoader,
# MTL, the options; --export: glTF checked by the Khronos glTF-Validator and assimp, OBJ+MTL by
# assimp; broken glTF models refused (tests/cli/export_cli.sh).
foreach(case glsl_compiles_with_the_material_as_constants glsl_follows_the_scenes_shading_energy_and_output
    mtl_block_of_one_material options_are_checked_before_any_work three_json_reads_back_in_threes_material_loader
    gltf_and_glb_pass_the_khronos_validator exports_read_back_in_assimp scene_export_options_are_checked_before_any_work
    broken_gltf_models_are_refused_by_name three_phong_difference_is_computed_from_threes_own_shader
    an_exported_scene_renders_as_the_scene_did gltfpack_packed_samples_draw_as_their_originals
    gltf_transform_compressed_samples_draw_as_their_originals)
  add_test(NAME cli.export.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_cli.sh ${case} $<TARGET_FILE:phong-editor> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.export.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endforeach()
# Twelve renders of real samples: 19 s in a release build, several times that under AddressSanitizer.
set_tests_properties(cli.export.gltfpack_packed_samples_draw_as_their_originals
  cli.export.gltf_transform_compressed_samples_draw_as_their_originals PROPERTIES TIMEOUT 400)

# Our renderer beside three.js in headless chromium on the shared glTF samples under the shared
# HDRs (tests/cli/peer_cli.sh, tests/js/side_by_side.sh).
foreach(case gltf_samples_look_as_in_three_under_an_hdr a_metal_roughness_texture_looks_as_in_three
    vertex_colours_look_as_in_three pbr_samples_look_as_in_three_but_for_sheen the_comparison_sees_a_diffuse_term_off_by_pi
    an_alpha_mask_cuts_as_in_three)
  add_test(NAME cli.peer.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/peer_cli.sh ${case} $<TARGET_FILE:phong-editor> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.peer.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endforeach()

# Measured materials on the command line: --fit-measured, --list-measured, --render --measured
# (tests/cli/measured_cli.sh), MERL files made at test time.
foreach(case fit_measured_prints_its_figures_and_writes_a_preset fit_measured_options_and_bad_sources_are_refused
    a_merl_file_made_here_is_fitted_as_a_lambertian list_measured_names_the_hundred render_measured_refuses_what_it_cannot_draw
    render_measured_under_an_environment_converges)
  add_test(NAME cli.measured.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/measured_cli.sh ${case} $<TARGET_FILE:phong-editor> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.measured.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endforeach()
# Seven converged renders of a measured BRDF: 119 s alone under AddressSanitizer, at the edge of 120.
set_tests_properties(cli.measured.render_measured_under_an_environment_converges PROPERTIES TIMEOUT 400)

# Benchmarks (not tests): tests/bench/*.sh run them.
add_executable(obj_load_bench bench/obj_load_bench.cpp)
target_link_libraries(obj_load_bench PRIVATE phong::core phong::warnings)
# Google Benchmark (libbenchmark-dev, which third_party/install-deps.sh installs); built when found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(set_event_gbench bench/set_event_gbench.cpp)
  target_link_libraries(set_event_gbench PRIVATE phong::core benchmark::benchmark phong::warnings)
endif()
# The vertex-cache orderings side by side (Forsyth's from core/src, meshoptimizer's).
add_executable(vertex_order_bench bench/vertex_order_bench.cpp)
target_include_directories(vertex_order_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(vertex_order_bench PRIVATE phong::headless meshoptimizer::meshoptimizer phong::warnings)
add_executable(egl_startup_bench bench/egl_startup_bench.cpp)
target_link_libraries(egl_startup_bench PRIVATE phong::headless phong::warnings)
