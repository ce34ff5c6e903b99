# phong::core — the model: scene, material, lights, commands, undo, sessions, presets, OBJ
# loading and the CPU reference of the lighting equation. No GL, EGL, GLFW or ImGui here.
add_library(phong_core
  src/atomic_file.cpp
  src/builtin_materials.cpp
  src/command.cpp
  src/diagnostics.cpp
  src/environment.cpp
  src/environment_lighting.cpp
  src/environment_library.cpp
  src/environment_sampling.cpp
  src/environment_sun.cpp
  src/shadow_catcher.cpp
  src/display.cpp
  src/field_schema.cpp
  src/document.cpp
  src/framing.cpp
  src/history.cpp
  src/input_file.cpp
  src/inspection.cpp
  src/json_place.cpp
  src/light.cpp
  src/light_rig.cpp
  src/lobe.cpp
  src/map_views.cpp
  src/material.cpp
  src/material_fit.cpp
  src/fit_search.cpp
  src/measured_brdf.cpp
  src/measured_fit.cpp
  src/measured_library.cpp
  src/measured_presets.cpp
  src/ngan_fits.cpp
  src/mesh_cache.cpp
  src/mesh_simplify.cpp
  src/model_file.cpp
  src/model_materials.cpp
  src/mesh_topology.cpp
  src/mtl.cpp
  src/mtl_maps.cpp
  src/normal_maps.cpp
  src/obj_text.cpp
  src/obj_export.cpp
  src/obj_loader.cpp
  src/radiance_hdr.cpp
  src/vertex_cache.cpp
  src/preset.cpp
  src/polygon_triangulation.cpp
  src/primitives.cpp
  src/property_path.cpp
  src/reference.cpp
  src/shadows.cpp
  src/glsl_export.cpp
  src/gltf_export.cpp
  src/gltf_import.cpp
  src/glb_json.cpp
  src/gltf_draco.cpp
  src/gltf_meshopt.cpp
  src/gltf_material_import.cpp
  src/gltf_materials.cpp
  src/gltf_reading.cpp
  src/gltf_data_uris.cpp
  src/three_export.cpp
  src/scene.cpp
  src/scene_inputs.cpp
  src/scene_json.cpp
  src/session.cpp
  src/tangents.cpp
  src/texture_image.cpp
  src/png_data.cpp
)
add_library(phong::core ALIAS phong_core)
target_include_directories(phong_core PUBLIC include PRIVATE src)
target_link_libraries(phong_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer draco::draco third_party::tinygltf third_party::stb ZLIB::ZLIB phong::data phong::warnings) # tinyobjloader reads MTL files, stb_image textures, data/ the shipped networks, meshoptimizer the simplified copy (and EXT_meshopt_compression), draco KHR_draco_mesh_compression
target_compile_features(phong_core PUBLIC cxx_std_20)
# The numeric loops every new scene and every fit run: the environment's prefilter (a new scene is
# lit by the built-in studio; unoptimised it takes 4 s under the sanitizers instead of 1.4) and
# the fit's search over n (80 values of n over every covered pixel, the environment's terms among
# them). Optimised in every build type; the sanitizers still instrument them.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_source_files_properties(src/environment.cpp src/environment_lighting.cpp src/material_fit.cpp src/fit_search.cpp
                              PROPERTIES COMPILE_OPTIONS "-O2")
endif()
