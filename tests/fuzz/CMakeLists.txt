# Fuzzing harnesses (cmake -DINTUSPH_FUZZ=ON with clang): one libFuzzer executable per
# reader, in build-fuzz/bin/fuzz_<reader>; tests/fuzz/run runs each on its corpus.
set(INTUSPH_FUZZ_READERS case_yaml params_yaml answer_file indat ipart vtu analytic_csv checkpoint)
set(reader_id 1)
foreach(reader ${INTUSPH_FUZZ_READERS})
  add_executable(fuzz_${reader} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE INTUSPH_FUZZ_READER=${reader_id})
  target_link_libraries(fuzz_${reader} PRIVATE intusph_gen intusph_analytic intusph_solver intusph_io)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  math(EXPR reader_id "${reader_id} + 1")
endforeach()
