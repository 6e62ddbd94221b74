# Writes the chainlab-cli(1) man page with help2man from the program's own help, so that it
# never goes stale: the global --help gives NAME/SYNOPSIS/DESCRIPTION, and every command's
# `--help` becomes a subsection of COMMANDS.
# Usage: cmake -DCLI=<chainlab-cli> -DHELP2MAN=<help2man> -DOUTPUT=<chainlab-cli.1>
#              -DEXTRA=<static sections (.h2m)> -P manpage.cmake
foreach(var CLI HELP2MAN OUTPUT EXTRA)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "manpage.cmake: ${var} not set")
  endif()
endforeach()

execute_process(COMMAND ${CLI} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${CLI} --help failed (${rc})")
endif()

# Roff-escapes one line of help text.
function(roff_escape line out)
  string(REPLACE "\\" "\\e" line "${line}")
  string(REGEX REPLACE "^([.'])" "\\\\&\\1" line "${line}")
  string(REPLACE "<semicolon>" ";" line "${line}")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

# The command table: the lines after "commands:" that read "  name   summary".
string(REGEX REPLACE ".*\ncommands:\n" "" table "${help}")
string(REGEX REPLACE "\n\n.*" "" table "${table}")
string(REPLACE ";" "<semicolon>" table "${table}")
string(REPLACE "\n" ";" table "${table}")

set(section "[COMMANDS]\n")
foreach(row IN LISTS table)
  if(NOT row MATCHES "^  ([a-z][a-z0-9-]*)  +(.*)$")
    continue()
  endif()
  set(name "${CMAKE_MATCH_1}")
  set(summary "${CMAKE_MATCH_2}")
  execute_process(COMMAND ${CLI} ${name} --help OUTPUT_VARIABLE usage RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${CLI} ${name} --help failed (${rc})")
  endif()
  roff_escape("${summary}" summary)
  string(APPEND section ".SS ${name}\n${summary}\n.PP\n.nf\n")
  string(REPLACE ";" "<semicolon>" usage "${usage}")
  string(REPLACE "\n" ";" lines "${usage}")
  set(first TRUE)
  foreach(line IN LISTS lines)
    # The first line of a command's help repeats its summary.
    if(first)
      set(first FALSE)
      continue()
    endif()
    roff_escape("${line}" line)
    string(APPEND section "${line}\n")
  endforeach()
  string(APPEND section ".fi\n")
endforeach()

file(READ ${EXTRA} extra)
get_filename_component(dir ${OUTPUT} DIRECTORY)
set(include ${dir}/chainlab-cli.h2m)
file(WRITE ${include} "${section}\n${extra}")

execute_process(
  COMMAND ${HELP2MAN} --no-info --section=1 --source=ChainLab
          "--name=periodically driven chain of coupled Duffing oscillators, headless"
          --include=${include} --output=${OUTPUT} ${CLI}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc})")
endif()
# The help text has UTF-8 (—, Ω, τ): tell man-db's preconv, whatever the reader's locale.
file(READ ${OUTPUT} page)
file(WRITE ${OUTPUT} ".\\\" -*- coding: UTF-8 -*-\n${page}")
