polydem_unit_tests(interactions polydem::interactions polydem::contact polydem::geometry)
