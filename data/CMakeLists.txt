# phong::data — what the project ships in data/ (the measured materials: the Neural-BRDF networks
# and the presets fitted to them), embedded into a small library at build time so the program
# needs no install folder. Files are named by their path under data/ ("measured/merl-nbrdf.json").
file(GLOB_RECURSE PHONG_DATA_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/measured/*.json)
list(SORT PHONG_DATA_FILES)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp)
string(REPLACE ";" "|" data_list "${PHONG_DATA_FILES}")
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} "-DINPUTS=${data_list}" -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          -DHEADER=phong/data/shipped_files.h -DNAMESPACE=phong::data -DTYPE=ShippedFile
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${PHONG_DATA_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding data/"
  VERBATIM)
add_library(phong_data STATIC ${generated} shipped_files.cpp include/phong/data/shipped_files.h)
add_library(phong::data ALIAS phong_data)
target_include_directories(phong_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(phong_data PUBLIC cxx_std_20)
