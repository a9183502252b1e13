# The scale-out path end to end: `sandpile export --lammps-input` on a tiny discharge scene, Debian's
# LAMMPS running the deck on two MPI ranks, and sandpile reading LAMMPS's dumps back. Skipped
# (SKIP_REGULAR_EXPRESSION "LAMMPS not installed") where lmp or mpirun is missing.
include(${CMAKE_CURRENT_LIST_DIR}/peer_deck_check.cmake)
run_exported_deck(LAMMPS lammps --lammps-input lmp in.sandpile)
file(GLOB dumps ${OUT}/particles.*.lammps)
file(GLOB contacts ${OUT}/contacts.*.lammps)
list(LENGTH dumps frames)
# 0.8 s written every 0.1 s: frames at 0, 0.1, ..., 0.8.
if(NOT frames EQUAL 9)
  message(FATAL_ERROR "expected 9 particle dumps from LAMMPS, got ${frames}")
endif()
# sandpile reads LAMMPS's particle and contact dumps: the heap history over every frame.
execute_process(COMMAND ${SANDPILE} history ${dumps} --contacts ${contacts}
                        --contact-columns id1,id2,fnx,fny,fnz,ftx,fty,ftz --scene ${SCENE} --density 2500
                        --rolling-friction 5e-5
                RESULT_VARIABLE result OUTPUT_VARIABLE history ERROR_VARIABLE errors)
message("${history}${errors}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "sandpile history failed on LAMMPS's dumps (${result})")
endif()
check_heap_history("${history}")
list(GET LAST_FIELDS 2 last_count)
message("LAMMPS: ${CLOSED} spheres above the plate with the gates closed, ${last_count} at 0.8 s")

# And back: LAMMPS's last frame as the initial state of a sandpile run ([particles] from), the
# gates already open. Every sphere LAMMPS kept must start the run.
list(SORT dumps COMPARE NATURAL)
list(GET dumps -1 last_dump)
file(READ ${SCENE} scene_text)
string(REGEX REPLACE "count = [0-9]+" "from = \"${last_dump}\"" scene_text "${scene_text}")
string(REGEX REPLACE "gates_open_at = [0-9.]+" "gates_open_at = 0.0" scene_text "${scene_text}")
string(REGEX REPLACE "end_time = [0-9.]+" "end_time = 0.05" scene_text "${scene_text}")
file(WRITE ${OUT}/from_lammps.toml "${scene_text}")
file(STRINGS ${last_dump} atom_lines REGEX "^[0-9]+ 1 ")
list(LENGTH atom_lines kept)
file(MAKE_DIRECTORY ${OUT}/from_lammps)
execute_process(COMMAND ${SANDPILE} run ${OUT}/from_lammps.toml --out ${OUT}/from_lammps --threads 1 --progress 0
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if(NOT result EQUAL 0 OR NOT output MATCHES "particles: ${kept},")
  message(FATAL_ERROR "sandpile did not start from LAMMPS's ${kept} spheres (${result})")
endif()
message("sandpile ran on from LAMMPS's final ${kept} spheres")
