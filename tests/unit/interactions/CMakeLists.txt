polydem_unit_tests(interactions polydem::interactions)
