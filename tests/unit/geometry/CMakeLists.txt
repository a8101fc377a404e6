polydem_unit_tests(geometry polydem::geometry)
