# Build-time helper for packaging/CMakeLists.txt (cmake -P):
#   -DWHAT=completions -DSHELL_NAME=bash|zsh -DPROGRAM=... -DOUTPUT=...
#   -DWHAT=man -DPROGRAM=... -DHELP2MAN=... [-DGZIP=...] -DOUTPUT=....1 -DWORK_DIR=...
cmake_minimum_required(VERSION 3.22)

function(run_to_file file)
  execute_process(COMMAND ${ARGN} OUTPUT_FILE ${file} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(REMOVE ${file})
    message(FATAL_ERROR "${ARGN} failed (${rc})")
  endif()
endfunction()

if(WHAT STREQUAL "completions")
  run_to_file(${OUTPUT}.tmp ${PROGRAM} completions ${SHELL_NAME})
  file(RENAME ${OUTPUT}.tmp ${OUTPUT})
elseif(WHAT STREQUAL "man")
  # help2man reads `fcdeform --help` and `--version`; an include file adds a section per
  # subcommand with its own --help, found from the top-level help's "Subcommands:" list.
  execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} --help failed (${rc})")
  endif()
  string(REGEX MATCH "Subcommands:\n([^\n]+\n)+" block "${help}")
  string(REGEX MATCHALL "\n  ([a-z]+)" names "${block}")
  set(include "[DESCRIPTION]\nfcdeform reads a JSON description of keyframed factor curves and a mesh, and writes the deformed mesh at every frame. The description's JSON Schema is installed as /usr/share/fcdeform/animation.schema.json (fcdeform schema prints it).\n")
  string(APPEND include "\n[SUBCOMMANDS]\n")
  foreach(entry IN LISTS names)
    string(STRIP "${entry}" name)
    execute_process(COMMAND ${PROGRAM} ${name} --help OUTPUT_VARIABLE sub_help RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${PROGRAM} ${name} --help failed (${rc})")
    endif()
    # Drop the exit-code footer each subcommand repeats; the top-level help has it once.
    string(REGEX REPLACE "\nExit codes:\n.*" "" sub_help "${sub_help}")
    string(REPLACE "\\" "\\\\" sub_help "${sub_help}")
    string(APPEND include ".SS \"fcdeform ${name}\"\n.nf\n${sub_help}\n.fi\n")
  endforeach()
  file(WRITE ${WORK_DIR}/fcdeform.h2m "${include}")
  execute_process(
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1 --source=fcdeform
            "--name=batch mesh deformation by keyframed factor curves"
            --include=${WORK_DIR}/fcdeform.h2m --output=${OUTPUT} ${PROGRAM}
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man failed (${rc})")
  endif()
  if(GZIP)
    execute_process(COMMAND ${GZIP} -9nf ${OUTPUT} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "gzip failed (${rc})")
    endif()
  endif()
else()
  message(FATAL_ERROR "generate.cmake: WHAT=${WHAT}?")
endif()
