# phong::editor_ui — the Dear ImGui panels over the core's Document. No GL and no GLFW here:
# the window (app/window) and the UI tests provide the ImGui backends and EditorServices.
add_library(phong_editor_ui STATIC
  app_paths.cpp
  compare.cpp
  confirmations.cpp
  edit_widgets.cpp
  editor_context.cpp
  editor_ui.cpp
  file_actions.cpp
  file_browser.cpp
  file_browser_dialog.cpp
  fit_panel.cpp
  folder_listing.cpp
  frame_settling.cpp
  history_panel.cpp
  message_log.cpp
  inspector_panel.cpp
  lighting_panel.cpp
  lobe_panel.cpp
  material_panel.cpp
  texture_maps_section.cpp
  measured_section.cpp
  measured_presets_group.cpp
  parts_panel.cpp
  presets_panel.cpp
  recent_files.cpp
  scene_file.cpp
  session_panel.cpp
  view_panel.cpp
  viewport_input.cpp
  workspace.cpp
  workspace_file.cpp)
add_library(phong::editor_ui ALIAS phong_editor_ui)
target_include_directories(phong_editor_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phong_editor_ui PUBLIC phong::core third_party::imgui PRIVATE phong::warnings)
