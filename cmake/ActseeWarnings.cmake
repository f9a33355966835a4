# Warning flags shared by every actsee target: actsee_set_warnings(<target>).
function(actsee_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(ACTSEE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
