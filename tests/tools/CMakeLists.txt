# Post-processing tool tests (label cli): test_tools.sh runs tools/post/ballast_plots.py,
# tools/post/friction_sweep.py, tools/friction_sweep.sh, tools/post/slope_profile.py and
# tools/slope_test.sh on synthetic runs written by make_fake_run.py and make_fake_slope.py,
# with Debian's /usr/bin/python3 (h5py, numpy, matplotlib; installed by
# tools/install-deps.sh). They need no polydem binary.
find_program(POLYDEM_TOOLS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(tools_cases
    ballast_plots_three_runs
    ballast_plots_options
    ballast_plots_zero_cycles
    ballast_plots_no_series
    ballast_plots_no_sleeper
    ballast_plots_no_cycles_csv
    friction_sweep_labels
    friction_sweep_bad_inputs
    friction_sweep_sh_usage
    friction_sweep_sh_fake_polydem
    slope_profile_known_shift
    slope_profile_bad_inputs
    slope_test_sh_usage
    slope_test_sh_fake_polydem)

foreach(case IN LISTS tools_cases)
  add_test(NAME tools.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_tools.sh ${case})
  set_tests_properties(tools.${case} PROPERTIES LABELS cli TIMEOUT 120
                                                ENVIRONMENT "PYTHON=${POLYDEM_TOOLS_PYTHON}")
endforeach()
