# One warnings target every project target links: -Wall -Wextra and friends, no exceptions.
add_library(shade_warnings INTERFACE)
target_compile_options(shade_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(DEFINED ENV{CI} OR SHADE_WERROR)
  target_compile_options(shade_warnings INTERFACE -Werror)
endif()
