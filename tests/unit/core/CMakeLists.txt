polydem_unit_tests(core polydem::core)
