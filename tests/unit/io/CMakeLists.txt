polydem_unit_tests(io polydem::io)
