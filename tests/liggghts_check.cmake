# The LIGGGHTS deck end to end: `sandpile export --liggghts-input` on the tiny discharge scene,
# Debian's LIGGGHTS running it on two MPI ranks (its STL plates, the gates removed on cue, the
# sink deleting what falls), and sandpile reading LIGGGHTS's particle and contact dumps back.
# Skipped (SKIP_REGULAR_EXPRESSION "LIGGGHTS not installed") where liggghts or mpirun is missing.
include(${CMAKE_CURRENT_LIST_DIR}/peer_deck_check.cmake)
run_exported_deck(LIGGGHTS liggghts --liggghts-input liggghts in.liggghts)
file(GLOB dumps ${OUT}/particles.*.liggghts)
file(GLOB contacts ${OUT}/pairs.*.local)
list(LENGTH dumps frames)
list(LENGTH contacts contact_frames)
# 0.8 s written every 0.1 s: frames at 0, 0.1, ..., 0.8.
if(NOT frames EQUAL 9 OR NOT contact_frames EQUAL 9)
  message(FATAL_ERROR "expected 9 particle and 9 contact dumps from LIGGGHTS, got ${frames} and ${contact_frames}")
endif()
execute_process(COMMAND ${SANDPILE} history ${dumps} --contacts ${contacts}
                        --liggghts-contacts pos,id,force_normal,force_tangential --scene ${SCENE} --density 2500
                        --rolling-friction 5e-5
                RESULT_VARIABLE result OUTPUT_VARIABLE history ERROR_VARIABLE errors)
message("${history}${errors}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "sandpile history failed on LIGGGHTS's dumps (${result})")
endif()
# The heap history (peer_deck_check.cmake), and the heap at the end carries contact forces.
check_heap_history("${history}")
list(GET LAST_FIELDS 2 last_count)
list(GET LAST_FIELDS 3 last_tangential)
if(NOT last_tangential GREATER 0)
  message(FATAL_ERROR "the heap at 0.8 s carries no tangential force in LIGGGHTS's contact dump (${last_tangential})")
endif()
# The sink (the tiny scene's sink_below = 2 d, 0.02 m): LIGGGHTS deleted every sphere that fell
# through it, as sandpile does, so none is left below it at the end, and some are gone.
list(SORT dumps COMPARE NATURAL)
list(GET dumps -1 last_dump)
file(STRINGS ${last_dump} atom_lines REGEX "^[0-9]+ 1 ")
list(LENGTH atom_lines kept)
foreach(line ${atom_lines})
  string(REPLACE " " ";" columns "${line}")
  list(GET columns 4 z)  # id type x y z ...
  if(z LESS 0.02)
    message(FATAL_ERROR "a sphere at z = ${z} m, below the sink at 0.02 m, is still in LIGGGHTS's last frame: ${line}")
  endif()
endforeach()
if(NOT kept LESS 60)
  message(FATAL_ERROR "LIGGGHTS still holds all ${kept} spheres at 0.8 s: the sink deleted none")
endif()
message("LIGGGHTS: ${CLOSED} spheres above the plate with the gates closed, ${last_count} at 0.8 s, ${kept} of 60 kept")
