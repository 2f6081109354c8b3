# libFuzzer harnesses of the readers: clang only (-fsanitize=fuzzer), with ASan and UBSan.
# scripts/fuzz.sh configures a build with them and runs each for a while.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FEATURELINES_BUILD_FUZZERS needs clang (CXX=clang++); this is "
                      "${CMAKE_CXX_COMPILER_ID}")
endif()
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_library(featurelines_fuzz_readers STATIC ${FEATURELINES_READER_SOURCES}
            ${PROJECT_SOURCE_DIR}/lib/src/internal/large_buffers.cpp)
target_include_directories(featurelines_fuzz_readers PUBLIC
  ${PROJECT_SOURCE_DIR}/lib/include ${PROJECT_SOURCE_DIR}/lib/src)
target_link_libraries(featurelines_fuzz_readers PUBLIC OpenMeshCore)
target_compile_options(featurelines_fuzz_readers PUBLIC -g -O1 ${sanitizers}
                       -fsanitize=fuzzer-no-link)
set(readers ply off obj text las)  # FUZZ_READER 1..5
foreach(reader IN LISTS readers)
  list(FIND readers ${reader} number)
  math(EXPR number "${number} + 1")
  add_executable(fuzz_${reader} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE FUZZ_READER=${number})
  target_link_libraries(fuzz_${reader} PRIVATE featurelines_fuzz_readers)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer ${sanitizers})
endforeach()
