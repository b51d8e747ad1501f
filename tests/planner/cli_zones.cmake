# Runs `phplan zones ... --output OUT` (the checks of cli_exit_code.cmake) and then checks the
# output file: present and matching EXPECT_FILE_PATTERN, or absent (bad input writes nothing,
# not even a temporary file):
# cmake -DCOMMAND="a;b;c" -DOUT=file -DEXPECT_CODE=N [-DEXPECT_OUTPUT=regex] [-DEXPECT_FILE_PATTERN=regex] -P cli_zones.cmake
file(REMOVE ${OUT})
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
list(APPEND COMMAND --output ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/cli_exit_code.cmake)
file(GLOB leftovers ${dir}/.*.tmp.*)
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
if(DEFINED EXPECT_FILE_PATTERN)
  if(NOT EXISTS ${OUT})
    message(FATAL_ERROR "${OUT} was not written")
  endif()
  file(READ ${OUT} text)
  if(NOT text MATCHES "${EXPECT_FILE_PATTERN}")
    message(FATAL_ERROR "${OUT} does not match '${EXPECT_FILE_PATTERN}':\n${text}")
  endif()
elseif(EXISTS ${OUT})
  message(FATAL_ERROR "${OUT} was written, expected no output file")
endif()
