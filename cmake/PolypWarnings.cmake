# polyp_target_warnings(<target>): the house warning set; errors when POLYP_WERROR is on (ci preset).
function(polyp_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  if(POLYP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    if(POLYP_SANITIZE)
      # At -O1 with the sanitizers GCC 12 reports maybe-uninitialized inside CGAL's and OpenMesh's
      # headers (false positives); the Release ci build still treats it as an error.
      target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()
