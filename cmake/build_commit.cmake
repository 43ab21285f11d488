# Run at every build (cmake -P): writes OUT, the commit the build's sources are at, for
# summary.json and the provenance lines. OUT is rewritten only when the commit changed, so an
# unchanged checkout recompiles nothing; configure-time capture went stale at the first commit.
execute_process(COMMAND git describe --always --dirty --abbrev=12 WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(text "// Generated at build time by cmake/build_commit.cmake.\nnamespace intusph {\nconst char* intusph_commit() {\n  return \"${commit}\";\n}\n} // namespace intusph\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
