# phong::shaders — the GLSL files, embedded into a small library at build time.
set(PHONG_SHADER_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/lighting.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/phong.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/phong.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/flat.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/flat.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/fragment_common.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/display.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/background.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/gbuffer.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/fullscreen.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/deferred.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/part_id.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/outline.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/accumulate.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/show_radiance.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/difference.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/texture_maps.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shadow_depth.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shadow_depth.frag)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" shader_list "${PHONG_SHADER_FILES}") # a list survives the command line this way
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} "-DINPUTS=${shader_list}" -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          -DHEADER=embedded_shaders.h -DNAMESPACE=phong::shaders -DTYPE=EmbeddedShader
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${PHONG_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)
add_library(phong_shaders STATIC ${generated} embedded_shaders.h)
add_library(phong::shaders ALIAS phong_shaders)
target_include_directories(phong_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Where a developer build reloads the files from (--shader-dir overrides it).
target_compile_definitions(phong_shaders INTERFACE PHONG_SHADER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
