# HDF5 (Debian's parallel build: its headers include mpi.h, hence MPI::MPI_C) stays private: no
# public io header includes hdf5.h (DESIGN.md §2: HDF5 only in io).
polydem_module(io DEPS polydem::core polydem::parallel polydem::laws polydem::particles polydem::interactions tomlplusplus::tomlplusplus PRIVATE_DEPS HDF5::HDF5 MPI::MPI_C)
