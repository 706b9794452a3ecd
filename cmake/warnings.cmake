# The warnings vkray's own code is built with; the build is warning-free, and
# VKRAY_WERROR=ON (CI: `make test WERROR=ON` from .ci/run) keeps it so.
# Third-party headers come in as SYSTEM includes, outside these warnings.
option(VKRAY_WERROR "Treat compiler warnings as errors" OFF)

function(vkray_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
  if(VKRAY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
