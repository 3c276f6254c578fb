# The core's layers, as each subsystem's README states them: every core/src/<subsystem>/README.md
# has a line "May include: a, b, c" naming the subsystems (and Box2D) its sources and its public
# headers in core/include/redlab/<subsystem>/ may include. This script reads those lines and
# fails on any include that crosses them, on Qt anywhere in the core or the CLI, and on Box2D
# outside the subsystems that name it. Run with -DROOT=<source tree>.
cmake_minimum_required(VERSION 3.20)

set(subsystems kinematics methods motion environment scenario text lesson session)
set(violations "")

function(check_file file subsystem allowed)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include")
  file(RELATIVE_PATH shown "${ROOT}" "${file}")
  foreach(line IN LISTS lines)
    set(target "")
    if(line MATCHES "#[ \t]*include[ \t]*[<\"]redlab/([a-z_]+)/")
      set(target ${CMAKE_MATCH_1})
    elseif(line MATCHES "#[ \t]*include[ \t]*\"([a-z_]+)/")
      # A private header of the core's sources, e.g. "kinematics/kinematics_detail.h".
      if(CMAKE_MATCH_1 IN_LIST subsystems)
        set(target ${CMAKE_MATCH_1})
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<box2d/")
      set(target Box2D)
    elseif(line MATCHES "#[ \t]*include[ \t]*<(Q[A-Za-z]*|qcustomplot)")
      set(target Qt)
    endif()
    if(target AND NOT target IN_LIST allowed)
      set(violations "${violations}\n  ${shown}: ${line} (${subsystem} may include: ${allowed})"
          PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

foreach(subsystem IN LISTS subsystems)
  set(readme "${ROOT}/core/src/${subsystem}/README.md")
  if(NOT EXISTS "${readme}")
    message(FATAL_ERROR "${readme} is missing: every core subsystem says what it may include")
  endif()
  file(STRINGS "${readme}" rule REGEX "^May include: ")
  if(NOT rule)
    message(FATAL_ERROR "${readme} has no line 'May include: ...'")
  endif()
  string(REGEX REPLACE "^May include: " "" rule "${rule}")
  string(REGEX REPLACE "[ \t]*,[ \t]*" ";" allowed "${rule}")
  file(GLOB_RECURSE files "${ROOT}/core/src/${subsystem}/*.h" "${ROOT}/core/src/${subsystem}/*.cpp"
       "${ROOT}/core/include/redlab/${subsystem}/*.h")
  foreach(file IN LISTS files)
    check_file("${file}" ${subsystem} "${allowed}")
  endforeach()
endforeach()

# The CLI is a program of the core alone.
file(GLOB_RECURSE cli_files "${ROOT}/app/cli/*.h" "${ROOT}/app/cli/*.cpp")
foreach(file IN LISTS cli_files)
  check_file("${file}" cli "cli;${subsystems}")
endforeach()

if(violations)
  message(FATAL_ERROR "includes that cross the layers:${violations}")
endif()
message(STATUS "every include of core/ and app/cli/ keeps to its layer")
