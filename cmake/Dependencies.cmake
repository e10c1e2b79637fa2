# Every dependency is a Debian package (scripts/install-deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

find_package(assimp REQUIRED)
add_library(supple::assimp INTERFACE IMPORTED)
if(TARGET assimp::assimp)
  target_link_libraries(supple::assimp INTERFACE assimp::assimp)
else()
  target_include_directories(supple::assimp INTERFACE ${ASSIMP_INCLUDE_DIRS})
  target_link_libraries(supple::assimp INTERFACE ${ASSIMP_LIBRARIES})
endif()

find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
add_library(supple::stb INTERFACE IMPORTED)
target_include_directories(supple::stb INTERFACE ${STB_INCLUDE_DIR})

find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
add_library(supple::tinygltf INTERFACE IMPORTED)
target_include_directories(supple::tinygltf INTERFACE ${TINYGLTF_INCLUDE_DIR})

find_package(tinyobjloader CONFIG QUIET)
if(NOT TARGET tinyobjloader::tinyobjloader)
  find_library(TINYOBJLOADER_LIBRARY tinyobjloader_double tinyobjloader REQUIRED)
  add_library(tinyobjloader::tinyobjloader UNKNOWN IMPORTED)
  set_target_properties(tinyobjloader::tinyobjloader PROPERTIES IMPORTED_LOCATION ${TINYOBJLOADER_LIBRARY})
endif()

list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB /usr/lib/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

find_package(Open3D REQUIRED)
