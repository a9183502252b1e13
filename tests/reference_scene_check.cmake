# Runs the CI-size reference scene through the CLI and checks its summary: a heap formed on the
# plate and the run stopped because it came to rest.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${SANDPILE} run ${SCENE} --out ${OUT} --threads 2 --progress 0
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "sandpile run failed (${result})")
endif()
file(READ ${OUT}/summary.json summary)
string(JSON at_rest GET "${summary}" at_rest)
string(JSON on_plate GET "${summary}" particles_on_plate)
string(JSON initial GET "${summary}" initial_particles)
if(NOT at_rest)
  message(FATAL_ERROR "the heap did not come to rest before the end time")
endif()
# A heap on a 16 d plate, 2 d thick, at 20-35 degrees holds roughly 40-150 spheres; a plate
# that kept everything (outlets never opened) or nothing (spheres fell through) fails.
if(on_plate LESS 30 OR on_plate GREATER 250)
  message(FATAL_ERROR "implausible heap: ${on_plate} of ${initial} spheres on the plate")
endif()
if(NOT EXISTS ${OUT}/run.h5)
  message(FATAL_ERROR "no run.h5")
endif()
message("heap of ${on_plate} spheres at rest")
