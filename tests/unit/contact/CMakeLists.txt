polydem_unit_tests(contact polydem::contact polydem::geometry)
