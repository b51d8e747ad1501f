# Installs the build tree into a temporary prefix and uses it as a user would: builds and runs
# the downstream project beside this file, runs a Python session on the installed module, and
# checks the installed header set (public headers present, internals absent).
# cmake -DBUILD_DIR=... -DWORK=... -DCXX=... [-DPYTHON=... -DPYTHON_DIR=lib/python3.x/...] -P check_install.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${ARGN}: exit ${code}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(header plan.h verify.h report.h scenario.h sweep.h ph_quintic.h hermite.h certificates.h version.h
               spatial_ph_quintic.h spatial_certificates.h)
  if(NOT EXISTS ${prefix}/include/phplan/${header})
    message(FATAL_ERROR "public header ${header} not installed")
  endif()
endforeach()
foreach(header real_roots.h nonnegativity.h curve_piece.h zone_index.h path_search.h uav_problem.h
               curvature_limit.h chain_combine.h)
  if(EXISTS ${prefix}/include/phplan/${header})
    message(FATAL_ERROR "internal header ${header} installed")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/plan_sample)
run(${prefix}/bin/phplan --version)
if(PYTHON_DIR)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR} ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/plan_installed.py
      ${prefix})
endif()
