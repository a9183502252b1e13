# `sandpile export` on LIGGGHTS's own output (tests/data/liggghts), then the exported files read
# back by `sandpile history` as LIGGGHTS files: the same 69 spheres and the same F_t and M as the
# originals give.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SANDPILE} export ${DATA}/dump40000.liggghts --contacts ${DATA}/contacts40000.local
                        --liggghts-contacts pos,id,force_normal,force_tangential --density 2500 --out ${OUT}
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "sandpile export failed (${result})")
endif()
foreach(file particles.40000.liggghts pairs.40000.local walls.40000.local data.40000.lammps)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "export wrote no ${file}")
  endif()
endforeach()
set(common --liggghts-contacts pos,id,force_normal,force_tangential --plate -0.03 0.03 -0.001 --density 2500
           --rolling-friction 5e-5)
execute_process(COMMAND ${SANDPILE} history ${DATA}/dump40000.liggghts --contacts ${DATA}/contacts40000.local ${common}
                OUTPUT_VARIABLE original RESULT_VARIABLE result_original)
execute_process(COMMAND ${SANDPILE} history ${OUT}/particles.40000.liggghts --contacts ${OUT}/pairs.40000.local ${common}
                OUTPUT_VARIABLE exported RESULT_VARIABLE result_exported)
if(NOT result_original EQUAL 0 OR NOT result_exported EQUAL 0)
  message(FATAL_ERROR "sandpile history failed (${result_original}, ${result_exported})")
endif()
if(NOT original STREQUAL exported)
  message(FATAL_ERROR "history of the exported files differs:\n${original}\nvs\n${exported}")
endif()
message("exported and original LIGGGHTS files give the same history:\n${exported}")
