cmake_minimum_required(VERSION 3.18)
project(supple VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SUPPLE_BUILD_TESTS "Build the unit tests" ON)
option(SUPPLE_WITH_TORCH "Build the networks, training and extraction (needs LibTorch)" ON)
option(SUPPLE_FUZZ "Build the libFuzzer harnesses of the input parsers (needs clang)" OFF)
set(SUPPLE_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (scripts/sanitize.sh)")

include(cmake/Dependencies.cmake)
# FindOpenVDB changes the default library type; supple builds one self-contained binary.
set(BUILD_SHARED_LIBS OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(SUPPLE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SUPPLE_SANITIZE)
  add_compile_options(-fsanitize=${SUPPLE_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SUPPLE_SANITIZE})
endif()
option(SUPPLE_NATIVE "Optimize for this machine's CPU (-march=native)" ON)
if(SUPPLE_NATIVE)
  add_compile_options(-march=native)
endif()

# One library per pipeline stage; data flows io -> geometry -> profile.
add_library(supple_core INTERFACE)
target_include_directories(supple_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(supple_core INTERFACE Eigen3::Eigen)

add_library(supple_io
  src/io/atomic_output.cpp
  src/io/declared_counts.cpp
  src/io/file_access.cpp
  src/io/mesh_reader.cpp
  src/io/model_description.cpp
  src/io/npy_format.cpp
  src/io/obj_reader.cpp
  src/io/point_cloud_reader.cpp
  src/io/skinned_export.cpp
  src/io/png_writer.cpp
  src/io/ply_writer.cpp
  src/io/skeleton_json.cpp
  src/io/weight_file.cpp)
target_link_libraries(supple_io PUBLIC supple_core PRIVATE Open3D::Open3D supple::assimp supple::stb supple::tinygltf tinyobjloader::tinyobjloader
  nlohmann_json::nlohmann_json)

add_library(supple_geometry
  src/geometry/canonical_frame.cpp
  src/geometry/primitive_shapes.cpp
  src/geometry/surface_sampling.cpp
  src/geometry/triangle_distance.cpp
  src/geometry/winding_number.cpp)
target_link_libraries(supple_geometry PUBLIC supple_core)
# the winding number's sums vectorize only when sqrt need not set errno (its inputs are > 0)
set_source_files_properties(src/geometry/winding_number.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# Open3D (ball pivoting, k-d trees) stays behind this one library
add_library(supple_point_surface src/geometry/point_surface.cpp src/geometry/mirror_plane.cpp)
target_link_libraries(supple_point_surface PUBLIC supple_core PRIVATE supple_geometry Open3D::Open3D)

add_library(supple_profile
  src/profile/spherical_profile.cpp
  src/profile/spherical_profile_reference.cpp
  src/profile/profile_inverse.cpp
  src/profile/cartesian_profile.cpp
  src/profile/coverage.cpp
  src/profile/profile_noise.cpp
  src/profile/image_pooling.cpp
  src/profile/point_splat.cpp
  src/profile/zoom_view.cpp)
target_link_libraries(supple_profile PUBLIC supple_geometry PRIVATE TBB::tbb)

add_library(supple_heatmap src/heatmap/joint_heatmap.cpp)
target_link_libraries(supple_heatmap PUBLIC supple_core)

add_library(supple_metrics src/metrics/skeleton_metrics.cpp)
target_link_libraries(supple_metrics PUBLIC supple_core)

add_library(supple_skeleton src/skeleton/skeleton_assembly.cpp src/skeleton/joint_map_skeleton.cpp src/skeleton/view_combination.cpp src/skeleton/anatomical_sides.cpp src/skeleton/joint_containment.cpp src/skeleton/collapsed_tips.cpp src/skeleton/limb_centring.cpp src/skeleton/metacarpal_row.cpp src/skeleton/bone_offsets.cpp src/skeleton/chain_fractions.cpp
  src/skeleton/mirror_symmetry.cpp src/skeleton/limb_pairs.cpp src/skeleton/zoom_refinement.cpp src/skeleton/extract_pipeline.cpp)
target_link_libraries(supple_skeleton PUBLIC supple_heatmap supple_category supple_profile PRIVATE supple_point_surface)

add_library(supple_category src/category/category_layout.cpp src/category/bone_lengths.cpp)
target_link_libraries(supple_category PUBLIC supple_core)

add_library(supple_synth
  src/synth/shape_source.cpp
  src/synth/makehuman_model.cpp
  src/synth/makehuman_clothes.cpp
  src/synth/hair_volumes.cpp
  src/synth/human_generator.cpp
  src/synth/implicit_surface.cpp
  src/synth/quadruped_generator.cpp
  src/synth/mesh_augment.cpp)
target_link_libraries(supple_synth PUBLIC supple_category supple_geometry
  PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader OpenVDB::openvdb)

add_library(supple_skinning src/skinning/skin_weights.cpp)
target_link_libraries(supple_skinning PUBLIC supple_core PRIVATE supple_geometry TBB::tbb)

add_library(supple_visual src/visual/colormap.cpp src/visual/drawing.cpp src/visual/profile_picture.cpp src/visual/mesh_render.cpp)
target_link_libraries(supple_visual PUBLIC supple_core)

add_library(supple_train_data src/train/training_sample.cpp src/train/learning_rate_schedule.cpp src/train/training_log.cpp)
target_link_libraries(supple_train_data PUBLIC supple_synth supple_heatmap supple_profile PRIVATE supple_io)

# LibTorch is optional: geometry, profiles, the generator and their tests build without it.
if(SUPPLE_WITH_TORCH)
  find_package(Torch QUIET)
endif()
if(Torch_FOUND)
  add_library(supple_nn src/nn/backbone.cpp src/nn/module_weights.cpp src/nn/torch_networks.cpp)
  target_link_libraries(supple_nn PUBLIC ${TORCH_LIBRARIES} supple_core supple_skeleton supple_io PRIVATE nlohmann_json::nlohmann_json)
  add_library(supple_train src/train/trainer.cpp)
  target_link_libraries(supple_train PUBLIC supple_nn supple_train_data PRIVATE nlohmann_json::nlohmann_json)
endif()

add_executable(supple
  apps/supple/main.cpp
  apps/supple/convert_command.cpp
  apps/supple/coverage_command.cpp
  apps/supple/bench_command.cpp
  apps/supple/generate_command.cpp
  apps/supple/skin_command.cpp)
target_link_libraries(supple PRIVATE supple_io supple_geometry supple_profile supple_visual supple_skinning supple_synth
  CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
set_target_properties(supple PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(Torch_FOUND)
  target_sources(supple PRIVATE apps/supple/train_command.cpp apps/supple/extract_command.cpp
    apps/supple/eval_command.cpp apps/supple/bench_nn_command.cpp)
  target_link_libraries(supple PRIVATE supple_train supple_metrics)
  target_compile_definitions(supple PRIVATE SUPPLE_HAVE_TORCH)
endif()

if(SUPPLE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SUPPLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
