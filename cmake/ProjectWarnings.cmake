# The project's own code builds warning-free with -Wall -Wextra -Wpedantic on GCC;
# HYPERSPRING_WERROR=ON (CI) turns every warning in it into an error. Third-party
# headers (Eigen, Box2D, GoogleTest, pybind11) come in through imported targets,
# which CMake includes as SYSTEM, so their own warnings do not count. A proven
# false positive from Eigen is suppressed locally, with a comment, where it appears.
option(HYPERSPRING_WERROR "Treat warnings in the project's own code as errors" OFF)

function(hyperspring_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(HYPERSPRING_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
