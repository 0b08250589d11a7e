# The program as a user installs and uses it: cmake --install, the .deb, the man page and the
# bash completion, the one version, the JSON schemas. Python tests (unittest) run by Debian's
# /usr/bin/python3, which has python3-jsonschema (tools/setup installs both).
set(_tests install deb manual version schema)
foreach(_name ${_tests})
  add_test(NAME install.${_name}
           COMMAND ${DYNALIST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${_name}_test.py)
  set_tests_properties(install.${_name} PROPERTIES
    ENVIRONMENT "DYNALIST_BINARY=$<TARGET_FILE:dynalist>;DYNALIST_SOURCE_DIR=${PROJECT_SOURCE_DIR};\
DYNALIST_BUILD_DIR=${CMAKE_BINARY_DIR};DYNALIST_VERSION=${PROJECT_VERSION};\
DYNALIST_SANITIZED=$<BOOL:${DYNALIST_SANITIZE}>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
# Both run the build's install script, which writes install_manifest.txt into the build dir.
set_tests_properties(install.install install.deb PROPERTIES RESOURCE_LOCK install_script)
