# Compiler settings shared by every dynderiv target, through one interface
# library so that warnings and sanitizers are set in one place.
add_library(dynderiv_options INTERFACE)
# Designated initializers leave defaulted members out on purpose; GCC 12's
# -Wmissing-field-initializers (part of -Wextra) would flag every such use.
target_compile_options(dynderiv_options INTERFACE -Wall -Wextra -Wpedantic
  -Wno-missing-field-initializers)
if(DYNDERIV_WERROR)
  target_compile_options(dynderiv_options INTERFACE -Werror)
endif()
if(DYNDERIV_SANITIZE)
  target_compile_options(dynderiv_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(dynderiv_options INTERFACE -fsanitize=address,undefined)
endif()
if(DYNDERIV_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets themselves
  # link -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
  target_compile_options(dynderiv_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(dynderiv_options INTERFACE -fsanitize=address,undefined)
endif()
