# The writers' tests read the files back with the HDF5 C API (h5_read.hpp).
polydem_unit_tests(io polydem::io HDF5::HDF5 MPI::MPI_C)
if(TARGET test_io)
  # test_run_config reads the example decks in run/examples.
  target_compile_definitions(test_io PRIVATE POLYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
