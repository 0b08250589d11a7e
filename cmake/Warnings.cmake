# One place for the warning set; every dynalist target links dynalist_warnings.
add_library(dynalist_warnings INTERFACE)
target_compile_options(dynalist_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  $<$<BOOL:${DYNALIST_WERROR}>:-Werror>
  # GCC 12 at -O2 reports std::string concatenations as overlapping memcpy (GCC bug 105329,
  # a false positive inside libstdc++); it would fail every -Werror release build.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

if(DYNALIST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(DYNALIST_FUZZ)
  # Every library is instrumented for coverage; the fuzz targets add the libFuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
