# Shared by lammps_check.cmake and liggghts_check.cmake.

# Exports SCENE's deck for a peer code into OUT (`sandpile export SCENE FLAG`) and runs the code
# on it on two MPI ranks; where the program or mpirun is missing it says "<PEER> not installed"
# and returns from the calling script (a macro, so that return() leaves the check: its skip).
macro(run_exported_deck peer package flag program deck)
  find_program(PEER_PROGRAM ${program})
  find_program(MPIRUN mpirun)
  if(NOT PEER_PROGRAM OR NOT MPIRUN)
    message("${peer} not installed (apt-get install --no-install-recommends ${package}): skipped")
    return()
  endif()
  file(REMOVE_RECURSE ${OUT})
  file(MAKE_DIRECTORY ${OUT})
  execute_process(COMMAND ${SANDPILE} export ${SCENE} ${flag} --out ${OUT}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  message("${output}${errors}")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "sandpile export failed (${result})")
  endif()
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  set(ENV{OMP_NUM_THREADS} 1)
  execute_process(COMMAND ${MPIRUN} -np 2 --oversubscribe ${PEER_PROGRAM} -in ${deck} -log ${program}.log
                  WORKING_DIRECTORY ${OUT} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(NOT result EQUAL 0)
    message("${output}${errors}")
    message(FATAL_ERROR "${peer} failed on the exported deck (${result})")
  endif()
endmacro()

# A peer code's run of the tiny discharge scene, read back by `sandpile history` (rows: time,step,spheres on the plate,tangential force,...,
# one per frame at 0, 0.1, ..., 0.8 s). While the gates are closed (frames at 0 to 0.3 s) the fill
# rests on plate and gates; once they open (0.3 s) spheres leave through the outlets: the count
# falls, but a heap stays. Fails the test otherwise; sets CLOSED (the most spheres on the plate
# before the gates opened) and LAST_FIELDS (the last row's fields) in the caller's scope.
function(check_heap_history history)
  string(STRIP "${history}" history)
  string(REPLACE "\n" ";" rows "${history}")
  set(closed 0)
  foreach(k 1 2 3 4)
    list(GET rows ${k} row)
    string(REPLACE "," ";" fields "${row}")
    list(GET fields 2 count)
    if(count GREATER closed)
      set(closed ${count})
    endif()
  endforeach()
  list(GET rows -1 last_row)
  string(REPLACE "," ";" last_fields "${last_row}")
  list(GET last_fields 2 last_count)
  if(closed LESS 10)
    message(FATAL_ERROR "with the gates closed only ${closed} spheres were above the plate")
  endif()
  if(last_count EQUAL 0 OR NOT last_count LESS closed)
    message(FATAL_ERROR "at 0.8 s ${last_count} spheres on the plate (${closed} before the gates opened): "
                        "the gates did not open, or the plate let everything through")
  endif()
  set(CLOSED ${closed} PARENT_SCOPE)
  set(LAST_FIELDS ${last_fields} PARENT_SCOPE)
endfunction()
