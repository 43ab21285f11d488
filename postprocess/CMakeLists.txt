# intusph-post: a Python package (postprocess/intusph_post: runs, metrics, commands, report,
# cli); build/bin/intusph-post runs it under the interpreter that has Debian's numpy,
# matplotlib, vtk and yaml (/usr/bin/python3 unless INTUSPH_PYTHON says otherwise).
find_program(INTUSPH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT INTUSPH_PYTHON)
  find_program(INTUSPH_PYTHON NAMES python3)
endif()
set(INTUSPH_POST_PATH ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(intusph-post.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/intusph-post @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# The installed launcher finds the package relative to itself.
configure_file(intusph-post-installed.in ${CMAKE_CURRENT_BINARY_DIR}/intusph-post @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/intusph-post DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY intusph_post DESTINATION ${CMAKE_INSTALL_DATADIR}/intusph/python
        PATTERN "__pycache__" EXCLUDE)

# The package on Debian's sys.path: a .pth file in PREFIX/lib/python3/dist-packages naming
# PREFIX/share/intusph/python, written at install time so that it names the prefix the files
# really go to (cmake --install --prefix, or /usr in the .deb).
install(CODE "
  set(pth_dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages\")
  file(MAKE_DIRECTORY \"\${pth_dir}\")
  file(WRITE \"\${pth_dir}/intusph_post.pth\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/intusph/python\\n\")
  message(STATUS \"Installing: \${pth_dir}/intusph_post.pth\")
")
