polydem_unit_tests(integration polydem::core)
