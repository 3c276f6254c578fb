# Writes a program's man page from its own --help with help2man (cmake -P; cmake/install.cmake
# passes the variables), gzip-compressed as Debian installs man pages. A program whose help
# lists subcommands gets each subcommand's --help too, in a COMMANDS section, because the
# options that matter live there.
#   HELP2MAN, PROGRAM  the tools; NAME, DESCRIPTION, VERSION  the page's heading
#   INCLUDE  extra sections written by hand (help2man's --include format); OUTPUT  the .1.gz

execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE help RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed (${status})")
endif()

# CLI11 lists subcommands after a "Subcommands:" line, one per line, indented, name first, up
# to the next blank line.
set(commands "")
string(REPLACE ";" "," text "${help}")
string(REPLACE "\n" ";" lines "${text}")
set(listing FALSE)
foreach(line IN LISTS lines)
  if(line MATCHES "^(Subcommands|SUBCOMMANDS):$")
    set(listing TRUE)
  elseif(listing AND line MATCHES "^  ([a-z][a-z0-9-]*)( |$)")
    list(APPEND commands ${CMAKE_MATCH_1})
  elseif(listing)
    break()
  endif()
endforeach()

get_filename_component(work ${OUTPUT} DIRECTORY)
set(include ${work}/${NAME}.h2m)
file(READ ${INCLUDE} text)
if(commands)
  # Each subcommand's help as it prints, unfilled; roff's escape character and a leading dot
  # or quote (a roff request) are made literal.
  string(APPEND text "\n[COMMANDS]\n")
  foreach(command IN LISTS commands)
    execute_process(COMMAND ${PROGRAM} ${command} --help OUTPUT_VARIABLE part
                    RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "${PROGRAM} ${command} --help failed (${status})")
    endif()
    string(REPLACE "\\" "\\e" part "${part}")
    string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" part "${part}")
    string(APPEND text ".SS ${command}\n.nf\n${part}.fi\n")
  endforeach()
endif()
file(WRITE ${include} "${text}")

string(REGEX REPLACE "\\.gz$" "" page ${OUTPUT})
execute_process(
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1 --version-string=${VERSION}
          --name=${DESCRIPTION} --include=${include} --output=${page} ${PROGRAM}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed for ${PROGRAM} (${status})")
endif()
# -n leaves the time out of the gzip header, so the same help gives the same file.
execute_process(COMMAND gzip -9nf ${page} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gzip failed for ${page} (${status})")
endif()
