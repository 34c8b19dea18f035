# The parameter documentation is generated from the schemas (STYLE.md: "the
# parameter tables in READMEs are generated, never typed twice"):
#   docs/parameters.md             = `rotorflow describe --markdown`
#   plugins/*/*/README.md, between "<!-- parameters KIND/NAME: ... -->" and
#   "<!-- end of parameters KIND/NAME -->" = `rotorflow describe --markdown KIND/NAME`
# cmake -DEXE=... -DSOURCE=... [-DUPDATE=ON] -P check_docs.cmake
# Without UPDATE it fails, naming each stale file; with UPDATE it rewrites them
# (bash scripts/update_docs.sh).
cmake_minimum_required(VERSION 3.25)
set(stale "")

function(describe out)
  execute_process(COMMAND ${EXE} describe --markdown ${ARGN} OUTPUT_VARIABLE text RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rotorflow describe --markdown ${ARGN} failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# docs/parameters.md
describe(all)
set(doc ${SOURCE}/docs/parameters.md)
set(old "")
if(EXISTS ${doc})
  file(READ ${doc} old)
endif()
if(NOT old STREQUAL all)
  if(UPDATE)
    file(WRITE ${doc} "${all}")
    message(STATUS "rewrote ${doc}")
  else()
    list(APPEND stale "docs/parameters.md")
  endif()
endif()

# The plugin READMEs: every one has the generated table of its plugin.
file(GLOB readmes ${SOURCE}/plugins/*/*/README.md)
list(SORT readmes)
foreach(readme IN LISTS readmes)
  file(READ ${readme} text)
  file(RELATIVE_PATH rel ${SOURCE} ${readme})
  string(REGEX MATCH "<!-- parameters ([a-z0-9_]+/[a-z0-9_]+): generated[^\n]*-->\n" begin "${text}")
  if(NOT begin)
    list(APPEND stale "${rel} (no '<!-- parameters KIND/NAME: generated ... -->' marker)")
    continue()
  endif()
  set(what ${CMAKE_MATCH_1})
  set(end_marker "<!-- end of parameters ${what} -->")
  string(FIND "${text}" "${begin}" b)
  string(LENGTH "${begin}" blen)
  math(EXPR body_start "${b} + ${blen}")
  string(FIND "${text}" "${end_marker}" e)
  if(e LESS body_start)
    list(APPEND stale "${rel} (no '${end_marker}' after the table)")
    continue()
  endif()
  math(EXPR body_len "${e} - ${body_start}")
  string(SUBSTRING "${text}" ${body_start} ${body_len} body)
  describe(table ${what})
  if(NOT body STREQUAL table)
    if(UPDATE)
      string(SUBSTRING "${text}" 0 ${body_start} head)
      string(SUBSTRING "${text}" ${e} -1 tail)
      file(WRITE ${readme} "${head}${table}${tail}")
      message(STATUS "rewrote the parameter table of ${rel}")
    else()
      list(APPEND stale "${rel} (table of ${what})")
    endif()
  endif()
endforeach()

if(stale)
  list(JOIN stale "\n  " lines)
  message(FATAL_ERROR "parameter documentation out of date with the schemas:\n  ${lines}\n"
                      "run: bash scripts/update_docs.sh (rotorflow describe --markdown)")
endif()
message(STATUS "parameter documentation matches the schemas")
