# What `cmake --install` puts under the prefix, the man page and bash completion generated for
# it, and the Debian package (`cpack -G DEB` in the build directory). The installed program
# reads nothing from the checkout: the decks and schemas are data for its users.
include(GNUInstallDirs)

# The man page and the bash completion: tools/cli-reference walks the built program's --help
# and fills in the hand-written docs/man/dynalist.1.in. Debian's /usr/bin/python3 first (the
# one with python3-jsonschema for the tests), else any python3 on PATH. Without one, only the
# dynalist target builds (tools/dynalist); the rest of the build stops and says why.
find_program(DYNALIST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(DYNALIST_PYTHON NAMES python3)
set(_man ${CMAKE_BINARY_DIR}/dynalist.1)
set(_completion ${CMAKE_BINARY_DIR}/dynalist.bash-completion)
if(DYNALIST_PYTHON)
  add_custom_command(
    OUTPUT ${_man} ${_completion}
    COMMAND ${DYNALIST_PYTHON} ${PROJECT_SOURCE_DIR}/tools/cli-reference $<TARGET_FILE:dynalist>
            --template ${PROJECT_SOURCE_DIR}/docs/man/dynalist.1.in --version ${PROJECT_VERSION}
            --man ${_man} --completion ${_completion}
    DEPENDS dynalist ${PROJECT_SOURCE_DIR}/tools/cli-reference
            ${PROJECT_SOURCE_DIR}/docs/man/dynalist.1.in
    COMMENT "Generating the man page and the bash completion from dynalist --help"
    VERBATIM)
  add_custom_target(dynalist_manual ALL DEPENDS ${_man} ${_completion})
else()
  add_custom_target(dynalist_manual ALL
    COMMAND ${CMAKE_COMMAND} -E echo
            "python3 is needed for the man page and the bash completion: tools/setup installs it"
    COMMAND ${CMAKE_COMMAND} -E false)
endif()

# bash-completion's own directory relative to the prefix (share/bash-completion/completions on
# Debian), so that --prefix moves it with everything else.
set(_completions_dir ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_get_variable(_bc_dir bash-completion completionsdir)
  pkg_get_variable(_bc_prefix bash-completion prefix)
  if(_bc_dir AND _bc_prefix)
    string(FIND "${_bc_dir}" "${_bc_prefix}/" _at)
    if(_at EQUAL 0)
      string(LENGTH "${_bc_prefix}/" _skip)
      string(SUBSTRING "${_bc_dir}" ${_skip} -1 _completions_dir)
    endif()
  endif()
endif()
set(DYNALIST_COMPLETIONS_DIR ${_completions_dir} CACHE STRING
    "Where the bash completion goes, relative to the install prefix")

install(TARGETS dynalist RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${_completion} DESTINATION ${DYNALIST_COMPLETIONS_DIR} RENAME dynalist)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs PATTERN man EXCLUDE)
install(DIRECTORY legacy/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dynalist/legacy
        FILES_MATCHING PATTERN "*.deck" PATTERN "*.json" PATTERN "README.md")
install(DIRECTORY docs/schema/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dynalist/schema)

# The Debian package: dynalist_VERSION_ARCH.deb, its Depends from dpkg-shlibdeps (dpkg-dev,
# and `file` for CPack to find the binaries). gnuplot draws the hunting plot; OpenBLAS is the
# LAPACK the listings were checked with (liblapack.so.3 and libblas.so.3 are alternatives).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME dynalist)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "the 1974 DYNALIST rail-vehicle dynamics program, card decks and all")
set(CPACK_PACKAGE_DESCRIPTION "It runs the archival card decks of DYNALIST (complex component \
mode synthesis of\nM x'' + C x' + K x = 0), prints the CDC 6600 listing byte for byte, converts \
decks to\nJSON and back, and sweeps a vehicle over speeds for its hunting (critical) speed.")
if(NOT CPACK_PACKAGE_CONTACT)
  set(CPACK_PACKAGE_CONTACT "dynalist developers <dynalist@example.org>")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot, libopenblas0-pthread | libopenblas0")
include(CPack)
