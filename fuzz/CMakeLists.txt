# libFuzzer harnesses of the input parsers, one executable per format, all from parser_fuzzer.cpp.
# Built by scripts/fuzz.sh with clang, ASan and UBSan; seed inputs in corpus/<harness>/.
# name, parser (see parser_fuzzer.cpp), extension the bytes are read as
set(SUPPLE_FUZZ_HARNESSES
  obj:1:.obj ply:1:.ply off:1:.off stl:1:.stl gltf:1:.gltf glb:1:.glb
  xyz:2:.xyz pts:2:.pts pcd:2:.pcd ply_points:2:.ply
  skeleton_json:3:.json model_json:4:.json weights:5:.safetensors)
foreach(spec ${SUPPLE_FUZZ_HARNESSES})
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 name)
  list(GET parts 1 parser)
  list(GET parts 2 ext)
  add_executable(fuzz_${name} parser_fuzzer.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE SUPPLE_FUZZ_PARSER=${parser} SUPPLE_FUZZ_EXTENSION="${ext}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE supple_io)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
