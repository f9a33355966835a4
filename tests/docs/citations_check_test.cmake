# cmake/CheckCitations.cmake on two small trees written here: a clean one it must pass, and one
# with every citation form it must list by file:line, beside build outputs and a binary file
# holding the same words that it must skip. The words are assembled at run time so that this
# file is not itself a citation.
#   cmake -DCHECK=cmake/CheckCitations.cmake -DWORK_DIR=<scratch> -P citations_check_test.cmake
set(D "DESIGN")
set(S "STYLE")
set(i "issue")
set(I "Issue")

file(REMOVE_RECURSE "${WORK_DIR}")

# Clean: our own docs/design.md and docs/style.md, a tissue, a tracker without a number.
file(WRITE "${WORK_DIR}/clean/docs/a.md"
     "See docs/design.md section 3 and docs/style.md.\n"
     "A t${i} 3 cm thick; the ${i} tracker; ${i}s, 3 of them.\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK_DIR}/clean -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the clean tree failed the check:\n${out}")
endif()

# Dirty: one citation of each form, at known lines.
set(dirty "${WORK_DIR}/dirty")
file(WRITE "${dirty}/docs/x.md" "# Title\n(${D}.md section 3)\n")
file(WRITE "${dirty}/src/y.h"
     "// The tiers (${S}.md).\n#pragma once\n// A rule (${i} 17).\nint x;\n// A rule (${i}\n// 14).\n")
file(WRITE "${dirty}/z.txt" "${I}s 5 and 7 ask it.\n")
file(WRITE "${dirty}/w.cmake" "set(a \"b;c\") # [${i} 7.3\n")
# Build outputs and a binary file with the same words: skipped.
file(WRITE "${dirty}/build/default/out.txt" "${D}.md\n")
file(WRITE "${dirty}/sub/out/CMakeCache.txt" "${D}.md\n")
file(WRITE "${dirty}/sub/out/gen.h" "// ${i} 5\n")
file(WRITE "${dirty}/python/__pycache__/m.pyc" "${i} 15\n")
execute_process(COMMAND printf "x\\000y ${S}.md\\n" OUTPUT_FILE "${dirty}/bin.dat")
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${dirty} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "the tree with citations passed the check:\n${out}")
endif()
foreach(expected "docs/x.md:2: " "src/y.h:1: " "src/y.h:3: " "src/y.h:5: " "z.txt:1: "
                 "w.cmake:1: " "6 citation(s)")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check did not report '${expected}':\n${out}")
  endif()
endforeach()
foreach(skipped "build/" "sub/out" "__pycache__" "bin.dat")
  string(FIND "${out}" "${skipped}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the check reported '${skipped}', which it must skip:\n${out}")
  endif()
endforeach()
message(STATUS "the check passes the clean tree and lists the 6 citations of the other")
