# Restart tests (labels regression, mpi for several ranks): the small ballast bed (two load
# cycles) interrupted in every way issue 6 lists — a checkpoint mid-cycle continued on 1→1, 2→2,
# 2→3 and 4→1 ranks, SIGKILL at random moments and during checkpoint writes, SIGTERM, SIGUSR1
# through mpiexec, --walltime, corrupted and truncated checkpoints, a checkpoint that cannot be
# written — each continued with `polydem restart` and compared bit for bit with the uninterrupted
# run (restart_cases.py; tests/mpi/same_results.py).
find_program(POLYDEM_RESTART_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(deck ${PROJECT_SOURCE_DIR}/tests/regression/small_bed.toml)
set(packing ${PROJECT_BINARY_DIR}/tests/regression/small_bed/pack/packing.h5)
set(work ${CMAKE_CURRENT_BINARY_DIR})
# Checkpoints every 0.04 s of simulated time (the run lasts 0.25 s: the last three kept are at
# t = 0.20, 0.24 and the end).
# ParaView snapshots every 0.05 s: they must continue across a restart too.
set(run_args run ${deck} --packing ${packing} --set checkpoint.every_time=0.04 --set output.snapshot_every=0.05)

add_test(NAME restart.reference COMMAND $<TARGET_FILE:polydem> ${run_args} -o ${work}/reference)
set_tests_properties(restart.reference PROPERTIES FIXTURES_SETUP restart_reference FIXTURES_REQUIRED small_bed_packing
                                                  LABELS regression)

# polydem_restart_case(NAME NP LABEL case params...)
function(polydem_restart_case name np label)
  add_test(NAME restart.${name}
           COMMAND ${POLYDEM_RESTART_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/restart_cases.py ${ARGN}
                   --polydem $<TARGET_FILE:polydem> --mpiexec ${MPIEXEC_EXECUTABLE} --work ${work}/${name}
                   --reference ${work}/reference -- ${run_args})
  set_tests_properties(restart.${name} PROPERTIES FIXTURES_REQUIRED "restart_reference;small_bed_packing"
                                                  PROCESSORS ${np} LABELS ${label} TIMEOUT 900)
endfunction()

# Mid-cycle: t = 0.2 s is the peak load of cycle 2.
polydem_restart_case(midcycle_np1_to_np1 1 regression midway 1 1 0.2)
polydem_restart_case(midcycle_np2_to_np2 2 mpi midway 2 2 0.2)
polydem_restart_case(midcycle_np2_to_np3 3 mpi midway 2 3 0.2)
polydem_restart_case(midcycle_np4_to_np1 4 mpi midway 4 1 0.2)
polydem_restart_case(sigkill_loop 1 regression kill 6 20261214)
polydem_restart_case(sigterm 1 regression signal SIGTERM 1)
polydem_restart_case(sigusr1_np2 2 mpi signal SIGUSR1 2)
polydem_restart_case(walltime 1 regression walltime 6)
polydem_restart_case(corrupted_checkpoints 1 regression corrupt)
polydem_restart_case(unwritable_checkpoint 1 regression unwritable)
polydem_restart_case(new_run_clears_old_checkpoints 1 regression rerun)
polydem_restart_case(checkpoints_by_the_clock 1 regression clock)

# A plain deck (no [ballast]: kind "run", probes in the series): 500 stones settling, checkpoints
# every 0.03 s, stopped at t = 0.06 s on 2 ranks and continued on 1.
set(settle_args run ${PROJECT_SOURCE_DIR}/tests/mpi/settle_500.toml --set checkpoint.every_time=0.03)
add_test(NAME restart.settle_reference COMMAND $<TARGET_FILE:polydem> ${settle_args} -o ${work}/settle_reference)
set_tests_properties(restart.settle_reference PROPERTIES FIXTURES_SETUP restart_settle_reference LABELS regression)
add_test(NAME restart.settle_np2_to_np1
         COMMAND ${POLYDEM_RESTART_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/restart_cases.py midway 2 1 0.06
                 --polydem $<TARGET_FILE:polydem> --mpiexec ${MPIEXEC_EXECUTABLE} --work ${work}/settle_np2_to_np1
                 --reference ${work}/settle_reference -- ${settle_args})
set_tests_properties(restart.settle_np2_to_np1 PROPERTIES FIXTURES_REQUIRED restart_settle_reference PROCESSORS 2
                                                          LABELS mpi TIMEOUT 900)

# The reference's snapshots: a well-formed XDMF index whose every dataset exists as declared.
add_test(NAME restart.reference_xdmf
         COMMAND ${POLYDEM_RESTART_PYTHON} ${PROJECT_SOURCE_DIR}/tools/post/check_xdmf.py ${work}/reference/snapshots.xmf)
set_tests_properties(restart.reference_xdmf PROPERTIES FIXTURES_REQUIRED restart_reference LABELS regression)
