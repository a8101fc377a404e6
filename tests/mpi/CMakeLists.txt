# MPI tests: one executable per test file, run at np = 1, 2, 3, 4 (label mpi); see tools/cmake/PolydemModule.cmake polydem_mpi_test().
polydem_mpi_test(test_comm polydem::parallel)
polydem_mpi_test(test_final_writer_mpi polydem::io polydem::parallel HDF5::HDF5 MPI::MPI_C)
polydem_mpi_test(test_world_mpi polydem::sim)
polydem_mpi_test(test_packing_writer_mpi polydem::io polydem::parallel HDF5::HDF5 MPI::MPI_C)
polydem_mpi_test(test_checkpoint_mpi polydem::io polydem::parallel)

# `polydem run` on 1-4 ranks (label mpi): the outputs of every rank count and partitioner are the
# 1-rank run's bit for bit (same_results.py compares final.h5, series.h5 and cycles.csv).
find_program(POLYDEM_MPI_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(mpi_work ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(same "'${POLYDEM_MPI_PYTHON}' '${CMAKE_CURRENT_SOURCE_DIR}/same_results.py'")
set(settle ${CMAKE_CURRENT_SOURCE_DIR}/settle_500.toml)
set(bed ${PROJECT_SOURCE_DIR}/tests/regression/small_bed.toml)
set(bed_packing ${PROJECT_BINARY_DIR}/tests/regression/small_bed/pack/packing.h5)
set(launch "'${MPIEXEC_EXECUTABLE}' ${MPIEXEC_NUMPROC_FLAG}")

add_test(NAME mpi.settle_np1 COMMAND $<TARGET_FILE:polydem> run ${settle} -o ${mpi_work}/settle_np1)
set_tests_properties(mpi.settle_np1 PROPERTIES FIXTURES_SETUP mpi_settle_reference)
add_test(NAME mpi.bed_np1 COMMAND $<TARGET_FILE:polydem> run ${bed} --packing ${bed_packing} -o ${mpi_work}/bed_np1)
set_tests_properties(mpi.bed_np1 PROPERTIES FIXTURES_SETUP mpi_bed_reference FIXTURES_REQUIRED small_bed_packing)
set(mpi_cli_tests mpi.settle_np1 mpi.bed_np1)

# polydem_mpi_run(NAME NP REFERENCE DIR args...): runs polydem on NP ranks into DIR and compares
# it with the reference run's directory (same_results.py --except-deck when the deck differs).
function(polydem_mpi_run name np reference fixture)
  set(dir ${mpi_work}/${name})
  set(args "")
  foreach(a ${ARGN})
    string(APPEND args " \"${a}\"")
  endforeach()
  add_test(NAME mpi.${name}
           COMMAND bash -c "set -e; rm -rf '${dir}'
                            ${launch} ${np} --oversubscribe '$<TARGET_FILE:polydem>' ${args} -o '${dir}' > /dev/null
                            ${same} --except-deck '${mpi_work}/${reference}' '${dir}'")
  set_tests_properties(mpi.${name} PROPERTIES FIXTURES_REQUIRED ${fixture} PROCESSORS ${np})
  set(mpi_cli_tests ${mpi_cli_tests} mpi.${name} PARENT_SCOPE)
endfunction()

foreach(np 2 3 4)
  polydem_mpi_run(settle_metis_np${np} ${np} settle_np1 mpi_settle_reference run ${settle})
  polydem_mpi_run(bed_two_cycles_np${np} ${np} bed_np1 mpi_bed_reference run ${bed} --packing ${bed_packing})
endforeach()
# The other partitioner, repartitioning every 100 steps whenever the cost is not perfectly even
# (the log must say it repartitioned).
foreach(np 2 3)
  polydem_mpi_run(settle_bisection_repartition_np${np} ${np} settle_np1 mpi_settle_reference run ${settle}
                  --set parallel.partitioner='bisection' --set parallel.rebalance_every=100
                  --set parallel.rebalance_threshold=1.0)
  add_test(NAME mpi.settle_bisection_repartitioned_np${np}
           COMMAND bash -c "grep -E 'domain: ([2-9]|[1-9][0-9]+) partitions made' '${mpi_work}/settle_bisection_repartition_np${np}/log.txt'")
  set_tests_properties(mpi.settle_bisection_repartitioned_np${np}
                       PROPERTIES DEPENDS mpi.settle_bisection_repartition_np${np})
  list(APPEND mpi_cli_tests mpi.settle_bisection_repartitioned_np${np})
endforeach()

# Packing on several ranks: the same stones bit for bit as the 1-rank fixture; a run that packs
# first on 2 ranks: the same packing and results as the 1-rank run that packs first.
set(bed_work ${PROJECT_BINARY_DIR}/tests/regression/small_bed)
foreach(np 2 3)
  add_test(NAME mpi.pack_np${np}
           COMMAND bash -c "set -e; rm -rf '${mpi_work}/pack_np${np}'
                            ${launch} ${np} --oversubscribe '$<TARGET_FILE:polydem>' pack '${bed}' -o '${mpi_work}/pack_np${np}' > /dev/null
                            '${POLYDEM_MPI_PYTHON}' '${PROJECT_SOURCE_DIR}/tests/regression/same_packing.py' '${bed_packing}' '${mpi_work}/pack_np${np}/packing.h5'")
  set_tests_properties(mpi.pack_np${np} PROPERTIES FIXTURES_REQUIRED small_bed_packing PROCESSORS ${np})
  list(APPEND mpi_cli_tests mpi.pack_np${np})
endforeach()
add_test(NAME mpi.run_packs_first_np2
         COMMAND bash -c "set -e; rm -rf '${mpi_work}/direct_np2'
                          ${launch} 2 --oversubscribe '$<TARGET_FILE:polydem>' run '${bed}' -o '${mpi_work}/direct_np2' > /dev/null
                          ${same} '${bed_work}/direct' '${mpi_work}/direct_np2'")
set_tests_properties(mpi.run_packs_first_np2 PROPERTIES DEPENDS regression.run_packs_first PROCESSORS 2
                     FIXTURES_REQUIRED small_bed_packing)
list(APPEND mpi_cli_tests mpi.run_packs_first_np2)

# Errors: one message from rank 0, a clean exit on every rank, no hang.
add_test(NAME mpi.more_ranks_than_busy_cells
         COMMAND bash -c "out=$(${launch} 4 --oversubscribe '$<TARGET_FILE:polydem>' run '${CMAKE_CURRENT_SOURCE_DIR}/two_balls.toml' -o '${mpi_work}/few' 2>&1); rc=$?
                          echo \"$out\"; test $rc -ne 0
                          test $(echo \"$out\" | grep -c 'more ranks (4) than cells with particles ([12])') -eq 1")
add_test(NAME mpi.unstable_on_one_rank_stops_all
         COMMAND bash -c "out=$(${launch} 3 --oversubscribe '$<TARGET_FILE:polydem>' run '${settle}' --set 'physics.gravity=[0.0,0.0,-1.0e6]' -o '${mpi_work}/unstable' 2>&1); rc=$?
                          echo \"$out\" | tail -5; test $rc -eq 2
                          echo \"$out\" | grep -q 'polydem: error: rank [0-9]: unstable at step [0-9]* .*gid [0-9]'")
set(mpi_cli_tests ${mpi_cli_tests} mpi.more_ranks_than_busy_cells mpi.unstable_on_one_rank_stops_all)
set_tests_properties(${mpi_cli_tests} PROPERTIES LABELS mpi TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
