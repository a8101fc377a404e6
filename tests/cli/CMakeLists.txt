# Command-line tests (label cli): cli_test.sh runs the built polydem on small inputs it writes
# into a scratch directory and checks exit codes, stderr and the --json output with Debian's
# /usr/bin/python3 (installed by tools/install-deps.sh).
find_program(POLYDEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(cli_cases
    version
    help
    no_subcommand
    unknown_option
    shape_unit_cube
    shape_unit_cube_table
    shape_dilated_cube
    shape_sphere
    shape_capsule
    shape_plate
    shape_bad_line
    shape_malformed_lines
    shape_missing_file
    shape_empty_file
    shape_negative_radius
    shape_nan_radius
    shape_bad_density
    voronoi_json
    voronoi_table
    voronoi_bad_count
    bench_needs_subcommand
    bench_bad_pairs
    bench_json
    run_settle_short
    run_unknown_key
    run_bad_type
    run_overlap
    run_outside_domain
    run_set_override
    run_unstable
    run_missing_deck
    pack_not_ballast
    pack_column_too_tall
    pack_bed_too_thin
    pack_bad_gradation
    pack_tiny_ok
    pack_not_quasi_static
    run_packing_not_ballast
    run_packing_wrong_box
    run_packing_missing_file
    run_packing_corrupt
    run_ballast_needs_sleeper
    plot_series
    info_run_outputs
    info_bad_files
    restart_bad_input)

foreach(case IN LISTS cli_cases)
  add_test(NAME cli.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:polydem> ${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "PYTHON=${POLYDEM_PYTHON}")
endforeach()
