# polyp_target_warnings(<target>): the house warning set; errors when POLYP_WERROR is on (ci preset).
function(polyp_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  if(POLYP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
