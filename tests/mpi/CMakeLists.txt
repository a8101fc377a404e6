# MPI tests: one executable per test file, run at np = 1, 2, 3, 4 (label mpi); see tools/cmake/PolydemModule.cmake polydem_mpi_test().
polydem_mpi_test(test_comm polydem::parallel)
polydem_mpi_test(test_final_writer_mpi polydem::io polydem::parallel HDF5::HDF5 MPI::MPI_C)
polydem_mpi_test(test_world_mpi polydem::sim)
