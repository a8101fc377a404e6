polydem_module(parallel DEPS polydem::core PRIVATE_DEPS MPI::MPI_C)
# The MPI C API only: keep Open MPI's / MPICH's deprecated C++ bindings out of mpi.h.
target_compile_definitions(polydem_parallel PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
