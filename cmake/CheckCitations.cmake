# Fails, listing file:line, where a text file of the source tree cites a document a person
# who clones the repository does not have: the shared design and style files (upper-case
# names; ours are docs/design.md and docs/style.md) or a tracker entry by number.
# No git needed: it walks the tree, skipping only build outputs (a folder holding
# CMakeCache.txt, BINARY_DIR, runs/, reports/, .cache/, __pycache__, .git) and binary files.
#   cmake -DSOURCE_DIR=<tree> [-DBINARY_DIR=<build>] -P cmake/CheckCitations.cmake
cmake_minimum_required(VERSION 3.16)

if(NOT SOURCE_DIR)
  get_filename_component(SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
if(BINARY_DIR)
  get_filename_component(BINARY_DIR "${BINARY_DIR}" ABSOLUTE)
endif()

# A citation: the outside design or style file, or "issue"/"issues" and a number (on the same
# line, or the number opening the next line after a comment marker). The character before
# "issue" must not be a letter (a longer word ending in "issue", then a number, is no
# citation).
set(_design "DESIGN[.]md|STYLE[.]md")
set(_tracker "(^|[^A-Za-z])[Ii]ssues?([ \t]+|[ \t]*\n[ \t]*(//|#|[*])?[ \t]*)[0-9]")
set(_citation "${_design}|${_tracker}")

set(_found "")
set(_count 0)

# Appends "file:line: text" for every citation in `content` of file `path`.
function(_actsee_report_file path content)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${path}")
  set(offset 0)  # where the search goes on, in content
  while(TRUE)
    string(SUBSTRING "${content}" ${offset} -1 rest)
    string(REGEX MATCH "${_citation}" match "${rest}")
    if(match STREQUAL "")
      break()
    endif()
    string(FIND "${rest}" "${match}" pos)
    # The tracker form may start with the character before "issue": step over it.
    if(NOT match MATCHES "^(DESIGN|STYLE|[Ii]ssue)")
      math(EXPR pos "${pos} + 1")
    endif()
    math(EXPR at "${offset} + ${pos}")
    string(SUBSTRING "${content}" 0 ${at} before)
    string(FIND "${before}" "\n" line_start REVERSE)
    math(EXPR line_start "${line_start} + 1")
    string(REGEX REPLACE "[^\n]" "" newlines "${before}")
    string(LENGTH "${newlines}" line)
    math(EXPR line "${line} + 1")
    string(SUBSTRING "${content}" ${line_start} -1 text)
    string(FIND "${text}" "\n" eol)
    string(SUBSTRING "${text}" 0 ${eol} text)
    string(STRIP "${text}" text)
    set(_found "${_found}  ${rel}:${line}: ${text}\n")
    math(EXPR _count "${_count} + 1")
    math(EXPR offset "${at} + 1")
  endwhile()
  set(_found "${_found}" PARENT_SCOPE)
  set(_count "${_count}" PARENT_SCOPE)
endfunction()

function(_actsee_check_file path)
  file(READ "${path}" content)
  if(NOT content MATCHES "${_citation}")
    return()
  endif()
  # Binary (a NUL byte in the first 8000, as git decides): not text, not checked.
  file(READ "${path}" head LIMIT 8000 HEX)
  if(head MATCHES "^(..)*00")
    return()
  endif()
  _actsee_report_file("${path}" "${content}")
  set(_found "${_found}" PARENT_SCOPE)
  set(_count "${_count}" PARENT_SCOPE)
endfunction()

function(_actsee_walk dir)
  if(EXISTS "${dir}/CMakeCache.txt" OR (BINARY_DIR AND dir STREQUAL BINARY_DIR))
    return()
  endif()
  file(GLOB children LIST_DIRECTORIES true "${dir}/*")
  foreach(child IN LISTS children)
    get_filename_component(name "${child}" NAME)
    if(name STREQUAL ".git" OR name STREQUAL "__pycache__")
      continue()
    endif()
    if(dir STREQUAL SOURCE_DIR AND name MATCHES "^(build|runs|reports|[.]cache)$")
      continue()
    endif()
    if(IS_SYMLINK "${child}")
      continue()
    elseif(NOT EXISTS "${child}")
      # A name holding ';' comes back from file(GLOB) as two list items.
      message(FATAL_ERROR "cannot check '${child}' under ${dir}: a file name holding ';'?")
    elseif(IS_DIRECTORY "${child}")
      _actsee_walk("${child}")
    else()
      _actsee_check_file("${child}")
    endif()
  endforeach()
  set(_found "${_found}" PARENT_SCOPE)
  set(_count "${_count}" PARENT_SCOPE)
endfunction()

_actsee_walk("${SOURCE_DIR}")
if(_count GREATER 0)
  message("${_found}")
  message(FATAL_ERROR
          "${_count} citation(s) of documents outside the repository: point at a file of the "
          "repository instead (docs/design.md, docs/style.md, a docs/ page), or say the "
          "requirement itself.")
endif()
message(STATUS "No citations of documents outside the repository under ${SOURCE_DIR}")
