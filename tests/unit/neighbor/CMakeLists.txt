polydem_unit_tests(neighbor polydem::neighbor)
