polydem_unit_tests(analysis polydem::analysis)
