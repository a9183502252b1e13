# A run written with [output] contacts = false holds no contact forces: history, arches, network
# and network-stats must refuse it (non-zero exit, a message naming the file and the setting), not
# print zeros.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(READ ${SCENE} text)
string(REPLACE "end_time = 0.8" "end_time = 0.01" text "${text}")
string(REPLACE "contacts = true" "contacts = false" text "${text}")
file(WRITE ${OUT}/no_contacts.toml "${text}")
execute_process(COMMAND ${SANDPILE} run ${OUT}/no_contacts.toml --out ${OUT}/run --progress 0
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the run failed: ${output}${errors}")
endif()
foreach(command history arches network network-stats base-pressure)
  execute_process(COMMAND ${SANDPILE} ${command} ${OUT}/run/run.h5
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors TIMEOUT 60)
  if(result EQUAL 0)
    message(FATAL_ERROR "${command} accepted a run without contacts: ${output}")
  endif()
  if(NOT errors MATCHES "run\\.h5: written with \\[output\\] contacts = false")
    message(FATAL_ERROR "${command}: unclear error: ${errors}")
  endif()
  message("${command}: ${errors}")
endforeach()
