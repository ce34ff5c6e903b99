# app/ — everything that touches a GPU, a window or a terminal, in separate targets:
#   image/     PNG files and golden comparison (no GL)
#   render/    the OpenGL Phong renderer: the only target that makes GL calls for the scene
#   headless/  the EGL context and the headless commands (replay, still, bench)
#   editor/    the Dear ImGui panels over the core's Document (no GL, no GLFW)
#   services/  the panels' GPU services (thumbnails, screenshots, shader reload) over the renderer,
#              shared by the window and the UI tests
#   window/    the GLFW window and its main loop
#   command_line/  one file per command: its options, checks and run
#   main.cpp   the command line: the table of commands

add_library(phong_image STATIC image/image.cpp image/panorama_thumbnail.cpp)
add_library(phong::image ALIAS phong_image)
target_include_directories(phong_image PUBLIC image)
target_link_libraries(phong_image PUBLIC phong::core PRIVATE third_party::stb phong::warnings)

add_library(phong_render STATIC
  render/drawn_model.cpp
  render/fit_samples.cpp
  render/frame_output.cpp
  render/g_buffer.cpp
  render/gbuffer_pass.cpp
  render/gl_error_log.cpp
  render/gl_info.cpp
  render/gpu_mesh.cpp
  render/image_texture.cpp
  render/lighting_pass.cpp
  render/accumulation_target.cpp
  render/model_upload.cpp
  render/offscreen_target.cpp
  render/overlay_pass.cpp
  render/pass_target.cpp
  render/phong_renderer.cpp
  render/shadow_pass.cpp
  render/measured_textures.cpp
  render/environment_textures.cpp
  render/background_pass.cpp
  render/pick_pass.cpp
  render/render_frame.cpp
  render/scene_textures.cpp
  render/scene_uniforms.cpp
  render/shader_program.cpp
  render/shader_source.cpp
  render/thumbnail_cache.cpp
  render/viewport_renderer.cpp)
add_library(phong::render ALIAS phong_render)
target_include_directories(phong_render PUBLIC render)
target_link_libraries(phong_render PUBLIC phong::core phong::image third_party::epoxy PRIVATE phong::shaders phong::warnings)

add_library(phong_headless STATIC
  headless/bench.cpp
  headless/egl_context.cpp
  headless/headless_gpu.cpp
  headless/replay.cpp
  headless/fit.cpp
  headless/fit_measured.cpp
  headless/lobe_plot.cpp
  headless/option_checks.cpp
  headless/still.cpp
  headless/export_material.cpp
  headless/export_scene.cpp)
add_library(phong::headless ALIAS phong_headless)
target_include_directories(phong_headless PUBLIC headless)
target_link_libraries(phong_headless PUBLIC phong::render third_party::egl PRIVATE phong::warnings)

add_subdirectory(editor)

# The command line: main.cpp's table of commands, and a file per command (its options on CLI11,
# its checks, its run).
add_executable(phong-editor main.cpp
  command_line/shared_options.cpp
  command_line/output_check.cpp
  command_line/window_command.cpp
  command_line/replay_command.cpp
  command_line/render_command.cpp
  command_line/fit_command.cpp
  command_line/export_scene_command.cpp
  command_line/export_material_command.cpp
  command_line/lobe_command.cpp
  command_line/measured_commands.cpp
  command_line/bench_command.cpp)
target_include_directories(phong-editor PRIVATE command_line)
target_link_libraries(phong-editor PRIVATE phong::headless phong::window CLI11::CLI11 phong::warnings)
set_target_properties(phong-editor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_library(phong_services STATIC services/fit_job.cpp services/gpu_services.cpp)
add_library(phong::services ALIAS phong_services)
target_include_directories(phong_services PUBLIC services)
find_package(Threads REQUIRED) # the Fit panel's worker (services/fit_job.h)
target_link_libraries(phong_services PUBLIC phong::editor_ui phong::render Threads::Threads PRIVATE phong::warnings)

add_library(phong_window STATIC window/editor_window.cpp)
add_library(phong::window ALIAS phong_window)
target_include_directories(phong_window PUBLIC window)
target_link_libraries(phong_window PUBLIC phong::editor_ui phong::render PRIVATE phong::services phong::headless glfw phong::warnings)
