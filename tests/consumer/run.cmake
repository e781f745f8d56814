# ctest's InstalledPackage test: install the build tree into a fresh prefix, then configure,
# build and run the consumer project against that prefix alone.
file(REMOVE_RECURSE ${A3_WORK_DIR})
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
endfunction()
run("cmake --install" ${CMAKE_COMMAND} --install ${A3_BUILD_DIR} --prefix ${A3_WORK_DIR}/prefix)
set(flags "")
if(A3_SANITIZE)
  set(flags "-fsanitize=address,undefined")
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${A3_CONSUMER_SOURCE} -B ${A3_WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${A3_WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${A3_CXX}
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${flags}")
run("building the consumer" ${CMAKE_COMMAND} --build ${A3_WORK_DIR}/build)
# Only the installed headers: a3/ under the prefix, at most 20 of them.
file(GLOB installed RELATIVE ${A3_WORK_DIR}/prefix/include ${A3_WORK_DIR}/prefix/include/a3/*)
list(LENGTH installed count)
message("installed headers (${count}): ${installed}")
if(count GREATER 20)
  message(FATAL_ERROR "${count} headers installed; the public API is at most 20")
endif()
run("running the consumer" ${A3_WORK_DIR}/build/step_cloth ${A3_SCENE})
