# viz/paraview/load_run.py on the CI scene's VTK files: pvpython builds the pipeline and writes a
# screenshot. Skipped (SKIP_REGULAR_EXPRESSION "pvpython not installed") without ParaView.
if(NOT PVPYTHON)
  message("pvpython not installed (apt-get install paraview): skipped")
  return()
endif()
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SANDPILE} vtk ${RUN}/run.h5 --out ${OUT} RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "sandpile vtk failed (${result})")
endif()
execute_process(COMMAND ${PVPYTHON} --force-offscreen-rendering ${SCRIPT} ${OUT} --state ${OUT}/heap.pvsm
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if(NOT result EQUAL 0 OR NOT EXISTS ${OUT}/scene.png OR NOT EXISTS ${OUT}/heap.pvsm)
  message(FATAL_ERROR "pvpython load_run.py failed (${result})")
endif()
