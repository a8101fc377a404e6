polydem_unit_tests(boundaries polydem::boundaries)
