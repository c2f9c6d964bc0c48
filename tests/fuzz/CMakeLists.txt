# libFuzzer targets (configure with clang and -DAOCTOMAP_FUZZ=ON; scripts/fuzz.sh does it all).
# Each reader has its own target; fuzz_tree_plan builds trees and plans on fuzzed points.
function(aoctomap_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE aoctomap::planners aoctomap::scenes)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(format IN ITEMS Xyz Ply Pcd OctomapBt)
  string(TOLOWER ${format} lower)
  aoctomap_add_fuzzer(fuzz_${lower} fuzz_cloud_reader.cpp)
  target_compile_definitions(fuzz_${lower} PRIVATE AOCTOMAP_FUZZ_FORMAT=${format})
endforeach()
aoctomap_add_fuzzer(fuzz_movingai fuzz_movingai.cpp)
aoctomap_add_fuzzer(fuzz_tree_plan fuzz_tree_plan.cpp)
