find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(supple_tests
  category/category_layout_test.cpp
  core/skeleton_test.cpp
  category/bone_lengths_test.cpp
  geometry/canonical_frame_test.cpp
  geometry/mirror_geometry_test.cpp
  geometry/mirror_plane_test.cpp
  heatmap/joint_heatmap_test.cpp
  geometry/point_grid_test.cpp
  geometry/surface_sampling_test.cpp
  geometry/triangle_distance_test.cpp
  geometry/winding_number_test.cpp
  io/mesh_reader_test.cpp
  metrics/skeleton_metrics_test.cpp
  io/npy_format_test.cpp
  io/skeleton_json_test.cpp
  io/ply_writer_test.cpp
  io/atomic_output_test.cpp
  io/skinned_export_test.cpp
  io/point_cloud_reader_test.cpp
  io/declared_counts_test.cpp
  io/model_description_test.cpp
  io/obj_reader_test.cpp
  io/weight_file_test.cpp
  geometry/point_surface_test.cpp
  profile/point_splat_test.cpp
  profile/spherical_profile_test.cpp
  skeleton/skeleton_assembly_test.cpp
  skeleton/joint_map_skeleton_test.cpp
  skeleton/view_combination_test.cpp
  skeleton/anatomical_sides_test.cpp
  skeleton/joint_containment_test.cpp
  skeleton/collapsed_tips_test.cpp
  skeleton/limb_centring_test.cpp
  skeleton/metacarpal_row_test.cpp
  skeleton/bone_offsets_test.cpp
  skeleton/chain_fractions_test.cpp
  skeleton/mirror_symmetry_test.cpp
  skeleton/limb_pairs_test.cpp
  skeleton/extract_pipeline_test.cpp
  skeleton/zoom_refinement_test.cpp
  profile/zoom_view_test.cpp
  train/learning_rate_schedule_test.cpp
  train/training_sample_test.cpp
  train/training_log_test.cpp
  synth/human_generator_test.cpp
  synth/makehuman_clothes_test.cpp
  synth/hair_volumes_test.cpp
  synth/implicit_surface_test.cpp
  synth/quadruped_generator_test.cpp
  synth/mesh_augment_test.cpp
  synth/shape_source_test.cpp
  profile/profile_noise_test.cpp
  profile/profile_inverse_test.cpp
  profile/cartesian_profile_test.cpp
  profile/coverage_test.cpp
  skinning/skin_weights_test.cpp
  visual/profile_picture_test.cpp)
target_link_libraries(supple_tests PRIVATE supple_io supple_geometry supple_profile supple_visual supple_category supple_synth supple_heatmap supple_metrics supple_skeleton supple_skinning supple_point_surface supple_train_data TBB::tbb GTest::gtest_main)
target_compile_definitions(supple_tests PRIVATE SUPPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SUPPLE_BINARY="$<TARGET_FILE:supple>")
add_dependencies(supple_tests supple)
gtest_discover_tests(supple_tests DISCOVERY_TIMEOUT 60)

# the networks, and the CLI tests (they train, extract and evaluate), need the LibTorch build
if(Torch_FOUND)
  add_test(NAME cli_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:supple> ${PROJECT_SOURCE_DIR})
  add_test(NAME export_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_test.sh $<TARGET_FILE:supple> ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR}/tools)
  add_test(NAME accuracy_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/accuracy_test.sh $<TARGET_FILE:supple> ${PROJECT_SOURCE_DIR})

  add_executable(supple_nn_tests nn/backbone_test.cpp nn/module_weights_test.cpp train/trainer_test.cpp)
  target_link_libraries(supple_nn_tests PRIVATE supple_train GTest::gtest_main)
  target_compile_definitions(supple_nn_tests PRIVATE SUPPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(supple_nn_tests DISCOVERY_TIMEOUT 120)
endif()
