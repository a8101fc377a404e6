polydem_unit_tests(sim polydem::sim)
