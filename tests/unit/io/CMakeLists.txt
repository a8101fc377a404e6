# The writers' tests read the files back with the HDF5 C API (h5_read.hpp).
polydem_unit_tests(io polydem::io HDF5::HDF5 MPI::MPI_C)
if(TARGET test_io)
  # test_run_config reads the example decks in run/examples.
  target_compile_definitions(test_io PRIVATE POLYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# ParaView output: the SnapshotWriterFixture test writes a small snapshot run into a fixed folder
# of the build tree; tools/post/check_xdmf.py then checks its XDMF index against the HDF5 files,
# and must reject snapshots_bad.xmf (a geometry declared one point too long).
if(TARGET test_io)
  find_program(POLYDEM_CHECK_XDMF_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  set(snapshot_fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/snapshot_fixture)
  add_test(NAME io.snapshot_fixture COMMAND test_io --gtest_filter=SnapshotWriterFixture.*)
  set_tests_properties(io.snapshot_fixture PROPERTIES LABELS unit FIXTURES_SETUP snapshot_fixture
                                                      ENVIRONMENT "POLYDEM_SNAPSHOT_FIXTURE_DIR=${snapshot_fixture_dir}")
  add_test(NAME io.check_xdmf COMMAND ${POLYDEM_CHECK_XDMF_PYTHON} ${PROJECT_SOURCE_DIR}/tools/post/check_xdmf.py
                                      ${snapshot_fixture_dir}/snapshots.xmf)
  add_test(NAME io.check_xdmf_rejects_bad
           COMMAND ${POLYDEM_CHECK_XDMF_PYTHON} ${PROJECT_SOURCE_DIR}/tools/post/check_xdmf.py
                   ${snapshot_fixture_dir}/snapshots_bad.xmf)
  set_tests_properties(io.check_xdmf io.check_xdmf_rejects_bad PROPERTIES LABELS unit FIXTURES_REQUIRED
                                                                          snapshot_fixture)
  set_tests_properties(io.check_xdmf_rejects_bad PROPERTIES WILL_FAIL TRUE)
endif()
